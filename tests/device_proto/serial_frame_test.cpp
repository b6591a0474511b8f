#include "inkshape/device_proto/serial_frame.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace inkshape::device_proto {
namespace {

std::vector<std::uint8_t> frame_of(std::uint8_t kind, std::vector<std::uint8_t> data) {
  std::vector<std::uint8_t> out(kMaxFrameSize);
  std::size_t n = 0;
  EXPECT_EQ(encode_frame(kind, data, out, &n), Status::ok);
  out.resize(n);
  return out;
}

std::vector<Frame> decode_all(FrameDecoder& d, const std::vector<std::uint8_t>& bytes) {
  std::vector<Frame> out;
  Frame f;
  for (std::uint8_t b : bytes) {
    d.push(b);
    while (d.next(f)) out.push_back(f);
  }
  return out;
}

TEST(Crc16Ccitt, MatchesTheStandardCheckValue) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16_ccitt(check), 0x29B1);  // CRC-16/CCITT-FALSE's catalogued check
  EXPECT_EQ(crc16_ccitt({check + 4, 5}, crc16_ccitt({check, 4})), 0x29B1);
}

TEST(SerialFrame, LayoutIsStartLengthKindDataCrc) {
  const auto f = frame_of(0x01, {0x10, 0x20});
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[0], kFrameStart);
  EXPECT_EQ(f[1], 3);  // kind + 2 data bytes
  EXPECT_EQ(f[2], 0x01);
  const std::uint16_t crc = crc16_ccitt({f.data() + 1, 4});
  EXPECT_EQ(f[5], crc & 0xFF);
  EXPECT_EQ(f[6], crc >> 8);
}

TEST(SerialFrame, RefusesTooMuchDataAndTooSmallABuffer) {
  std::uint8_t out[kMaxFrameSize + 8];
  std::uint8_t data[kMaxFrameBody] = {};
  std::size_t n = 99;
  EXPECT_EQ(encode_frame(1, data, out, &n), Status::wrong_length);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(encode_frame(1, {data, 10}, {out, 14}, &n), Status::buffer_too_small);
}

TEST(FrameDecoder, FindsFramesAfterGarbageAndCountsIt) {
  std::vector<std::uint8_t> bytes = {0x00, 0x13, 0x37};
  const auto a = frame_of(0x01, {1, 2, 3});
  bytes.insert(bytes.end(), a.begin(), a.end());
  FrameDecoder d;
  const auto frames = decode_all(d, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].kind, 0x01);
  EXPECT_EQ(frames[0].size, 3);
  EXPECT_EQ(frames[0].data[2], 3);
  EXPECT_EQ(d.errors().garbage_bytes, 3u);
}

// Every way a frame can be damaged costs that frame only: the next intact one is found.
TEST(FrameDecoder, RecoversWithinOneFrameFromEveryKindOfDamage) {
  std::mt19937 rng(7);
  for (int kind = 0; kind < 5; ++kind) {
    for (int trial = 0; trial < 200; ++trial) {
      auto damaged = frame_of(0x01, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
      const std::size_t at = rng() % damaged.size();
      switch (kind) {
        case 0: damaged[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
        case 1: damaged.erase(damaged.begin() + at); break;
        case 2: damaged.insert(damaged.begin() + at, kFrameStart); break;
        case 3: damaged.resize(at); break;
        case 4:
          damaged[at] = static_cast<std::uint8_t>(rng());
          damaged[(at + 3) % damaged.size()] ^= 0x5A;
          break;
      }
      const auto next = frame_of(0x01, {42, static_cast<std::uint8_t>(trial)});
      std::vector<std::uint8_t> bytes = damaged;
      bytes.insert(bytes.end(), next.begin(), next.end());
      for (int i = 0; i < 4; ++i) {  // the next frames keep coming, as a stream does
        const auto more = frame_of(0x01, {43, static_cast<std::uint8_t>(i)});
        bytes.insert(bytes.end(), more.begin(), more.end());
      }
      FrameDecoder d;
      auto frames = decode_all(d, bytes);
      Frame idle;  // the stream pauses: a false start announcing more than came is given up
      while (d.next_when_idle(idle)) frames.push_back(idle);
      ASSERT_GE(frames.size(), 5u) << "damage " << kind << " at " << at;
      const Frame& f = frames[frames.size() - 5];
      EXPECT_EQ(f.data[0], 42) << "damage " << kind << " at " << at;
      EXPECT_EQ(f.data[1], trial);
    }
  }
}

TEST(FrameDecoder, AFalseStartHoldsFramesBackOnlyUntilTheLineIsIdle) {
  std::vector<std::uint8_t> bytes = {kFrameStart, 60};  // announces 60 bytes that never come
  const auto a = frame_of(0x01, {7});
  bytes.insert(bytes.end(), a.begin(), a.end());
  FrameDecoder d;
  EXPECT_TRUE(decode_all(d, bytes).empty());
  Frame f;
  ASSERT_TRUE(d.next_when_idle(f));
  EXPECT_EQ(f.data[0], 7);
  EXPECT_FALSE(d.next_when_idle(f));
  EXPECT_EQ(d.buffered(), 0u);
  EXPECT_EQ(d.errors().bad_lengths, 1u);
}

TEST(FrameDecoder, ImpossibleLengthsAreSkipped) {
  std::vector<std::uint8_t> bytes = {kFrameStart, 0, kFrameStart, 200};
  const auto a = frame_of(0x02, {});
  bytes.insert(bytes.end(), a.begin(), a.end());
  FrameDecoder d;
  const auto frames = decode_all(d, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].kind, 0x02);
  EXPECT_EQ(frames[0].size, 0);
  EXPECT_EQ(d.errors().bad_lengths, 2u);
}

TEST(FrameDecoder, ABufferNobodyDrainsKeepsItsNewestBytes) {
  FrameDecoder d;
  for (int i = 0; i < 1000; ++i) d.push(0x11);
  const auto a = frame_of(0x01, {9});
  Frame f;
  for (auto b : a) d.push(b);
  ASSERT_TRUE(d.next(f));
  EXPECT_EQ(f.data[0], 9);
}

}  // namespace
}  // namespace inkshape::device_proto
