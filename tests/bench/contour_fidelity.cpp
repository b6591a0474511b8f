// contour_fidelity: how close inkshape's contour surfaces come to the true surfaces of the sweep's
// drawings (tests/core/oracle_surfaces.h: the true visible contours of tori at every tilt, beans,
// ellipsoids, bodies with legs, chains, a genus-2 surface, capsules, teardrops). Per drawing: the
// mean and 95th-percentile distance between the two surfaces (both ways, after the best shift in
// depth, which a drawing cannot tell) over the drawing's width; the share of edges bending more
// than 20 degrees and the largest bend (the true surface's 99th percentile beside it); whether the
// topology is the truth's; the time from strokes to mesh. Prints a Markdown table. Not a test: a
// measurement.
//   contour_fidelity [--inflation energy|mass-spring] [--inflation-c C] [--layer-step S] [--folded-layer-step K] [--offset-smoothing R] [--no-round-sections] [--no-tilt] [--remesh] [--hand SEED] [--only TEXT] [--render DIR] [--where] [--fold-rows F,F,...]
// --inflation-c, --layer-step, --folded-layer-step, --offset-smoothing, --no-tilt and --no-round-sections set
// EnergyInflationOptions' inflation, layer_step, folded_layer_step, offset_smoothing, tilt_rings and
// round_sections; --remesh remeshes each surface (ContourSurfaceOptions::remesh); --hand SEED draws
// each contour by hand first (tests/core/hand_drawn.h); --only keeps the drawings whose name
// contains TEXT; --render writes DIR/<drawing>.png: the true surface (blue) and ours (orange) side
// by side, seen as drawn, from the side and from above; --where adds a line per drawing saying where its edges
// over 20 degrees are (near which junction, on a fold, inside) and paints them red in the pictures,
// and with --render writes DIR/<drawing>_bend.png, a close-up of the largest bend with its triangles;
// --fold-rows sets PlanarTriangulationOptions::fold_rows (fractions of the spacing).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/panels.h"
#include "inkshape/core/contour/planar_triangulation.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/util/allocator_policy.h"

#include "../core/hand_drawn.h"
#include "../core/mesh_angles.h"
#include "../core/oracle_surfaces.h"
#include "mesh_render.h"

