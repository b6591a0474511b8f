#include "inkshape/host/pen/proximity_tracker.h"

#include <vector>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

/// A report with an In Range field holding `bit`.
DecodedPenReport report(bool bit, bool tip) {
  DecodedPenReport r;
  r.has_in_range = true;
  r.in_range = bit;
  r.tip = tip;
  return r;
}

/// What the tracker makes of a sequence of (bit, tip) reports.
std::vector<bool> in_range(ProximityTracker& t, const std::vector<std::pair<bool, bool>>& seq) {
  std::vector<bool> out;
  for (auto [bit, tip] : seq) {
    DecodedPenReport r = report(bit, tip);
    t.apply(r);
    out.push_back(r.in_range);
  }
  return out;
}

TEST(ProximityTracker, ANormalBitIsBelieved) {
  ProximityTracker t;
  EXPECT_EQ(in_range(t, {{true, false}, {true, true}, {true, true}, {true, true}, {true, false}, {false, false}}),
            (std::vector<bool>{true, true, true, true, true, false}));
  EXPECT_EQ(t.mode(), InRangeMode::normal);
  EXPECT_FALSE(t.detected());
}

// The Huion H58L's first byte: 0x80 hovering, 0x81 tip down, 0xC0 leaving (bit 6, In Range, set
// only as the pen leaves).
TEST(ProximityTracker, AnInvertedBitIsFoundWithinTheFirstProximityCycle) {
  ProximityTracker t;
  const auto got = in_range(t, {{false, false},
                                {false, false},  // hover: not yet known
                                {false, true},
                                {false, true},
                                {false, true},  // the tip proves it
                                {false, true},
                                {false, false},
                                {false, false},   // lift, hover
                                {true, false}});  // leaving
  EXPECT_EQ(got, (std::vector<bool>{false, false, true, true, true, true, true, true, false}));
  EXPECT_EQ(t.mode(), InRangeMode::inverted);
  EXPECT_TRUE(t.detected());
}

// A normal tablet's glitch (one tip-down report with the bit clear) cannot flip it, before or
// after the bit was seen set under the tip.
TEST(ProximityTracker, AGlitchOfANormalTabletDoesNotFlipIt) {
  ProximityTracker before;
  in_range(before, {{false, true}, {true, true}, {false, true}, {false, true}, {false, true}, {false, true}});
  EXPECT_EQ(before.mode(), InRangeMode::normal);
  ProximityTracker brief;
  in_range(brief, {{false, true}, {false, true}, {true, true}, {false, true}, {false, true}});
  EXPECT_EQ(brief.mode(), InRangeMode::normal);
}

TEST(ProximityTracker, ATipDownReportIsInProximityWhateverTheBitSays) {
  ProximityTracker normal;
  DecodedPenReport r = report(false, true);
  normal.apply(r);
  EXPECT_TRUE(r.in_range);
  ProximityTracker inverted(InRangeMode::inverted);
  r = report(true, true);
  inverted.apply(r);
  EXPECT_TRUE(r.in_range);
  DecodedPenReport eraser = report(false, false);
  eraser.eraser = true;
  normal.apply(eraser);
  EXPECT_TRUE(eraser.in_range);
}

TEST(ProximityTracker, QuirkModesAreFixed) {
  ProximityTracker none(InRangeMode::none);
  EXPECT_EQ(in_range(none, {{false, false}, {true, false}, {false, true}}), (std::vector<bool>{true, true, true}));
  ProximityTracker inverted(InRangeMode::inverted);
  EXPECT_EQ(in_range(inverted, {{false, false}, {true, false}}), (std::vector<bool>{true, false}));
  // A quirk's mode is never re-detected.
  ProximityTracker fixed_normal(InRangeMode::normal);
  in_range(fixed_normal, {{false, true}, {false, true}, {false, true}, {false, true}});
  EXPECT_EQ(fixed_normal.mode(), InRangeMode::normal);
  EXPECT_FALSE(fixed_normal.detected());
}

TEST(ProximityTracker, ReportsWithoutAnInRangeFieldAreLeftAlone) {
  ProximityTracker t;
  DecodedPenReport r;  // in_range defaults to true, has_in_range false
  t.apply(r);
  EXPECT_TRUE(r.in_range);
  EXPECT_EQ(in_range_mode_name(InRangeMode::inverted), "inverted");
}

}  // namespace
}  // namespace inkshape::host
