#include "completion_json.h"

namespace inkshape::cli {
namespace {

namespace core = inkshape::core;
using nlohmann::json;

json point_json(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

/// The tees and the cusps, each with its position, direction and strokes.
std::pair<json, json> endpoints_json(const core::ContourJunctions& j) {
  json tees = json::array(), cusps = json::array();
  for (std::size_t e = 0; e < j.endpoints.size(); ++e) {
    const auto& p = j.endpoints[e];
    json o = {{"endpoint", e},
              {"position", point_json(p.position)},
              {"direction", point_json(p.direction)},
              {"strokes", j.chains[static_cast<std::size_t>(p.chain)].strokes},
              {"at_start", p.at_start}};
    if (p.kind == core::EndpointKind::tee) {
      o["on_strokes"] = j.chains[static_cast<std::size_t>(p.touched_chain)].strokes;
      tees.push_back(o);
    } else {
      cusps.push_back(o);
    }
  }
  return {tees, cusps};
}

json hidden_contour_json(const core::HiddenContour& h) {
  json pieces = json::array();
  for (std::size_t k = 0; k < h.pieces.size(); ++k) {
    json ctrl = json::array();
    for (const auto& p : h.pieces[k].p) ctrl.push_back(point_json(p));
    pieces.push_back({{"bezier", ctrl}, {"label", h.labels[k]}});
  }
  json o = {{"from", h.from}, {"to", h.to}, {"energy", h.energy}, {"pieces", pieces}};
  if (h.hidden_cusp)
    o["hidden_cusp"] = {{"position", point_json(h.hidden_cusp->position)},
                        {"direction", point_json(h.hidden_cusp->direction)}};
  return o;
}

json configuration_json(const core::CompletionConfiguration& c) {
  json hidden = json::array(), hidden_cusps = json::array(), edges = json::array();
  for (const auto& h : c.hidden) {
    hidden.push_back(hidden_contour_json(h));
    if (h.hidden_cusp) hidden_cusps.push_back(hidden.back()["hidden_cusp"]);
  }
  for (const auto& e : c.drawing.edges) {
    json pts = json::array();
    for (const auto& p : e.points) pts.push_back(point_json(p));
    edges.push_back(
        {{"from", e.from}, {"to", e.to}, {"label", e.label}, {"hidden", e.hidden}, {"next", e.next}, {"points", pts}});
  }
  return {{"energy", c.energy}, {"hidden_contours", hidden}, {"hidden_cusps", hidden_cusps}, {"edges", edges}};
}

}  // namespace

json completion_json(const core::FiguralCompletion& f, const std::string& input, double ms) {
  auto [tees, cusps] = endpoints_json(f.junctions);
  json configs = json::array();
  for (const auto& c : f.configurations) configs.push_back(configuration_json(c));
  json rejected = json::object();
  for (std::size_t r = 1; r < f.rejected.size(); ++r)
    rejected[core::pair_rule_name(static_cast<core::PairRule>(r))] = f.rejected[r];
  return {{"input", input},
          {"tees", tees},
          {"cusps", cusps},
          {"candidate_pairs", f.candidate_pairs},
          {"rejected_pairs", rejected},
          {"configurations_searched", f.searched},
          {"beam_width", f.beam_width},
          {"ms", ms},
          {"configurations", configs}};
}

json completion_error_json(const std::string& input, const core::UncompletableDrawing& e) {
  return {{"input", input}, {"error", {{"reason", std::string(core::reason_name(e.reason()))}, {"message", e.what()}}}};
}

}  // namespace inkshape::cli
