#include "complete_command.h"

#include <cstdio>

#include "completion_json.h"
#include "completion_svg.h"
#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/sketch/counted.h"

namespace inkshape::cli {
namespace {

void print_completion(const std::string& path, const core::FiguralCompletion& f, double ms) {
  std::printf("%s: %s, %s; %s; %s (%.1f ms)\n", path.c_str(), core::counted(f.junctions.tees(), "tee").c_str(),
              core::counted(f.junctions.cusps(), "cusp").c_str(), core::counted(f.candidate_pairs, "candidate pair").c_str(),
              core::counted(f.configurations.size(), "configuration").c_str(), ms);
  for (std::size_t i = 0; i < f.configurations.size(); ++i) {
    const auto& c = f.configurations[i];
    std::size_t hc = 0;
    for (const auto& h : c.hidden) hc += h.hidden_cusp.has_value();
    std::printf("  %zu. energy %.4g: %s, %s\n", i + 1, c.energy, core::counted(c.hidden.size(), "hidden contour").c_str(),
                core::counted(hc, "hidden cusp").c_str());
  }
}

}  // namespace

int complete_command(const std::string& path, const CompleteFlags& flags) {
  auto loaded = load_document(path, core::parse_sketch_json);
  if (!loaded) return fail(loaded.error().message);
  const core::Sketch& sketch = *loaded;
  core::FiguralCompletionOptions o;
  o.alternatives = flags.alternatives;
  o.search.beam_width = flags.beam;
  const auto t0 = std::chrono::steady_clock::now();
  core::FiguralCompletion f;
  try {
    f = core::complete_figure(sketch, o);
  } catch (const core::UncompletableDrawing& e) {
    if (flags.as_json) std::printf("%s\n", completion_error_json(path, e).dump(2).c_str());
    return fail(path + ": " + e.what());
  } catch (const core::InvalidInput& e) {
    return fail(path + ": " + e.what());
  }
  const double ms = elapsed_ms(t0);
  if (flags.as_json)
    std::printf("%s\n", completion_json(f, path, ms).dump(2).c_str());
  else
    print_completion(path, f, ms);
  if (!flags.svg.empty()) {
    if (auto s = util::write_file_atomic(flags.svg, completion_svg(f, sketch.canvas)); !s)
      return fail(s.error().message);
    std::fprintf(stderr, "wrote %s\n", flags.svg.c_str());
  }
  return 0;
}

}  // namespace inkshape::cli
