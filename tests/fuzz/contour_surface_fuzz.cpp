// libFuzzer target: contour drawings (sketch/1) through the whole surface pipeline of seed
// §3.4-3.7: figural completion, triangulation, panels, paneling, embedding, inflation. The
// outcome is a surface or a documented exception (UncompletableDrawing, InvalidInput,
// NumericalFailure), never a crash; a surface is a closed mesh with finite vertices and its
// sheets in stack order. Drawings are kept small (at most 4 strokes and 200 points,
// docs/fuzzing.md) so that a run does real work.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/sketch/errors.h"

namespace {

using namespace inkshape::core;

bool small(const Sketch& sketch) {
  std::size_t points = 0;
  for (const Stroke& s : sketch.strokes) points += s.points.size();
  return sketch.strokes.size() <= 4 && points <= 200;
}

void check(const ContourSurface& surface) {
  const MeshTopology t = mesh_topology(surface.mesh);  // the independent oracle the tests use
  if (surface.mesh.empty() || surface.order_violations != 0 || !t.closed || !t.oriented) __builtin_trap();
  for (const auto& v : surface.mesh.positions)
    if (!v.allFinite()) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const HiddenCuspTable table = HiddenCuspTable::bundled();
  if (size > 32 * 1024) return 0;
  try {
    const Sketch sketch = parse_sketch_json(std::string_view(reinterpret_cast<const char*>(data), size));
    if (!small(sketch)) return 0;
    ContourSurfaceOptions options;
    options.completion.table = &table;
    check(build_contour_surface(sketch, options));
  } catch (const InvalidInput&) {
  } catch (const NumericalFailure&) {
  }
  return 0;
}
