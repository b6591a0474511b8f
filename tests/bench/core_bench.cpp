// Benchmarks of the modelling hot paths: blobs (seed chapter 4): stroke -> mesh, thin-plate fits of
// 500/1000/2000 constraints, polygonizing and remeshing, 300 small strokes, merging two blobs.
#include <cmath>
#include <fstream>
#include <sstream>

#include <benchmark/benchmark.h>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/scene/hierarchy.h"
#include "inkshape/protocol/protocol.h"

namespace {

using namespace inkshape::core;

Sketch load(const std::string& name) {
  std::ifstream in(std::string(INKSHAPE_SKETCHES) + "/" + name + ".json");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_sketch_json(ss.str());
}

Stroke circle(double cx, double cy, double r, int n = 400) {
  Stroke s;
  for (int i = 0; i <= n; ++i)
    s.points.push_back({cx + r * std::cos(2 * M_PI * i / n), cy + r * std::sin(2 * M_PI * i / n)});
  return s;
}

// The "400 px stroke": the bundled circle (401 points, radius 200 px), fit + polygonize.
void BM_StrokeToMesh(benchmark::State& state, const char* sketch) {
  const Sketch sk = load(sketch);
  const View view{sk.canvas};
  std::size_t tris = 0, evals = 0, centres = 0;
  for (auto _ : state) {
    Blob b = inflate_stroke(sk.strokes[0], view, {});
    tris = b.mesh.triangles.size();
    evals = b.stats.field_evaluations;
    centres = b.surface.centre_count();
    benchmark::DoNotOptimize(b);
  }
  state.counters["triangles"] = static_cast<double>(tris);
  state.counters["evaluations"] = static_cast<double>(evals);
  state.counters["centres"] = static_cast<double>(centres);
}
BENCHMARK_CAPTURE(BM_StrokeToMesh, circle, "circle")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StrokeToMesh, cigar, "cigar")->Unit(benchmark::kMillisecond);

void BM_AnimalSketch(benchmark::State& state) {
  const Sketch sk = load("animal_blobs");
  const View view{sk.canvas};
  for (auto _ : state)
    for (const Stroke& s : sk.strokes) benchmark::DoNotOptimize(inflate_stroke(s, view, {}));
}
BENCHMARK(BM_AnimalSketch)->Unit(benchmark::kMillisecond);

// The stress drawing: 300 closed strokes 16-80 px across, none overlapping.
void BM_ManySmallStrokes(benchmark::State& state) {
  const View view{};
  std::size_t tris = 0;
  for (auto _ : state) {
    tris = 0;
    for (int i = 0; i < 300; ++i) {
      const double d = 16 + (i * 37 % 65);
      tris +=
          inflate_stroke(circle(50 + (i % 20) * 48.0, 40 + (i / 20) * 46.0, d / 2, 32), view, {}).mesh.triangles.size();
    }
  }
  state.counters["triangles"] = static_cast<double>(tris);
}
BENCHMARK(BM_ManySmallStrokes)->Unit(benchmark::kMillisecond)->Iterations(1);

// The display mesh alone: polygonization at the seed's resolution, then the same at the coarse one
// the remesher starts from, then that remeshed (docs/implicit_surfaces.md §4).
void BM_BlobMeshStages(benchmark::State& state) {
  const Sketch sk = load("circle");
  const View view{sk.canvas};
  BlobOptions o;
  o.mesh.remesh = state.range(0) == 2;
  if (state.range(0) == 1)
    o.cells_per_width = o.mesh.polygonize_cells_per_width, o.max_cell = o.mesh.polygonize_max_cell;
  const Blob fitted = inflate_stroke(sk.strokes[0], view, o);
  std::size_t tris = 0;
  for (auto _ : state) {
    Blob b = polygonize_blob(fitted.surface, fitted.width, o);
    tris = b.mesh.triangles.size();
    benchmark::DoNotOptimize(b);
  }
  state.counters["triangles"] = static_cast<double>(tris);
}
BENCHMARK(BM_BlobMeshStages)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Zero and plus points on a sphere: n constraints.
std::vector<Constraint> sphere_constraints(int n) {
  std::vector<Constraint> c;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n / 2; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / (n / 2);
    const double r = std::sqrt(1.0 - y * y);
    const Eigen::Vector3d d(std::cos(golden * i) * r, y, std::sin(golden * i) * r);
    c.push_back({d, 0.0});
    c.push_back({1.05 * d, 1.0});
  }
  return c;
}

