#include "inkshape/core/completion/figural_completion.h"

#include <string>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/sketch/counted.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

/// The candidate hidden contours: every end/start pair that passes orientation and Rules 1-4, and
/// the conflicts between them (Rule 5). Counts the rejections in `out`.
struct Candidates {
  PairingProblem problem;
  std::vector<HiddenContour> contours;
};
Candidates candidates(FiguralCompletion& out, const HiddenCuspTable& table, const HiddenContourOptions& ho) {
  const ContourJunctions& j = out.junctions;
  out.rejected = {};
  Candidates c;
  c.problem.endpoints = j.endpoints.size();
  for (std::size_t a = 0; a < j.endpoints.size(); ++a)
    for (std::size_t b = 0; b < j.endpoints.size(); ++b) {
      if (a == b || j.endpoints[a].at_start || !j.endpoints[b].at_start) {
        if (a < b && j.endpoints[a].at_start == j.endpoints[b].at_start)
          ++out.rejected[static_cast<std::size_t>(PairRule::orientation)];
        continue;
      }
      PairCompletion p = complete_pair(j, static_cast<int>(a), static_cast<int>(b), table, ho);
      if (p.rule != PairRule::ok) {
        ++out.rejected[static_cast<std::size_t>(p.rule)];
        continue;
      }
      c.problem.pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
      c.problem.energies.push_back(p.contour.energy);
      c.contours.push_back(std::move(p.contour));
    }
  out.candidate_pairs = c.contours.size();
  c.problem.conflicts.assign(c.contours.size(), std::vector<char>(c.contours.size(), 0));
  for (std::size_t a = 0; a < c.contours.size(); ++a)
    for (std::size_t b = a + 1; b < c.contours.size(); ++b)
      if (hidden_contours_cross(c.contours[a], c.contours[b], j, ho)) {
        c.problem.conflicts[a][b] = c.problem.conflicts[b][a] = 1;
        ++out.rejected[static_cast<std::size_t>(PairRule::rule5_crosses_hidden)];
      }
  return c;
}

/// The beam search over the candidates (widened while it finds nothing valid), keeping the
/// configurations whose labels pass Huffman's rules; the first violation seen goes to `violation`.
void search(FiguralCompletion& out, const Candidates& c, const FiguralCompletionOptions& o, std::string& violation) {
  PairingSearchOptions so = o.search;
  for (int attempt = 0; attempt <= o.widen_attempts && out.configurations.empty(); ++attempt, so.beam_width *= 2) {
    const std::vector<Pairing> found = search_pairings(c.problem, so);
    out.searched = found.size();
    out.beam_width = so.beam_width;
    for (const Pairing& p : found) {
      CompletionConfiguration conf;
      for (int k : p.pairs) conf.hidden.push_back(c.contours[static_cast<std::size_t>(k)]);
      conf.energy = p.energy;
      conf.drawing = label_drawing(out.junctions, conf.hidden);
      const std::vector<std::string> v = huffman_violations(conf.drawing);
      if (!v.empty()) {
        if (violation.empty()) violation = v.front();
        continue;
      }
      out.configurations.push_back(std::move(conf));
      if (static_cast<int>(out.configurations.size()) >= o.alternatives) break;
    }
    if (out.junctions.endpoints.empty()) break;
  }
}

/// Why no configuration was found: the endpoints, the rules that turned pairs down, Huffman's.
std::string no_pairing_reason(const FiguralCompletion& out, const std::string& violation) {
  const ContourJunctions& j = out.junctions;
  std::string why = "no valid pairing: " + std::to_string(j.endpoints.size()) + " endpoints (" +
                    counted(j.tees(), "tee") + ", " + counted(j.cusps(), "cusp") + "), " +
                    std::to_string(out.candidate_pairs) + " pairs pass the rules";
  // What turned the others down (orientation is left out: half of all pairs fail it by design).
  std::string rejected;
  for (PairRule r : {PairRule::rule1_tee_side, PairRule::rule2_cusp_side, PairRule::rule3_cusp_direction,
                     PairRule::rule4_crosses_visible, PairRule::rule5_crosses_hidden})
    if (const std::size_t n = out.rejected[static_cast<std::size_t>(r)]; n > 0)
      rejected += (rejected.empty() ? "" : ", ") + std::to_string(n) + " by " + pair_rule_name(r);
  if (!rejected.empty()) why += " (rejected: " + rejected + ")";
  if (!violation.empty()) why += "; the best configurations break Huffman's rules (" + violation + ")";
  return why;
}

/// The cleaned drawing's junctions, their chains naming the strokes as drawn (for messages).
ContourJunctions junctions_as_drawn(const StrokeCleanup& cleanup, const JunctionOptions& o) {
  ContourJunctions j = find_junctions(cleanup.sketch, o);
  for (ContourChain& c : j.chains) {
    std::vector<int> drawn;
    for (int s : c.strokes)
      for (int d : cleanup.sources[static_cast<std::size_t>(s)]) drawn.push_back(d);
    c.strokes = std::move(drawn);
  }
  return j;
}

}  // namespace

// seed §3.4.
FiguralCompletion complete_figure(const Sketch& sketch, const FiguralCompletionOptions& o) {
  if (sketch.strokes.empty()) throw InvalidInput("the sketch has no strokes");
  FiguralCompletion out;
  out.cleanup = clean_contour_strokes(sketch, o.cleanup);
  out.junctions = junctions_as_drawn(out.cleanup, o.junctions);
  check_completable(out.junctions, o.completability);
  HiddenContourOptions ho = o.hidden;
  ho.energy.canvas_width_px = sketch.canvas.width;
  const HiddenCuspTable bundled = o.table ? HiddenCuspTable() : HiddenCuspTable::bundled();
  const HiddenCuspTable& table = o.table ? *o.table : bundled;
  std::string violation, why;
  // As drawn first; then, when nothing is valid, with the ends' directions as uncertain as a hand's.
  for (const double tolerance : {0.0, o.direction_tolerance}) {
    ho.direction_tolerance = tolerance;
    const Candidates c = candidates(out, table, ho);
    search(out, c, o, violation);
    if (!out.configurations.empty()) return out;
    if (why.empty()) why = no_pairing_reason(out, violation);
    if (o.direction_tolerance <= 0 || out.junctions.endpoints.empty()) break;
  }
  throw UncompletableDrawing(UncompletableDrawing::Reason::no_valid_pairing, why);
}

}  // namespace inkshape::core
