#include "completion_svg.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace inkshape::cli {
namespace {

namespace core = inkshape::core;

void draw_configuration(std::ostringstream& s, const core::CompletionConfiguration& c, std::size_t i,
                        const core::Canvas& canvas) {
  s << "<g transform=\"translate(" << canvas.width * i << ",0)\">\n";
  s << "<rect x=\"0.5\" y=\"0.5\" width=\"" << canvas.width - 1 << "\" height=\"" << canvas.height - 1
    << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
  for (const auto& e : c.drawing.edges) {
    const char* colour = !e.hidden ? "black" : e.label == 1 ? "blue" : e.label == 2 ? "red" : "purple";
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\""
      << (e.hidden ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
    for (const auto& p : e.points) s << p.x() << ',' << p.y() << ' ';
    s << "\"><title>label " << e.label << "</title></polyline>\n";
  }
  for (const auto& v : c.drawing.vertices) {
    const char* colour = v.kind == core::VertexKind::tee            ? "green"
                         : v.kind == core::VertexKind::visible_cusp ? "orange"
                         : v.kind == core::VertexKind::hidden_cusp  ? "magenta"
                                                                    : "none";
    s << "<circle cx=\"" << v.position.x() << "\" cy=\"" << v.position.y() << "\" r=\"4\" fill=\"" << colour
      << "\"/>\n";
  }
  char label[96];
  std::snprintf(label, sizeof label, "%s %zu: energy %.3g", i == 0 ? "best" : "alternative", i + 1, c.energy);
  s << "<text x=\"8\" y=\"" << canvas.height + 20 << "\" font-family=\"sans-serif\" font-size=\"14\">" << label
    << "</text>\n</g>\n";
}

}  // namespace

std::string completion_svg(const core::FiguralCompletion& f, const core::Canvas& canvas) {
  const std::size_t n = std::max<std::size_t>(1, f.configurations.size());
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.width * n << "\" height=\"" << canvas.height + 30
    << "\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t i = 0; i < f.configurations.size(); ++i) draw_configuration(s, f.configurations[i], i, canvas);
  s << "</svg>\n";
  return s.str();
}

}  // namespace inkshape::cli
