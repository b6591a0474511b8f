#include "inkshape/core/scene/session_state.h"

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(SessionState, ResolvePartNamesTheSelectionOrTheGivenPart) {
  SessionState s;
  EXPECT_THROW(resolve_part(kNoPart, s), InvalidOperation);  // nothing selected
  EXPECT_THROW(resolve_part(4, s), InvalidOperation);        // no such part
  s.scene = session_of("two_blobs").scene();
  const PartId first = s.scene.ids().front(), last = s.scene.ids().back();
  s.selected = last;
  EXPECT_EQ(resolve_part(kNoPart, s), last);
  EXPECT_EQ(resolve_part(first, s), first);
}

}  // namespace
}  // namespace inkshape::core
