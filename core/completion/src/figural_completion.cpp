#include "inkshape/core/completion/figural_completion.h"

#include <string>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

// seed §3.4.
FiguralCompletion complete_figure(const Sketch& sketch, const FiguralCompletionOptions& o) {
  if (sketch.strokes.empty()) throw InvalidInput("the sketch has no strokes");
  FiguralCompletion out;
  out.junctions = find_junctions(sketch, o.junctions);
  const ContourJunctions& j = out.junctions;
  check_completable(j, o.completability);
  HiddenContourOptions ho = o.hidden;
  ho.energy.canvas_width_px = sketch.canvas.width;
  const HiddenCuspTable bundled = o.table ? HiddenCuspTable() : HiddenCuspTable::bundled();
  const HiddenCuspTable& table = o.table ? *o.table : bundled;

  PairingProblem problem;
  problem.endpoints = j.endpoints.size();
  std::vector<HiddenContour> candidates;
  for (std::size_t a = 0; a < j.endpoints.size(); ++a)
    for (std::size_t b = 0; b < j.endpoints.size(); ++b) {
      if (a == b || j.endpoints[a].at_start || !j.endpoints[b].at_start) {
        if (a < b && j.endpoints[a].at_start == j.endpoints[b].at_start)
          ++out.rejected[static_cast<std::size_t>(PairRule::orientation)];
        continue;
      }
      PairCompletion c = complete_pair(j, static_cast<int>(a), static_cast<int>(b), table, ho);
      if (c.rule != PairRule::ok) {
        ++out.rejected[static_cast<std::size_t>(c.rule)];
        continue;
      }
      problem.pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
      problem.energies.push_back(c.contour.energy);
      candidates.push_back(std::move(c.contour));
    }
  out.candidate_pairs = candidates.size();
  problem.conflicts.assign(candidates.size(), std::vector<char>(candidates.size(), 0));
  for (std::size_t a = 0; a < candidates.size(); ++a)
    for (std::size_t b = a + 1; b < candidates.size(); ++b)
      if (hidden_contours_cross(candidates[a], candidates[b], j, ho)) {
        problem.conflicts[a][b] = problem.conflicts[b][a] = 1;
        ++out.rejected[static_cast<std::size_t>(PairRule::rule5_crosses_hidden)];
      }

  std::string first_violation;
  PairingSearchOptions so = o.search;
  for (int attempt = 0; attempt <= o.widen_attempts && out.configurations.empty(); ++attempt, so.beam_width *= 2) {
    const std::vector<Pairing> found = search_pairings(problem, so);
    out.searched = found.size();
    out.beam_width = so.beam_width;
    for (const Pairing& p : found) {
      CompletionConfiguration c;
      for (int k : p.pairs) c.hidden.push_back(candidates[static_cast<std::size_t>(k)]);
      c.energy = p.energy;
      c.drawing = label_drawing(j, c.hidden);
      const std::vector<std::string> v = huffman_violations(c.drawing);
      if (!v.empty()) {
        if (first_violation.empty()) first_violation = v.front();
        continue;
      }
      out.configurations.push_back(std::move(c));
      if (static_cast<int>(out.configurations.size()) >= o.alternatives) break;
    }
    if (j.endpoints.empty()) break;
  }
  if (out.configurations.empty()) {
    std::string why = "no valid pairing: " + std::to_string(j.endpoints.size()) + " endpoints (" +
                      std::to_string(j.tees()) + " tees, " + std::to_string(j.cusps()) + " cusps), " +
                      std::to_string(out.candidate_pairs) + " pairs pass the rules";
    // What turned the others down (orientation is left out: half of all pairs fail it by design).
    std::string rejected;
    for (PairRule r : {PairRule::rule1_tee_side, PairRule::rule2_cusp_side, PairRule::rule3_cusp_direction,
                       PairRule::rule4_crosses_visible, PairRule::rule5_crosses_hidden})
      if (const std::size_t n = out.rejected[static_cast<std::size_t>(r)]; n > 0)
        rejected += (rejected.empty() ? "" : ", ") + std::to_string(n) + " by " + pair_rule_name(r);
    if (!rejected.empty()) why += " (rejected: " + rejected + ")";
    if (!first_violation.empty()) why += "; the best configurations break Huffman's rules (" + first_violation + ")";
    throw UncompletableDrawing(UncompletableDrawing::Reason::no_valid_pairing, why);
  }
  return out;
}

}  // namespace inkshape::core
