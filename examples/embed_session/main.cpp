// Embedding inkshape's core: feed strokes (here two circles drawn as a body and a head) to a
// session, undo and redo, and write the meshes, with no daemon, no tablet and no viewer.
//   embed_session OUT.glb
#include <cmath>
#include <cstdio>
#include <fstream>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"

namespace core = inkshape::core;

core::Stroke circle(double cx, double cy, double r) {
  core::Stroke s;
  for (int i = 0; i <= 120; ++i) {
    const double a = 2 * M_PI * i / 120;
    s.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 0.6, i * 0.008});
  }
  s.has_pressure = s.has_time = true;
  return s;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: embed_session OUT.glb\n");
    return 2;
  }
  core::Session session;  // blobs, 1024 x 768 canvas
  try {
    session.apply(core::op::StrokeOp{circle(480, 420, 160)});
    const auto head = session.apply(core::op::StrokeOp{circle(650, 260, 70)});
    session.apply(core::op::Undo{});
    session.apply(core::op::Redo{});
    std::printf("head: part %u, parent %u\n", head.created.at(0), session.scene().part(head.created.at(0)).parent);
    std::ofstream(argv[1], std::ios::binary) << core::export_scene(session.scene(), core::mesh_format_for(argv[1]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed_session: %s\n", e.what());
    return 1;
  }
  for (core::PartId id : session.scene().ids()) {
    const core::MeshTopology t = core::mesh_topology(session.scene().part(id).mesh());
    std::printf("part %u: %zu triangles, closed %d, genus %d\n", id, session.scene().part(id).mesh().triangles.size(),
                t.closed, t.genus);
    if (!t.closed || t.genus != 0) return 1;
  }
  return session.scene().size() == 2 ? 0 : 1;
}