void BM_RbfFit(benchmark::State& state) {
  const auto c = sphere_constraints(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(VariationalImplicit::fit(c));
}
BENCHMARK(BM_RbfFit)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_RbfEvaluate(benchmark::State& state) {
  const auto f = VariationalImplicit::fit(sphere_constraints(static_cast<int>(state.range(0))));
  Eigen::Vector3d x(0.3, 0.2, 0.1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.value(x));
    x.x() += 1e-9;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RbfEvaluate)->Arg(500)->Arg(1000);

// Merges a copy of `base`'s parts 1 and 2 each iteration; counters: samples, centres, error.
void run_merges(benchmark::State& state, const Scene& base, const View& view) {
  MergeReport r;
  for (auto _ : state) {
    Scene scene = base;
    r = merge_parts(scene, {1, 2}, {}, {}, view, {});
  }
  state.counters["candidates"] = static_cast<double>(r.candidates);
  state.counters["centres"] = static_cast<double>(r.centres);
  state.counters["max_error_px"] = r.max_error * view.pixels_per_unit();
}

// Two overlapping blobs of 110 px radius, automatic merge (sample, select centres, fit, polygonize).
void BM_MergeTwoBlobs(benchmark::State& state) {
  const View view{};
  Scene base;
  add_blob(base, inflate_stroke(circle(420, 400, 110), view, {}), view, "a");
  add_blob(base, inflate_stroke(circle(580, 400, 110), view, {}), view, "b");
  run_merges(state, base, view);
}
BENCHMARK(BM_MergeTwoBlobs)->Unit(benchmark::kMillisecond);

// The animal's body and tail (a big and a small blob).
void BM_MergeBodyAndTail(benchmark::State& state) {
  const Sketch sk = load("animal_blobs");
  const View view{sk.canvas};
  Scene base;
  add_blob(base, inflate_stroke(sk.strokes[0], view, {}), view, "body");
  add_blob(base, inflate_stroke(sk.strokes[6], view, {}), view, "tail");
  run_merges(state, base, view);
}
BENCHMARK(BM_MergeBodyAndTail)->Unit(benchmark::kMillisecond);

// What comes after the meshes, with the seed's meshes (Arg 0: polygonized at its resolution) and
// the display meshes (Arg 1: remeshed, docs/implicit_surfaces.md §4), for the animal's 7 blobs:
// the hierarchy's rasterizer over every part (seed §4.3.2), the exports, and the mesh frames the
// daemon's mesh server encodes for a viewer.
Scene animal_scene(bool display_meshes, const View& view) {
  const Sketch sk = load("animal_blobs");
  BlobOptions o;
  o.mesh.remesh = display_meshes;
  Scene scene;
  for (std::size_t i = 0; i < sk.strokes.size(); ++i)
    add_blob(scene, inflate_stroke(sk.strokes[i], view, o), view, "part" + std::to_string(i));
  return scene;
}

std::size_t scene_triangles(const Scene& scene) {
  std::size_t n = 0;
  for (PartId id : scene.ids()) n += scene.part(id).mesh().triangles.size();
  return n;
}

void BM_AnimalRasterize(benchmark::State& state) {
  const Sketch sk = load("animal_blobs");
  const View view{sk.canvas};
  const Scene scene = animal_scene(state.range(0) == 1, view);
  for (auto _ : state)
    for (PartId id : scene.ids()) benchmark::DoNotOptimize(rasterize_silhouette(scene.world_mesh(id), view));
  state.counters["triangles"] = static_cast<double>(scene_triangles(scene));
}
BENCHMARK(BM_AnimalRasterize)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The hierarchy's parent search (seed §4.3.2) for one more 400 px circle over a pile of N of them,
// every one a candidate: the daemon's pile of strokes (daemon_bench) without the rest. Second
// argument 1: with the session's silhouette cache, warm (the pile's parts were seen before).
void BM_ChooseParentInAPile(benchmark::State& state) {
  const View view{};
  const Blob blob = inflate_stroke(circle(512, 384, 200, 120), view, {});
  Scene scene;
  for (int i = 0; i < state.range(0); ++i) add_blob(scene, blob, view, "part" + std::to_string(i));
  SilhouetteCache cache;
  SilhouetteCache* used = state.range(1) == 1 ? &cache : nullptr;
  if (used) choose_parent(scene, blob.mesh, view, {}, used);
  for (auto _ : state) benchmark::DoNotOptimize(choose_parent(scene, blob.mesh, view, {}, used));
}
BENCHMARK(BM_ChooseParentInAPile)->Args({10, 0})->Args({50, 0})->Args({50, 1})->Unit(benchmark::kMillisecond);

void BM_AnimalExport(benchmark::State& state) {
  const Sketch sk = load("animal_blobs");
  const View view{sk.canvas};
  const Scene scene = animal_scene(state.range(0) == 1, view);
  const MeshFormat format = state.range(1) == 0 ? MeshFormat::glb : MeshFormat::obj;
  std::size_t bytes = 0;
  for (auto _ : state) bytes = export_scene(scene, format).size();
  state.counters["triangles"] = static_cast<double>(scene_triangles(scene));
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_AnimalExport)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond);