namespace {

using namespace inkshape::core;
using namespace inkshape::core::test_oracle;

struct Row {
  fidelity::SurfaceDistance distance;
  fidelity::Bending ours, truth;
  bool topology = false;
  double slivers = 0;  // share of triangles with an angle under 5 degrees in 3D
  double ms = 0;
  bool mirrored = false;  // measured against the truth mirrored in depth (mirror_draws_the_same)
};

std::string slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

/// The triangles of `m` beside an edge that bends more than 20 degrees.
std::vector<bool> beside_bends(const Mesh& m) {
  std::map<std::pair<int, int>, std::vector<std::size_t>> faces;
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = static_cast<int>(m.triangles[f][c]), b = static_cast<int>(m.triangles[f][(c + 1) % 3]);
      faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<bool> out(m.triangles.size(), false);
  for (const auto& [a, b] : fidelity::bent_edges(m.positions, m.triangles, 20))
    for (std::size_t f : faces[{std::min(a, b), std::max(a, b)}]) out[f] = true;
  return out;
}

/// Ours as two shapes to draw, moved dz in depth: orange, and (with `bends`) red beside the edges
/// bending more than 20 degrees; `wire` draws their triangles.
std::vector<render::Shape> shapes_of(const Mesh& ours, double dz, bool bends, bool wire) {
  render::Shape mine{{}, {}, {0.9, 0.6, 0.35}, wire}, bent{{}, {}, {0.9, 0.1, 0.1}, wire};
  for (const auto& p : ours.positions) mine.p.push_back(p + Eigen::Vector3d(0, 0, dz));
  bent.p = mine.p;
  const std::vector<bool> marked = bends ? beside_bends(ours) : std::vector<bool>(ours.triangles.size(), false);
  for (std::size_t f = 0; f < ours.triangles.size(); ++f) {
    const auto& t = ours.triangles[f];
    (marked[f] ? bent : mine).t.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
  }
  return {mine, bent};
}

void render(const std::string& path, const OracleScene& scene, const Mesh& ours, double dz, bool bends) {
  std::vector<render::Shape> truth_shapes;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& m : scene.meshes) {
    truth_shapes.push_back({m.p, m.t, {0.45, 0.6, 0.85}});
    for (const auto& p : m.p) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const std::vector<render::Shape> ours_shapes = shapes_of(ours, dz, bends, false);
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const int s = 240;
  const double scale = 0.9 * s / (hi - lo).maxCoeff();
  render::Picture pic(2 * s, 3 * s);
  const Eigen::Matrix3d views[3] = {Eigen::Matrix3d::Identity(), rotation_y(-90), rotation_x(70) * rotation_y(-30)};
  for (int v = 0; v < 3; ++v) {
    render::draw(pic, 0, v * s, s, truth_shapes, views[v], centre, scale);
    render::draw(pic, s, v * s, s, ours_shapes, views[v], centre, scale);
  }
  render::write_png(pic, path);
}

/// A close-up of the edge that bends most: ours flat-shaded with its triangles drawn, over a
/// twentieth of its diagonal (about 3 spacings), seen as drawn, from the side, from above and from
/// below-left; the bent triangles red.
void render_largest_bend(const std::string& path, const Mesh& ours) {
  double largest = -1;
  std::pair<int, int> at{0, 0};
  fidelity::for_each_dihedral_angle(ours.positions, ours.triangles, [&](const std::pair<int, int>& e, double angle) {
    if (angle > largest) largest = angle, at = e;
  });
  const Eigen::Vector3d centre = 0.5 * (ours.positions[static_cast<std::size_t>(at.first)] +
                                        ours.positions[static_cast<std::size_t>(at.second)]);
  const std::vector<render::Shape> shapes = shapes_of(ours, 0, true, true);
  const auto [lo, hi] = ours.bounds();
  const int s = 320;
  render::Picture pic(2 * s, 2 * s);
  const Eigen::Matrix3d views[4] = {Eigen::Matrix3d::Identity(), rotation_y(-90), rotation_x(70),
                                    rotation_x(-50) * rotation_y(40)};
  for (int v = 0; v < 4; ++v)
    render::draw(pic, (v % 2) * s, (v / 2) * s, s, shapes, views[v], centre, 20.0 * s / (hi - lo).norm());
  render::write_png(pic, path);
}

/// Where the edges bending more than 20 degrees lie, printed under the drawing's row: within 1, 2
/// or 4 spacings of a tee, a visible or a hidden cusp (the nearest), on a fold elsewhere, or inside.
void print_bends(const ContourSurface& s, const ContourSurfaceOptions& o) {
  const LabeledDrawing& d = s.completion.configurations[static_cast<std::size_t>(s.alternative)].drawing;
  const PlanarTriangulation t = triangulate_drawing(d, o.triangulation);
  const Paneling p = build_paneling(d, t, find_panels(d, t));
  int counts[5][3] = {};
  double largest = 0, largest_at = 0;
  int largest_kind = 0;
  fidelity::for_each_dihedral_angle(s.mesh.positions, s.mesh.triangles, [&](const std::pair<int, int>& e, double angle) {
    if (angle <= 20) return;
    const auto a = static_cast<std::size_t>(e.first), b = static_cast<std::size_t>(e.second);
    const Eigen::Vector2d mid = 0.5 * (t.points[p.point[a]] + t.points[p.point[b]]);
    double nearest = 1e300;
    int kind = 3;
    for (const DrawingVertex& v : d.vertices) {
      const double dist = (to_plane(v.position) - mid).norm() / t.spacing_px;
      if (v.kind != VertexKind::loop && dist < 4 && dist < nearest) nearest = dist, kind = static_cast<int>(v.kind);
    }
    if (kind == 3 && !p.on_fold[a] && !p.on_fold[b]) kind = 4;
    ++counts[kind][nearest < 1 ? 0 : nearest < 2 ? 1 : 2];
    if (angle > largest) largest = angle, largest_kind = kind, largest_at = kind < 3 ? nearest : 0;
  });
  const char* names[5] = {"tee", "visible cusp", "hidden cusp", "fold", "inside"};
  std::printf("|   bends, within 1/2/4 spacings of a |");
  for (int k = 0; k < 3; ++k) std::printf(" %s %d/%d/%d |", names[k], counts[k][0], counts[k][1], counts[k][2]);
  std::printf(" %s %d | %s %d | largest: %.0f° %s", names[3], counts[3][2], names[4], counts[4][2], largest,
              names[largest_kind]);
  if (largest_kind < 3) std::printf(" (%.1f spacings)", largest_at);
  std::printf(" ||\n");
}

std::vector<Eigen::Vector3d> every_16th(const std::vector<Eigen::Vector3d>& p) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < p.size(); i += 16) out.push_back(p[i]);
  return out;
}

