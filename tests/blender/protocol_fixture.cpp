// The fixture of frames the C++ codec writes, for the Blender add-on's own decoder
// (blender/inkshape_live/wire.py), and the check of frames that decoder's encoder writes.
//   protocol_fixture write SKETCH DIR   DIR/daemon_frames.bin and DIR/daemon_frames.json (what each holds)
//   protocol_fixture check DIR          decodes DIR/viewer_frames.bin, compares it with viewer_frames.json
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/host/daemon/scene_frames.h"
#include "inkshape/protocol/protocol.h"

namespace {

using namespace inkshape;
using nlohmann::json;

template <typename T>
json floats(const T& v) {
  json a = json::array();
  for (float x : v) a.push_back(static_cast<double>(x));
  return a;
}

// What a frame holds, as the add-on's decoder gives it (docs/protocol.md's field names).
json describe(const protocol::Frame& frame) {
  using namespace protocol;
  return std::visit(
      [](const auto& f) -> json {
        using F = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<F, Hello>) return {{"type", "hello"}, {"version", f.version}, {"name", f.name}};
        if constexpr (std::is_same_v<F, Ink>) {
          json pts = json::array();
          for (const auto& p : f.points) pts.insert(pts.end(), {p[0], p[1], p[2]});
          return {{"type", "ink"}, {"stroke", f.stroke}, {"state", static_cast<int>(f.state)}, {"points", pts}};
        }
        if constexpr (std::is_same_v<F, MeshFrame>)
          return {{"type", "mesh"},         {"part", f.part},
                  {"parent", f.parent},     {"transform", floats(f.transform)},
                  {"positions", floats(f.positions)}, {"normals", floats(f.normals)},
                  {"indices", f.indices}};
        if constexpr (std::is_same_v<F, Remove>) return {{"type", "remove"}, {"part", f.part}};
        if constexpr (std::is_same_v<F, Overlay>) {
          json curves = json::array();
          for (const auto& c : f.curves) {
            json pts = json::array();
            for (const auto& p : c.points) pts.insert(pts.end(), {p[0], p[1]});
            curves.push_back({{"label", c.label}, {"points", pts}});
          }
          return {{"type", "overlay"}, {"curves", curves}};
        }
        if constexpr (std::is_same_v<F, StatusMessage>) return {{"type", "status"}, {"mode", f.mode}, {"text", f.text}};
        if constexpr (std::is_same_v<F, SceneEnd>)
          return {{"type", "scene_end"}, {"parts", f.parts}, {"input_ended", f.input_ended}};
        if constexpr (std::is_same_v<F, PartInfo>)
          return {{"type", "part"}, {"part", f.part}, {"name", f.name}, {"colour", floats(f.colour)}};
        if constexpr (std::is_same_v<F, Command>)
          return {{"type", "command"}, {"kind", static_cast<int>(f.kind)}, {"argument", f.argument}};
        if constexpr (std::is_same_v<F, HandleDrag>)
          return {{"type", "handle_drag"}, {"x0", f.x0}, {"y0", f.y0}, {"x", f.x}, {"y", f.y},
                  {"state", static_cast<int>(f.state)}};
        if constexpr (std::is_same_v<F, ViewCamera>)
          return {{"type", "camera"}, {"rotation", floats(f.rotation)},
                  {"perspective", f.projection == ViewCamera::Projection::perspective},
                  {"eye_distance", f.eye_distance}};
      },
      frame);
}

// Every daemon -> viewer frame, with a real blob's mesh from the sketch's first stroke.
std::vector<protocol::Frame> daemon_frames(const std::string& sketch_path) {
  std::ifstream in(sketch_path);
  std::stringstream text;
  text << in.rdbuf();
  const core::Sketch sketch = core::parse_sketch_json(text.str());
  const core::View view;
  core::Scene scene;
  const core::PartId body = core::add_blob(scene, core::inflate_stroke(sketch.strokes.at(0), view, {}), view, "blob1");
  using namespace protocol;
  return {Hello{kVersion, "inkshaped 0.1"},
          Ink{1, Ink::State::drawing, {{512.5f, 384.25f, 0.5f}, {513, 385, 0.625f}}},
          Ink{1, Ink::State::ended, {}},
          host::part_info(scene, body),
          host::mesh_frame(scene, body),
          Overlay{{{0, {{1, 2}, {3, 4}}}, {1, {}}, {6, {{-5, 1e6f}}}}},
          Overlay{},
          StatusMessage{"contour", "1 part; 2 tees, 1 cusp (\xc3\xa9)"},
          SceneEnd{1, false},
          Remove{body},
          SceneEnd{0, true}};
}

int write(const std::string& sketch, const std::string& dir) {
  std::ofstream bin(dir + "/daemon_frames.bin", std::ios::binary);
  json expect = json::array();
  for (const auto& f : daemon_frames(sketch)) {
    const auto bytes = protocol::encode(f);
    bin.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    expect.push_back(describe(f));
  }
  std::ofstream(dir + "/daemon_frames.json") << expect.dump(1);
  return bin ? 0 : 1;
}

int check(const std::string& dir) {
  std::ifstream bin(dir + "/viewer_frames.bin", std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(bin)), {});
  const json expect = json::parse(std::ifstream(dir + "/viewer_frames.json"));
  protocol::FrameReader reader;
  reader.feed(bytes);
  std::size_t k = 0;
  for (;; ++k) {
    auto f = reader.next();
    if (!f) return std::cerr << "frame " << k << ": " << f.error().message << "\n", 1;
    if (!f->has_value()) break;
    if (k >= expect.size() || describe(**f) != expect[k])
      return std::cerr << "frame " << k << " decodes as " << describe(**f).dump() << "\n", 1;
  }
  if (k != expect.size() || reader.buffered() != 0) return std::cerr << k << " frames of " << expect.size() << "\n", 1;
  std::cout << k << " viewer frames decode as the add-on meant them\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "write" && argc == 4) return write(argv[2], argv[3]);
  if (what == "check" && argc == 3) return check(argv[2]);
  std::cerr << "usage: protocol_fixture write SKETCH DIR | check DIR\n";
  return 2;
}
