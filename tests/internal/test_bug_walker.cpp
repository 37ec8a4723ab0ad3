// SPDX-License-Identifier: MIT
// The Bug walker on its own, on worlds built by hand from a Boundary.
#include "boundary/boundary.hpp"
#include "bug/walker.hpp"
#include "bug/world.hpp"

#include <cspace/error.hpp>
#include <cspace/region.hpp>

#include <gtest/gtest.h>

namespace cspace::detail {
namespace {

Polygon rect(int x, int y, int w, int h) { return make_rectangle(Decimal(x), Decimal(y), Decimal(w), Decimal(h)); }

TEST(BugWalker, GoesRoundAHandMadeWorld) {
  // A 10 x 10 box with one 2 x 2 square at (4, 4): rings 0 (the box) and 1 (the square).
  const Region free = Region(rect(0, 0, 10, 10)).subtracted(Region(rect(4, 4, 2, 2)));
  const Boundary b(free);
  const BugWorld world(b, std::vector<std::size_t>{0, 1});
  ASSERT_EQ(world.rings().size(), 2u);
  EXPECT_DOUBLE_EQ(world.obstacle_perimeter(1), 8.0);
  // Along y = 5 from x = 1 to x = 9: hit (4, 5); Bug 2 follows the left edge down (obstacle on
  // the left), along the bottom and up the right edge to the m-line at (6, 5).
  const BugResult r = walk_bug(world, CPoint(1, 5), CPoint(9, 5), {BugAlgorithm::bug2, FollowSide::left});
  ASSERT_EQ(r.status, PathStatus::found) << r.reason;
  ASSERT_EQ(r.hits.size(), 1u);
  EXPECT_EQ(r.hits[0], Point2(4, 5));
  EXPECT_EQ(r.leaves[0], Point2(6, 5));
  EXPECT_DOUBLE_EQ(r.length, 3 + 1 + 2 + 1 + 3);
  // Bug 1 circles the whole square first (8), then walks back the shorter way to (6, 5) (4).
  const BugResult r1 = walk_bug(world, CPoint(1, 5), CPoint(9, 5), {BugAlgorithm::bug1, FollowSide::left});
  ASSERT_EQ(r1.status, PathStatus::found);
  EXPECT_DOUBLE_EQ(r1.length, 3 + 8 + 4 + 3);
  EXPECT_TRUE(r1.bound_holds);
}

TEST(BugWalker, ObstaclesAreWhatTheWorldSays) {
  // The same world, told that the square and the box are one obstacle: its perimeter is both.
  const Region free = Region(rect(0, 0, 10, 10)).subtracted(Region(rect(4, 4, 2, 2)));
  const Boundary b(free);
  const BugWorld merged(b, std::vector<std::size_t>{0, 0});
  EXPECT_DOUBLE_EQ(merged.obstacle_perimeter(0), 40.0 + 8.0);
  const BugResult r = walk_bug(merged, CPoint(1, 5), CPoint(9, 5), {BugAlgorithm::bug1, FollowSide::left});
  ASSERT_EQ(r.perimeters.size(), 1u);
  EXPECT_DOUBLE_EQ(r.perimeters[0], 48.0);
  EXPECT_DOUBLE_EQ(r.bound, 8.0 + 1.5 * 48.0);
}

TEST(BugWalker, ABrokenPreconditionIsAnInternalErrorNotNoPath) {
  // Started inside the obstacle (run_bug never does this): the first "hit" has no boundary to
  // follow. That must surface as InternalError, not be reported as "no path".
  const Region free = Region(rect(0, 0, 10, 10)).subtracted(Region(rect(4, 4, 2, 2)));
  const Boundary b(free);
  const BugWorld world(b, free);
  EXPECT_THROW(walk_bug(world, CPoint(5, 5), CPoint(9, 5), {}), InternalError);
  EXPECT_NO_THROW(walk_bug(world, CPoint(1, 5), CPoint(9, 5), {}));
}

}  // namespace
}  // namespace cspace::detail
