#include "inkshape/core/io/sketch_json.h"

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "test_data.h"

namespace inkshape::core {
namespace {

TEST(SketchJson, LoadsEveryBundledSketch) {
  for (const std::string& f : test::files_in("sketches", ".json")) {
    const Sketch s = parse_sketch_json(test::read_file("sketches/" + f));
    EXPECT_EQ(s.canvas, (Canvas{1024, 768})) << f;
    EXPECT_FALSE(s.strokes.empty()) << f;
  }
}

TEST(SketchJson, RoundTripsPressureAndTime) {
  Sketch s;
  s.mode = Mode::blobs;
  Stroke st;
  st.has_pressure = st.has_time = true;
  st.points = {{1.25, 2.5, 0.5, 0.0}, {3.0, 4.0, 0.75, 0.01}};
  s.strokes = {st};
  const Sketch back = parse_sketch_json(to_sketch_json(s));
  ASSERT_EQ(back.strokes.size(), 1u);
  EXPECT_EQ(back.mode, Mode::blobs);
  EXPECT_TRUE(back.strokes[0].has_pressure && back.strokes[0].has_time);
  ASSERT_EQ(back.strokes[0].points.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(back.strokes[0].points[i].x, st.points[i].x, 0.005);
    EXPECT_NEAR(back.strokes[0].points[i].pressure, st.points[i].pressure, 1e-5);
    EXPECT_NEAR(back.strokes[0].points[i].t, st.points[i].t, 1e-6);
  }
}

TEST(SketchJson, BadDocumentsThrowInvalidInput) {
  for (const char* doc : {"", "[]", "{\"strokes\":[]}", "{\"inkshape\":\"sketch/1\"}",
                          "{\"inkshape\":\"sketch/1\",\"strokes\":[{\"points\":[[1]]}]}",
                          "{\"inkshape\":\"sketch/1\",\"strokes\":[{\"points\":[[1,2]],\"pressure\":[2]}]}",
                          "{\"inkshape\":\"sketch/1\",\"mode\":\"x\",\"strokes\":[]}"}) {
    EXPECT_THROW(parse_sketch_json(doc), InvalidInput) << doc;
  }
}

// Found by fuzzing: one point at x = 7.12e9 in a curve made resampling allocate 16 GB before it
// failed. A point farther than a million pixels from the origin is no drawing's, and is refused
// naming where it is.
TEST(SketchJson, PointsOffAnyCanvasAreRefusedByPlace) {
  try {
    parse_sketch_json("{\"inkshape\":\"sketch/1\",\"strokes\":[{\"points\":[[1,2],[7120000000,3]]}]}");
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("strokes[0].points[1]: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("off any canvas"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_sketch_json("{\"inkshape\":\"sketch/1\",\"strokes\":[{\"points\":[[-999999,1e6]]}]}"));
}

}  // namespace
}  // namespace inkshape::core
