#include "inkshape/core/completion/pairing_search.h"

#include <algorithm>
#include <numeric>
#include <set>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

struct Search {
  const PairingProblem& p;
  int beam;
  std::vector<char> used;   // endpoints paired on the current path
  std::vector<int> chosen;  // candidates on the current path
  std::set<std::vector<int>> seen;
  std::vector<Pairing> found;

  bool available(int c) const {
    const auto [a, b] = p.pairs[static_cast<std::size_t>(c)];
    if (used[static_cast<std::size_t>(a)] || used[static_cast<std::size_t>(b)]) return false;
    for (int k : chosen)
      if (p.conflicts[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)]) return false;
    return true;
  }

  // Every endpoint not yet paired still has an available candidate.
  bool completable(const std::vector<int>& candidates) const {
    std::vector<char> has(p.endpoints, 0);
    for (int c : candidates) {
      has[static_cast<std::size_t>(p.pairs[static_cast<std::size_t>(c)].first)] = 1;
      has[static_cast<std::size_t>(p.pairs[static_cast<std::size_t>(c)].second)] = 1;
    }
    for (std::size_t e = 0; e < p.endpoints; ++e)
      if (!used[e] && !has[e]) return false;
    return true;
  }

  void expand(const std::vector<int>& candidates, double energy) {
    if (std::find(used.begin(), used.end(), 0) == used.end()) {
      std::vector<int> key = chosen;
      std::sort(key.begin(), key.end());
      if (seen.insert(key).second) found.push_back({key, energy});
      return;
    }
    std::vector<int> order = candidates;
    std::sort(order.begin(), order.end(), [&](int l, int r) {
      return p.energies[static_cast<std::size_t>(l)] < p.energies[static_cast<std::size_t>(r)];
    });
    int children = 0;
    for (int c : order) {
      if (children == beam) break;
      const auto [a, b] = p.pairs[static_cast<std::size_t>(c)];
      used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 1;
      chosen.push_back(c);
      std::vector<int> rest;
      for (int k : candidates)
        if (k != c && available(k)) rest.push_back(k);
      if (completable(rest)) {
        ++children;
        expand(rest, energy + p.energies[static_cast<std::size_t>(c)]);
      }
      chosen.pop_back();
      used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 0;
    }
  }
};

}  // namespace

// seed §3.4.3, Figure 3.15.
std::vector<Pairing> search_pairings(const PairingProblem& p, const PairingSearchOptions& o) {
  if (p.energies.size() != p.pairs.size() || p.conflicts.size() != p.pairs.size())
    throw InvalidInput("search_pairings: pairs, energies and conflicts differ in size");
  if (o.beam_width < 1) throw InvalidInput("search_pairings: the beam width must be at least 1");
  for (const auto& [a, b] : p.pairs)
    if (a < 0 || b < 0 || a == b || static_cast<std::size_t>(a) >= p.endpoints ||
        static_cast<std::size_t>(b) >= p.endpoints)
      throw InvalidInput("search_pairings: a pair names a bad endpoint");
  Search s{p, o.beam_width, std::vector<char>(p.endpoints, 0), {}, {}, {}};
  if (p.endpoints % 2 != 0) return {};
  std::vector<int> all(p.pairs.size());
  std::iota(all.begin(), all.end(), 0);
  if (!s.completable(all)) return {};
  s.expand(all, 0.0);
  std::stable_sort(s.found.begin(), s.found.end(),
                   [](const Pairing& l, const Pairing& r) { return l.energy < r.energy; });
  return s.found;
}

}  // namespace inkshape::core