/// The scene with every 16th point of its surfaces (enough for distance_to_truth to tell which of
/// two truths is nearer).
OracleScene sparse(OracleScene scene) {
  for (SurfaceMesh& m : scene.meshes) m.p = every_16th(m.p);
  return scene;
}

Row measure(const OracleScene& scene, const OracleDrawing& d, const Sketch& drawn, const ContourSurfaceOptions& o,
            const char* render_dir, bool where) {
  Row row;
  std::vector<double> truth_angles;
  for (const auto& m : scene.meshes) {
    const auto a = fidelity::dihedral_angles(m.p, m.t);
    truth_angles.insert(truth_angles.end(), a.begin(), a.end());
  }
  const auto t0 = std::chrono::steady_clock::now();
  const ContourSurface s = build_contour_surface(drawn, o);
  row.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // A drawing without junctions does not tell the truth from its mirror in depth: the nearer is
  // told on every 16th point (a far surface makes the nearest-point search slow), then measured.
  const OracleScene mirror = mirror_draws_the_same(scene, d) ? mirrored_in_depth(scene) : OracleScene{};
  row.mirrored = !mirror.meshes.empty() && distance_to_truth(every_16th(s.mesh.positions), sparse(mirror)).mean <
                                               distance_to_truth(every_16th(s.mesh.positions), sparse(scene)).mean;
  const OracleScene& truth = row.mirrored ? mirror : scene;
  row.distance = distance_to_truth(s.mesh.positions, truth);
  row.ours = fidelity::bending(fidelity::dihedral_angles(s.mesh.positions, s.mesh.triangles));
  row.truth = fidelity::bending(truth_angles);
  row.slivers = test_fixtures::share_with_angle_under(s.mesh, 5);
  const MeshTopology top = mesh_topology(s.mesh);
  row.topology = top.genus == expected_genus(scene, d) && top.components == scene.components;
  // A remeshed surface's vertices are no longer the paneling's, which print_bends maps to the drawing.
  if (where && !s.remeshed) print_bends(s, o);
  if (render_dir) render(std::string(render_dir) + "/" + slug(scene.name) + ".png", truth, s.mesh, row.distance.shift, where);
  if (render_dir && where) render_largest_bend(std::string(render_dir) + "/" + slug(scene.name) + "_bend.png", s.mesh);
  return row;
}

struct Args {
  ContourSurfaceOptions o;
  const char* only = nullptr;
  const char* render_dir = nullptr;
  bool where = false;
  long hand_seed = -1;
};

