// Multi-view curves (seed chapter 5): the redraw of a 200-point curve from a second view (both
// matchings), the generalized cylinder's mesh, and the cylinder made a blob.
#include <cmath>

#include <benchmark/benchmark.h>

#include "inkshape/core/blobs/mesh_conversion.h"
#include "inkshape/core/curves/cross_section.h"
#include "inkshape/core/curves/generalized_cylinder.h"
#include "inkshape/core/curves/redraw.h"

#include "../core/curves/curve_fixtures.h"

namespace {

using namespace inkshape::core;
using namespace inkshape::core::test_fixtures;

void BM_RedrawCurve(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> truth = sampled(cord, 199);  // 200 points
  const Camera first = camera(0), second = camera(90, 15);
  const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(truth, first), first);
  const std::vector<Eigen::Vector2d> stroke = drawn(truth, second);
  RedrawOptions o;
  o.matching = state.range(0) == 0 ? RedrawMatching::seed : RedrawMatching::monotone;
  for (auto _ : state) benchmark::DoNotOptimize(redraw_curve(curve, first, second, stroke, o));
  state.SetLabel(state.range(0) == 0 ? "seed matching" : "monotone matching");
}
BENCHMARK(BM_RedrawCurve)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CylinderMesh(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> backbone = sampled(cord, 120);
  const std::vector<CrossSection> sections =
      sections_along({{0, circle_section(0.3, 48)}, {1, star_section({{0.35, 0}, {-0.2, 0.3}, {-0.2, -0.3}}, 48)}},
                     arc_length_fractions(backbone));
  for (auto _ : state) benchmark::DoNotOptimize(generalized_cylinder(backbone, sections));
}
BENCHMARK(BM_CylinderMesh)->Unit(benchmark::kMillisecond);

// The cylinder as a blob (seed §4.2's mesh-to-implicit conversion): fit and polygonization.
// Arg 0: a round section all along; 1: the sharp case, a circle turning into a triangle.
void BM_CylinderToBlob(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> backbone = sampled(cord, 120);
  const std::vector<CrossSection> sections =
      state.range(0) == 0
          ? sections_along({{0, circle_section(0.3, 48)}}, arc_length_fractions(backbone), {1, 0.3})
          : sections_along({{0, circle_section(0.3, 48)}, {1, star_section({{0.35, 0}, {-0.2, 0.3}, {-0.2, -0.3}}, 48)}},
                           arc_length_fractions(backbone));
  std::size_t centres = 0;
  for (auto _ : state) {
    const Mesh tube = generalized_cylinder(backbone, sections);
    const MergedBlob b = blob_from_mesh(tube, 0.4, BlobOptions{});
    centres = b.centres;
    benchmark::DoNotOptimize(b);
  }
  state.counters["centres"] = static_cast<double>(centres);
}
BENCHMARK(BM_CylinderToBlob)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