void BM_AnimalMeshFrames(benchmark::State& state) {
  const Sketch sk = load("animal_blobs");
  const View view{sk.canvas};
  const Scene scene = animal_scene(state.range(0) == 1, view);
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    for (PartId id : scene.ids()) {
      const Mesh& m = scene.part(id).mesh();
      inkshape::protocol::MeshFrame f;
      f.part = id;
      for (std::size_t v = 0; v < m.positions.size(); ++v)
        for (int k = 0; k < 3; ++k) {
          f.positions.push_back(static_cast<float>(m.positions[v][k]));
          f.normals.push_back(static_cast<float>(m.normals.empty() ? 0.0 : m.normals[v][k]));
        }
      for (const auto& t : m.triangles) f.indices.insert(f.indices.end(), t.begin(), t.end());
      bytes += inkshape::protocol::encode(inkshape::protocol::Frame{std::move(f)}).size();
    }
  }
  state.counters["triangles"] = static_cast<double>(scene_triangles(scene));
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_AnimalMeshFrames)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace


// Figural completion (seed §3.4): the bean, and rows of overlapping ellipsoids (oracle drawings)
// with 2 (n - 1) tees: 10 and 16 endpoints.
#include "inkshape/core/completion/figural_completion.h"

#include "../core/visible_contours.h"

