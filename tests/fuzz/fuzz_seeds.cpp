// Seeds that only the encoders can write well (docs/fuzzing.md): a frame of every protocol type
// and version, and serial frames of every request (host -> tablet) with the tablet's answers
// (tablet -> host). tests/fuzz/make_corpus.py writes the seeds made of files and calls this.
//   inkshape_fuzz_seeds OUT   writes OUT/protocol/*.bin and OUT/serial/*.bin
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "inkshape/device_proto/report_descriptor.h"
#include "inkshape/device_proto/serial_requests.h"
#include "inkshape/protocol/protocol.h"

namespace {

namespace fs = std::filesystem;
using namespace inkshape;

void write(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<std::streamsize>(bytes.size()));
}

/// One frame of every type the daemon and the viewers send, hello at every version.
std::vector<protocol::Frame> protocol_frames() {
  using namespace protocol;
  std::vector<Frame> out;
  for (std::uint16_t v = 1; v <= kVersion; ++v) out.push_back(Hello{v, v % 2 ? "inkshaped 0.1" : "inkshape-view 0.1"});
  out.push_back(Ink{3, Ink::State::drawing, {{10, 20, 0.5f}, {12, 22, 0.6f}}});
  out.push_back(Ink{3, Ink::State::ended, {}});
  MeshFrame mesh;
  mesh.part = 2;
  mesh.parent = 1;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  mesh.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  mesh.indices = {0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2};
  out.push_back(mesh);
  out.push_back(Remove{2});
  out.push_back(Overlay{{{1, {{0, 0}, {5, 5}, {9, 2}}}, {0, {{3, 3}}}}});
  out.push_back(StatusMessage{"contour", "2 tees, 1 cusp: alternative 1 of 3"});
  out.push_back(SceneEnd{7, true});
  out.push_back(PartInfo{3, "part3_blob3", part_colour(3)});
  for (auto [kind, arg] : {std::pair{Command::Kind::mode, "curves"}, {Command::Kind::undo, ""},
                           {Command::Kind::redo, ""}, {Command::Kind::choose_alternative, "2"},
                           {Command::Kind::export_scene, "/tmp/out"}, {Command::Kind::complete, ""}})
    out.push_back(Command{kind, arg});
  out.push_back(HandleDrag{10, 10, 40, 12, HandleDrag::State::moving});
  out.push_back(HandleDrag{10, 10, 40, 12, HandleDrag::State::released});
  out.push_back(ViewCamera{{0, 0, -1, 0, 1, 0, 1, 0, 0}, ViewCamera::Projection::perspective, 12});
  return out;
}

void write_protocol(const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<std::uint8_t> stream;
  int i = 0;
  for (const protocol::Frame& f : protocol_frames()) {
    const auto bytes = protocol::encode(f);
    write(dir / ("frame" + std::to_string(i++) + ".bin"), bytes);
    stream.insert(stream.end(), bytes.begin(), bytes.end());
  }
  write(dir / "stream.bin", stream);
}

std::vector<std::uint8_t> serial_frame(std::uint8_t kind, std::vector<std::uint8_t> data) {
  std::vector<std::uint8_t> out(device_proto::kMaxFrameSize);
  std::size_t n = 0;
  (void)device_proto::encode_frame(kind, data, out, &n);
  out.resize(n);
  return out;
}

/// Every request the host sends, each followed by the answer the tablet gives it.
void write_serial(const fs::path& dir) {
  using device_proto::FrameKind;
  fs::create_directories(dir);
  device_proto::TabletApp app;
  std::uint8_t capabilities[8] = {};
  std::size_t caps = 0;
  (void)app.get_feature(device_proto::kCapabilitiesReportId, capabilities, &caps);
  const std::pair<FrameKind, std::vector<std::uint8_t>> requests[] = {
      {FrameKind::get_identity, {}}, {FrameKind::get_descriptor, {0, 0}}, {FrameKind::get_descriptor, {48, 0}},
      {FrameKind::get_feature, {device_proto::kCapabilitiesReportId}}, {FrameKind::set_feature, {capabilities, capabilities + caps}},
      {FrameKind::start, {}},        {FrameKind::get_stats, {}},          {FrameKind::stop, {}},
      {FrameKind::get_feature, {9}}};
  std::vector<std::uint8_t> session;
  int i = 0;
  for (const auto& [kind, data] : requests) {
    auto bytes = serial_frame(static_cast<std::uint8_t>(kind), data);
    device_proto::FrameDecoder d;
    device_proto::Frame request;
    for (std::uint8_t b : bytes) d.push(b);
    std::vector<std::uint8_t> answer(device_proto::kMaxFrameSize);
    std::size_t n = 0;
    device_proto::LinkAction action;
    if (d.next(request) && answer_request(request, app, {}, answer, &n, &action) == device_proto::Status::ok) {
      answer.resize(n);
      bytes.insert(bytes.end(), answer.begin(), answer.end());
    }
    write(dir / ("request" + std::to_string(i++) + ".bin"), bytes);
    session.insert(session.end(), bytes.begin(), bytes.end());
  }
  session.push_back(0x00);  // line noise, then an input report
  const auto report = serial_frame(static_cast<std::uint8_t>(FrameKind::input_report), {1, 0x21, 0x10, 0, 0x20, 0});
  session.insert(session.end(), report.begin(), report.end());
  write(dir / "session.bin", session);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::printf("usage: inkshape_fuzz_seeds OUT\nwrites OUT/protocol and OUT/serial seed corpora\n");
    return argc == 2 ? 0 : 2;
  }
  write_protocol(fs::path(argv[1]) / "protocol");
  write_serial(fs::path(argv[1]) / "serial");
  return 0;
}
