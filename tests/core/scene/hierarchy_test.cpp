#include "inkshape/core/scene/hierarchy.h"

#include <gtest/gtest.h>

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// seed §4.3.2 / Figure 4.2: the body drawn first is the parent of the legs, head and tail.
TEST(Hierarchy, AnimalBodyIsTheParentOfTheOtherSix) {
  const Session s = session_of("animal_blobs");
  const Scene& scene = s.scene();
  ASSERT_EQ(scene.size(), 7u);
  const std::vector<PartId> ids = scene.ids();
  const PartId body = ids[0];
  EXPECT_EQ(scene.part(body).parent, kNoPart);
  EXPECT_EQ(scene.part(body).children.size(), 6u);
  for (std::size_t i = 1; i < ids.size(); ++i) EXPECT_EQ(scene.part(ids[i]).parent, body) << i;
  // The sketch's own expectation, read from the file rather than repeated here.
  const std::string text = test::read_file("sketches/animal_blobs.json");
  EXPECT_NE(text.find("\"parents\""), std::string::npos);
}

TEST(Hierarchy, NoOverlapNoParentAndTheLargestOverlapWins) {
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(300, 400, 120), view, {}), view, "a");
  const PartId b = add_blob(scene, inflate_stroke(circle_stroke(700, 400, 120), view, {}), view, "b");
  // Far from both.
  const Blob far = inflate_stroke(circle_stroke(500, 100, 40), view, {});
  EXPECT_EQ(choose_parent(scene, far.mesh, view).parent, kNoPart);
  // Drawn 10 px from a, overlapping nothing: attached by proximity, unless that is switched off.
  const Blob near = inflate_stroke(circle_stroke(300, 400 - 120 - 10 - 40, 40), view, {});
  const ParentChoice by_touch = choose_parent(scene, near.mesh, view);
  EXPECT_EQ(by_touch.parent, a);
  EXPECT_TRUE(by_touch.by_proximity);
  EXPECT_EQ(choose_parent(scene, near.mesh, view, {.min_overlap = 0.1, .touch_px = 0}).parent, kNoPart);
  // Overlapping a a little and b a lot.
  const Blob both = inflate_stroke(ellipse_stroke(540, 400, 140, 50), view, {});
  const ParentChoice c = choose_parent(scene, both.mesh, view);
  EXPECT_EQ(c.parent, b);
  ASSERT_EQ(c.candidates.size(), 2u);
  double ra = 0, rb = 0;
  for (auto [id, r] : c.candidates) (id == a ? ra : rb) = r;
  EXPECT_GT(rb, ra);
  EXPECT_GT(ra, 0.0);
}

}  // namespace
}  // namespace inkshape::core
