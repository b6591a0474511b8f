#include "inkshape/protocol/protocol.h"

#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace inkshape::protocol {
namespace {

std::vector<Frame> samples() {
  MeshFrame m;
  m.part = 7;
  m.parent = 1;
  m.transform[12] = 0.5f;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  m.indices = {0, 1, 2};
  Overlay o;
  o.curves = {{1, {{1, 2}, {3, 4}}}, {2, {}}};
  return {Hello{kVersion, "inkshaped test"},
          Ink{3, Ink::State::drawing, {{1, 2, 0.5f}, {3, 4, 0.75f}}},
          Ink{3, Ink::State::cancelled, {}},
          m,
          Remove{9},
          o,
          StatusMessage{"blobs", "7 parts"},
          SceneEnd{7},
          PartInfo{7, "part7_blob7", part_colour(7)},
          Command{Command::Kind::mode, "contour"},
          Command{Command::Kind::undo, ""},
          Command{Command::Kind::complete, ""},
          HandleDrag{612.5f, 300.25f, 620, 296, HandleDrag::State::moving},
          HandleDrag{612.5f, 300.25f, 630, 290, HandleDrag::State::released},
          ViewCamera{{0, 0, -1, 0, 1, 0, 1, 0, 0}, ViewCamera::Projection::perspective, 12.5f}};
}

TEST(Protocol, EveryFrameRoundTrips) {
  for (const Frame& f : samples()) {
    const auto bytes = encode(f);
    FrameReader r;
    r.feed(bytes);
    auto got = r.next();
    ASSERT_TRUE(got) << got.error().message;
    ASSERT_TRUE(got->has_value());
    EXPECT_EQ(**got, f);
    EXPECT_EQ(r.buffered(), 0u);
  }
}

TEST(Protocol, AStreamFedOneByteAtATimeGivesTheSameFrames) {
  std::vector<std::uint8_t> stream;
  for (const Frame& f : samples()) {
    const auto b = encode(f);
    stream.insert(stream.end(), b.begin(), b.end());
  }
  FrameReader r;
  std::vector<Frame> got;
  for (std::uint8_t byte : stream) {
    r.feed(std::span(&byte, 1));
    while (true) {
      auto f = r.next();
      ASSERT_TRUE(f) << f.error().message;
      if (!f->has_value()) break;
      got.push_back(**f);
    }
  }
  EXPECT_EQ(got, samples());
}

TEST(Protocol, TruncatedPayloadsAreErrorsNotCrashes) {
  for (const Frame& f : samples()) {
    const auto bytes = encode(f);
    std::uint16_t type;
    std::memcpy(&type, bytes.data() + 4, 2);
    const std::span<const std::uint8_t> payload(bytes.data() + 6, bytes.size() - 6);
    for (std::size_t n = 0; n < payload.size(); ++n) {
      auto d = decode(type, payload.first(n));
      // Shorter payloads are errors, except where a prefix happens to be a valid frame (empty strings).
      if (d) {
        EXPECT_NE(*d, f);
      }
    }
  }
}

TEST(Protocol, OversizedUnknownAndInconsistentFramesAreRefused) {
  FrameReader small(1024);
  std::vector<std::uint8_t> big = {0x00, 0x10, 0x00, 0x00, 0x03, 0x00};  // 4096 bytes announced
  small.feed(big);
  auto r = small.next();
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("refused"), std::string::npos);

  EXPECT_FALSE(decode(99, {}));
  // A mesh that claims 2^30 vertices in a few bytes: refused before allocating.
  MeshFrame m;
  auto bytes = encode(m);
  const std::uint32_t huge = 1u << 30;
  std::memcpy(bytes.data() + 6 + 8 + 64, &huge, 4);
  EXPECT_FALSE(decode(3, std::span(bytes.data() + 6, bytes.size() - 6)));
  // An index past the vertices.
  MeshFrame bad;
  bad.positions = {0, 0, 0};
  bad.normals = {0, 0, 1};
  bad.indices = {0, 0, 1};
  const auto b2 = encode(bad);
  auto d = decode(3, std::span(b2.data() + 6, b2.size() - 6));
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("out of range"), std::string::npos);
  // A command past version 2's: kind 7 is unknown.
  const std::vector<std::uint8_t> seventh = {7, 0, 0};  // u8 kind, empty string
  auto c = decode(16, seventh);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("unknown command 7"), std::string::npos);
  // A drag whose state is unknown, or whose position is not a number.
  HandleDrag drag;
  auto db = encode(drag);
  db.back() = 3;
  auto bad_state = decode(17, std::span(db.data() + 6, db.size() - 6));
  ASSERT_FALSE(bad_state);
  EXPECT_NE(bad_state.error().message.find("unknown drag state 3"), std::string::npos);
  drag.x = std::numeric_limits<float>::quiet_NaN();
  db = encode(drag);
  auto nan = decode(17, std::span(db.data() + 6, db.size() - 6));
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("not finite"), std::string::npos);
  // A camera with an unknown projection, or a rotation that is not a number.
  ViewCamera camera;
  auto cb = encode(camera);
  cb[6 + 36] = 2;
  auto bad_projection = decode(18, std::span(cb.data() + 6, cb.size() - 6));
  ASSERT_FALSE(bad_projection);
  EXPECT_NE(bad_projection.error().message.find("unknown projection 2"), std::string::npos);
  camera.rotation[4] = std::numeric_limits<float>::infinity();
  cb = encode(camera);
  auto infinite = decode(18, std::span(cb.data() + 6, cb.size() - 6));
  ASSERT_FALSE(infinite);
  EXPECT_NE(infinite.error().message.find("camera frame: the rotation is not finite"), std::string::npos);
  EXPECT_FALSE(decode(18, std::span(cb.data() + 6, cb.size() - 7)));  // truncated
  // A part whose colour is not one.
  auto pb = encode(PartInfo{3, "part3_blob3", {0.5f, 1.5f, 0.5f}});
  auto bad_colour = decode(8, std::span(pb.data() + 6, pb.size() - 6));
  ASSERT_FALSE(bad_colour);
  EXPECT_NE(bad_colour.error().message.find("part frame: a colour component is outside 0-1"), std::string::npos);
}

TEST(Protocol, PartColoursAreClayAndNeighboursDiffer) {
  for (std::uint32_t id = 1; id < 60; ++id) {
    const auto c = part_colour(id), next = part_colour(id + 1);
    for (float v : c) EXPECT_TRUE(v > 0.4f && v < 0.95f) << id;
    EXPECT_GT(std::abs(c[0] - next[0]) + std::abs(c[1] - next[1]) + std::abs(c[2] - next[2]), 0.05f) << id;
  }
}

TEST(Protocol, RandomGarbageNeverCrashes) {
  std::mt19937 rng(11);
  for (int k = 0; k < 2000; ++k) {
    std::vector<std::uint8_t> junk(rng() % 64);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    FrameReader r(4096);
    r.feed(junk);
    for (int i = 0; i < 8; ++i) {
      auto f = r.next();
      if (!f || !f->has_value()) break;
    }
  }
}

}  // namespace
}  // namespace inkshape::protocol
