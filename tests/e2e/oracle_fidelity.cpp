// oracle_fidelity: the contour-fidelity sweep's drawings for the end-to-end tests
// (tests/core/oracle_surfaces.h, docs/contour_surfaces.md §5).
//   oracle_fidelity sketch NAME OUT.json   the true visible contour of sweep drawing NAME, as sketch/1
//   oracle_fidelity check NAME MESH.obj MAX_MEAN MAX_BEND [MAX_SHARE]
//                                          the OBJ's mean distance to the true surface (both ways,
//                                          after the best depth shift, over the width) at most
//                                          MAX_MEAN, no edge bending more than MAX_BEND degrees, and
//                                          at most MAX_SHARE of the edges over 20 degrees (default 1)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/util/text_file.h"

#include "../core/oracle_surfaces.h"

namespace {

using namespace inkshape::core::test_oracle;
namespace fidelity = inkshape::core::fidelity;

struct ObjMesh {
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> t;
};

ObjMesh read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  ObjMesh m;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Eigen::Vector3d q;
      s >> q.x() >> q.y() >> q.z();
      m.p.push_back(q);
    } else if (tag == "f") {
      std::array<int, 3> f{};
      for (int& i : f) {
        std::string corner;
        s >> corner;
        i = std::stoi(corner.substr(0, corner.find('/'))) - 1;
      }
      m.t.push_back(f);
    }
  }
  if (m.t.empty()) throw std::runtime_error(path + " has no faces");
  return m;
}

int check(const std::string& name, const std::string& obj, double max_mean, double max_bend, double max_share) {
  const ObjMesh ours = read_obj(obj);
  const std::vector<OracleScene> scenes = fidelity_scenes();
  const auto d = distance_to_truth(ours.p, scene_named(scenes, name));
  const auto b = fidelity::bending(fidelity::dihedral_angles(ours.p, ours.t));
  std::printf("%s: mean %.2f %%, p95 %.2f %% of the width from the truth; edges > 20 degrees %.2f %%, largest %.0f\n",
              name.c_str(), 100 * d.mean, 100 * d.p95, 100 * b.over_20, b.max);
  return d.mean <= max_mean && b.max <= max_bend && b.over_20 <= max_share ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "sketch" && argc == 4) {
      const std::vector<OracleScene> scenes = fidelity_scenes();
      const auto drawing = visible_contours(scene_named(scenes, argv[2]).meshes);
      if (!drawing.degenerate.empty()) throw std::runtime_error(std::string(argv[2]) + ": " + drawing.degenerate);
      if (auto w = inkshape::util::write_file_atomic(argv[3], inkshape::core::to_sketch_json(drawing.sketch)); !w)
        throw std::runtime_error(w.error().message);
      return 0;
    }
    if (cmd == "check" && (argc == 6 || argc == 7))
      return check(argv[2], argv[3], std::atof(argv[4]), std::atof(argv[5]), argc == 7 ? std::atof(argv[6]) : 1.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "oracle_fidelity: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr,
               "usage: oracle_fidelity sketch NAME OUT.json\n"
               "       oracle_fidelity check NAME MESH.obj MAX_MEAN MAX_BEND [MAX_SHARE]\n");
  return 2;
}
