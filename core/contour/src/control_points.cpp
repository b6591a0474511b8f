#include "inkshape/core/contour/control_points.h"

#include <string>

#include "inkshape/core/completion/huffman_validator.h"
#include "inkshape/core/completion/labeled_drawing.h"
#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

/// Rules 1-4 on the moved contour, Rule 5 against every other.
void check_moved(const FiguralCompletion& f, const std::vector<HiddenContour>& hidden, std::size_t moved,
                 const ControlPointMove& m, const HiddenContourOptions& o) {
  const PairRule rule = check_hidden_contour(f.junctions, hidden[moved], o);
  if (rule != PairRule::ok)
    throw InvalidInput(describe(m) + " at " + plane::describe(m.position) + " breaks " + pair_rule_name(rule));
  for (std::size_t k = 0; k < hidden.size(); ++k)
    if (k != moved && hidden_contours_cross(hidden[moved], hidden[k], f.junctions, o))
      throw InvalidInput(describe(m) + " at " + plane::describe(m.position) + " breaks " +
                         pair_rule_name(PairRule::rule5_crosses_hidden));
}

}  // namespace

// seed §3.8.
void apply_control_point_moves(FiguralCompletion& f, int alternative, const std::vector<ControlPointMove>& moves,
                               const HiddenContourOptions& o) {
  if (moves.empty()) return;
  CompletionConfiguration& c = f.configurations.at(static_cast<std::size_t>(alternative));
  std::vector<HiddenContour> hidden = c.hidden;
  for (const ControlPointMove& m : moves) {
    if (m.hidden < 0 || static_cast<std::size_t>(m.hidden) >= hidden.size() || m.piece < 0 ||
        static_cast<std::size_t>(m.piece) >= hidden[static_cast<std::size_t>(m.hidden)].pieces.size() ||
        (m.control != 1 && m.control != 2) || !m.position.allFinite())
      throw InvalidInput(describe(m) + " does not exist");
    hidden[static_cast<std::size_t>(m.hidden)]
        .pieces[static_cast<std::size_t>(m.piece)]
        .p[static_cast<std::size_t>(m.control)] = m.position;
    check_moved(f, hidden, static_cast<std::size_t>(m.hidden), m, o);
  }
  LabeledDrawing d = label_drawing(f.junctions, hidden);
  if (const auto v = huffman_violations(d); !v.empty())
    throw InvalidInput("the moved control points break Huffman's rules: " + v.front());
  c.hidden = std::move(hidden);
  c.drawing = std::move(d);
}

std::vector<ControlPointMove> movable_control_points(const CompletionConfiguration& c) {
  std::vector<ControlPointMove> out;
  for (std::size_t h = 0; h < c.hidden.size(); ++h)
    for (std::size_t k = 0; k < c.hidden[h].pieces.size(); ++k)
      for (int control : {1, 2})
        out.push_back({static_cast<int>(h), static_cast<int>(k), control,
                       c.hidden[h].pieces[k].p[static_cast<std::size_t>(control)]});
  return out;
}

std::vector<ControlPointMove> with_move(const std::vector<ControlPointMove>& moves, const ControlPointMove& move) {
  std::vector<ControlPointMove> out;
  for (const ControlPointMove& k : moves)
    if (k.hidden != move.hidden || k.piece != move.piece || k.control != move.control) out.push_back(k);
  out.push_back(move);
  return out;
}

std::string describe(const ControlPointMove& m) {
  return "control point " + std::to_string(m.control) + " of piece " + std::to_string(m.piece + 1) +
         " of hidden contour " + std::to_string(m.hidden + 1);
}

}  // namespace inkshape::core