static void BM_CompleteBean(benchmark::State& state) {
  std::ifstream in(std::string(INKSHAPE_SKETCHES) + "/bean.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const inkshape::core::Sketch s = inkshape::core::parse_sketch_json(ss.str());
  for (auto _ : state) benchmark::DoNotOptimize(inkshape::core::complete_figure(s));
}
BENCHMARK(BM_CompleteBean)->Unit(benchmark::kMillisecond);

static void BM_CompleteEllipsoidRow(benchmark::State& state) {
  namespace o = inkshape::core::test_oracle;
  std::vector<o::SurfaceMesh> row;
  const int n = static_cast<int>(state.range(0));
  for (int i = 0; i < n; ++i)
    row.push_back(o::transformed(o::ellipsoid(0.45, 0.7, 0.4, 96, 48), Eigen::Matrix3d::Identity(),
                                 {-2.4 + 0.6 * i, 0.15 * (i % 2), -1.0 * i}));
  const o::OracleDrawing d = o::visible_contours(row);
  const auto j = inkshape::core::find_junctions(d.sketch);
  state.counters["endpoints"] = static_cast<double>(j.endpoints.size());
  for (auto _ : state) benchmark::DoNotOptimize(inkshape::core::complete_figure(d.sketch));
}
BENCHMARK(BM_CompleteEllipsoidRow)->Arg(6)->Arg(9)->Unit(benchmark::kMillisecond);

// The cleanup of a hand-drawn contour drawing before completion (docs/contour_labels.md §3): the
// tilted torus drawn by hand (tests/core/hand_drawn.h) with a tablet's dense sampling, about 2,000
// points in 5 strokes.
#include "../core/hand_drawn.h"

static void BM_ContourCleanup(benchmark::State& state) {
  namespace o = inkshape::core::test_oracle;
  const inkshape::core::Sketch exact =
      o::visible_contours({o::transformed(o::torus(1.5, 0.55), o::rotation_x(66), {0, 0, 0})}).sketch;
  inkshape::core::test_hand::HandOptions dense;
  dense.spacing_min_px = 0.8, dense.spacing_max_px = 1.6;
  const inkshape::core::Sketch hand = inkshape::core::test_hand::hand_drawn(exact, 1, dense);
  std::size_t points = 0;
  for (const auto& st : hand.strokes) points += st.points.size();
  state.counters["points"] = static_cast<double>(points);
  state.counters["strokes"] = static_cast<double>(hand.strokes.size());
  for (auto _ : state) benchmark::DoNotOptimize(inkshape::core::clean_contour_strokes(hand));
}
BENCHMARK(BM_ContourCleanup)->Unit(benchmark::kMillisecond);

static void BM_HiddenCuspLookup(benchmark::State& state) {
  const auto t = inkshape::core::HiddenCuspTable::bundled();
  double a = 0;
  for (auto _ : state) {
    a += 0.001;
    benchmark::DoNotOptimize(t.locate({400, 300}, {1, 0}, {420 + 100 * std::cos(a), 450},
                                      {std::cos(3 * a), std::sin(3 * a)}, BranchSide::right));
  }
}
BENCHMARK(BM_HiddenCuspLookup);

// Contour surfaces (seed §3.5-3.7): strokes to final mesh for the bean (one tee, one cusp) and the
// torus tilted to show two tees and two cusps, with each stage's mean time as a counter.
#include "inkshape/core/contour/contour_surface.h"

static void run_contour(benchmark::State& state, const inkshape::core::Sketch& s,
                        inkshape::core::ContourInflation inflation) {
  inkshape::core::ContourSurfaceOptions o;
  o.inflation = inflation;
  inkshape::core::ContourStageTimes sum;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const inkshape::core::ContourSurface c = inkshape::core::build_contour_surface(s, o);
    const auto& t = c.times;
    sum.completion += t.completion, sum.triangulation += t.triangulation, sum.panels += t.panels;
    sum.paneling += t.paneling, sum.embedding += t.embedding, sum.inflation += t.inflation, sum.mesh += t.mesh;
    triangles = c.mesh.triangles.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["completion_ms"] = sum.completion / n;
  state.counters["triangulation_ms"] = sum.triangulation / n;
  state.counters["panels_ms"] = sum.panels / n;
  state.counters["paneling_ms"] = sum.paneling / n;
  state.counters["embedding_ms"] = sum.embedding / n;
  state.counters["inflation_ms"] = sum.inflation / n;
  state.counters["mesh_ms"] = sum.mesh / n;
  state.counters["triangles"] = static_cast<double>(triangles);
}

static inkshape::core::Sketch bean_sketch() {
  std::ifstream in(std::string(INKSHAPE_SKETCHES) + "/bean.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return inkshape::core::parse_sketch_json(ss.str());
}

static inkshape::core::Sketch tilted_torus_sketch() {
  namespace o = inkshape::core::test_oracle;
  return o::visible_contours({o::transformed(o::torus(1.5, 0.55), o::rotation_x(66), {0, 0, 0})}).sketch;
}

static void BM_ContourBean(benchmark::State& state) {
  run_contour(state, bean_sketch(), inkshape::core::ContourInflation::energy);
}
BENCHMARK(BM_ContourBean)->Unit(benchmark::kMillisecond);

static void BM_ContourBeanMassSpring(benchmark::State& state) {
  run_contour(state, bean_sketch(), inkshape::core::ContourInflation::mass_spring);
}
BENCHMARK(BM_ContourBeanMassSpring)->Unit(benchmark::kMillisecond);

static void BM_ContourTiltedTorus(benchmark::State& state) {
  run_contour(state, tilted_torus_sketch(), inkshape::core::ContourInflation::energy);
}
BENCHMARK(BM_ContourTiltedTorus)->Unit(benchmark::kMillisecond);

// Dragging a hidden control point of the bean (seed §3.8): one move_control_point, from the
// moved contour's rule checks to the rebuilt surface part.
#include "inkshape/core/scene/session.h"

static void BM_ContourDragControlPoint(benchmark::State& state) {
  namespace c = inkshape::core;
  const c::Sketch bean = bean_sketch();
  c::SessionOptions o;
  o.canvas = bean.canvas;
  c::Session s(o);
  s.apply(c::op::ModeOp{c::Mode::contour});
  s.apply(c::op::ContourStroke{bean.strokes[0]});
  const c::PartId id = s.apply(c::op::Complete{}).created[0];
  const Eigen::Vector2d control = c::complete_figure(bean).configurations[0].hidden[0].pieces[1].p[1];
  int k = 0;
  for (auto _ : state) {
    const double dx = (k++ % 2 == 0) ? 4.0 : -2.0;
    benchmark::DoNotOptimize(s.apply(c::op::MoveControlPoint{id, {0, 1, 1, control + Eigen::Vector2d(dx, -dx)}}));
  }
}
BENCHMARK(BM_ContourDragControlPoint)->Unit(benchmark::kMillisecond);