/// The command line, or nothing (after the usage on stderr) when it holds an unknown argument.
std::optional<Args> parse_args(int argc, char** argv) {
  Args r;
  ContourSurfaceOptions& o = r.o;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--inflation") && i + 1 < argc)
      o.inflation = !std::strcmp(argv[++i], "mass-spring") ? ContourInflation::mass_spring : ContourInflation::energy;
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      r.only = argv[++i];
    else if (!std::strcmp(argv[i], "--render") && i + 1 < argc)
      r.render_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--hand") && i + 1 < argc)
      r.hand_seed = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--layer-step") && i + 1 < argc)
      o.energy.layer_step = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--offset-smoothing") && i + 1 < argc)
      o.energy.offset_smoothing = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--folded-layer-step") && i + 1 < argc)
      o.energy.folded_layer_step = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--fold-rows") && i + 1 < argc) {
      o.triangulation.fold_rows.clear();
      for (char* f = std::strtok(argv[++i], ","); f; f = std::strtok(nullptr, ",")) o.triangulation.fold_rows.push_back(std::atof(f));
    } else if (!std::strcmp(argv[i], "--where"))
      r.where = true;
    else if (!std::strcmp(argv[i], "--no-tilt"))
      o.energy.tilt_rings = false;
    else if (!std::strcmp(argv[i], "--no-round-sections"))
      o.energy.round_sections = false;
    else if (!std::strcmp(argv[i], "--remesh"))
      o.remesh = true;
    else if (!std::strcmp(argv[i], "--inflation-c") && i + 1 < argc)
      o.energy.inflation = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: contour_fidelity [--inflation energy|mass-spring] [--inflation-c C] [--layer-step S] [--folded-layer-step K] [--offset-smoothing R] [--no-round-sections] [--no-tilt] [--remesh] [--hand SEED] [--only TEXT] [--render DIR] [--where] [--fold-rows F,F,...]\n");
      return std::nullopt;
    }
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  static_cast<void>(inkshape::util::keep_freed_memory());  // as the programs run (docs/architecture.md, "Memory")
  const std::optional<Args> args = parse_args(argc, argv);
  if (!args) return 2;
  const auto& [o, only, render_dir, where, hand_seed] = *args;
  std::printf("| drawing | mean / width | p95 / width | edges > 20° | largest bend | true p99 | slivers < 5° | topology | time |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  int rows = 0;
  double worst_mean = 0, worst_p95 = 0, worst_share = 0, worst_bend = 0, worst_slivers = 0;
  for (const OracleScene& scene : fidelity_scenes()) {
    if (only && scene.name.find(only) == std::string::npos) continue;
    const OracleDrawing d = visible_contours(scene.meshes);
    if (!d.degenerate.empty()) {
      std::printf("| %s | (at a visual event: %s) ||||||||\n", scene.name.c_str(), d.degenerate.c_str());
      continue;
    }
    try {
      const Sketch drawn = hand_seed < 0 ? d.sketch : test_hand::hand_drawn(d.sketch, static_cast<std::uint32_t>(hand_seed));
      const Row r = measure(scene, d, drawn, o, render_dir, where);
      std::printf("| %s | %.1f %%%s | %.1f %% | %.2f %% | %.0f° | %.1f° | %.2f %% | %s | %.0f ms |\n", scene.name.c_str(),
                  100 * r.distance.mean, r.mirrored ? " (mirror)" : "", 100 * r.distance.p95, 100 * r.ours.over_20, r.ours.max, r.truth.p99,
                  100 * r.slivers, r.topology ? "as true" : "WRONG", r.ms);
      worst_mean = std::max(worst_mean, r.distance.mean), worst_p95 = std::max(worst_p95, r.distance.p95);
      worst_share = std::max(worst_share, r.ours.over_20), worst_bend = std::max(worst_bend, r.ours.max);
      worst_slivers = std::max(worst_slivers, r.slivers);
      ++rows;
    } catch (const std::exception& e) {
      std::printf("| %s | failed: %s ||||||||\n", scene.name.c_str(), e.what());
    }
    std::fflush(stdout);
  }
  std::printf("\n%d drawings; worst: mean %.1f %%, p95 %.1f %%, edges > 20° %.2f %%, bend %.0f°, slivers %.2f %%\n",
              rows, 100 * worst_mean, 100 * worst_p95, 100 * worst_share, worst_bend, 100 * worst_slivers);
}
