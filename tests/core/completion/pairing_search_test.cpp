#include "inkshape/core/completion/pairing_search.h"

#include <algorithm>
#include <functional>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {
namespace {

PairingProblem all_pairs(std::size_t n, const std::function<double(int, int)>& energy) {
  PairingProblem p;
  p.endpoints = n;
  for (int a = 0; a < static_cast<int>(n); ++a)
    for (int b = a + 1; b < static_cast<int>(n); ++b) {
      p.pairs.emplace_back(a, b);
      p.energies.push_back(energy(a, b));
    }
  p.conflicts.assign(p.pairs.size(), std::vector<char>(p.pairs.size(), 0));
  return p;
}

std::vector<std::pair<int, int>> pairs_of(const PairingProblem& p, const Pairing& c) {
  std::vector<std::pair<int, int>> out;
  for (int k : c.pairs) out.push_back(p.pairs[static_cast<std::size_t>(k)]);
  std::sort(out.begin(), out.end());
  return out;
}

// Figure 3.15: six junctions; every configuration found pairs each endpoint once, they come least
// energy first, and with a wide enough beam the best is the exhaustive optimum.
TEST(PairingSearch, SixJunctionsFindsTheOptimumAndDistinctConfigurations) {
  const double e[6][6] = {{0, 5, 1, 9, 9, 9}, {5, 0, 9, 9, 2, 9}, {1, 9, 0, 9, 9, 9},
                          {9, 9, 9, 0, 9, 3}, {9, 2, 9, 9, 0, 9}, {9, 9, 9, 3, 9, 0}};
  const PairingProblem p = all_pairs(6, [&](int a, int b) { return e[a][b]; });
  const std::vector<Pairing> found = search_pairings(p, {3});
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(pairs_of(p, found[0]), (std::vector<std::pair<int, int>>{{0, 2}, {1, 4}, {3, 5}}));
  EXPECT_DOUBLE_EQ(found[0].energy, 6.0);
  for (std::size_t i = 0; i < found.size(); ++i) {
    std::vector<int> seen;
    for (auto [a, b] : pairs_of(p, found[i])) seen.insert(seen.end(), {a, b});
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    if (i) {
      EXPECT_LE(found[i - 1].energy, found[i].energy);
    }
    for (std::size_t k = 0; k < i; ++k) EXPECT_NE(found[k].pairs, found[i].pairs);
  }
  // Beam width 1 is greedy: still complete, here also optimal.
  EXPECT_EQ(search_pairings(p, {1}).size(), 1u);
}

// Rule 5: conflicting candidates never share a configuration; an endpoint without any partner
// (or an odd count) gives no configuration at all.
TEST(PairingSearch, ConflictsAndDeadEnds) {
  PairingProblem p = all_pairs(4, [](int a, int b) { return a + b; });
  // (0,1) with (2,3) is the cheapest sum; forbid it.
  const auto index = [&](int a, int b) {
    return static_cast<std::size_t>(std::find(p.pairs.begin(), p.pairs.end(), std::pair{a, b}) - p.pairs.begin());
  };
  p.conflicts[index(0, 1)][index(2, 3)] = p.conflicts[index(2, 3)][index(0, 1)] = 1;
  for (const Pairing& c : search_pairings(p, {4}))
    EXPECT_NE(pairs_of(p, c), (std::vector<std::pair<int, int>>{{0, 1}, {2, 3}}));
  EXPECT_EQ(search_pairings(p, {4}).size(), 2u);
  PairingProblem lonely = all_pairs(4, [](int, int) { return 1.0; });
  lonely.pairs = {{0, 1}, {0, 2}};
  lonely.energies = {1, 1};
  lonely.conflicts.assign(2, std::vector<char>(2, 0));
  EXPECT_TRUE(search_pairings(lonely).empty());
  EXPECT_TRUE(search_pairings(all_pairs(3, [](int, int) { return 1.0; })).empty());
  EXPECT_THROW(search_pairings(p, {0}), InvalidInput);
}

}  // namespace
}  // namespace inkshape::core
