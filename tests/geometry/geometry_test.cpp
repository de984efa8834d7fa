#include <gtest/gtest.h>

#include <set>

#include "rif/geometry/box.hpp"
#include "rif/geometry/rotation.hpp"

namespace rif {
namespace {

TEST(Direction, NamesRoundTripAndOpposites) {
  for (Direction d : kAllDirections) {
    EXPECT_EQ(parse_direction(to_string(d)), d);
    EXPECT_EQ(opposite(opposite(d)), d);
    EXPECT_NE(opposite(d), d);
    EXPECT_EQ(unit(opposite(d)), -unit(d));
  }
  EXPECT_EQ(parse_direction("x"), Direction::PosX);
  EXPECT_EQ(parse_direction("-Z"), Direction::NegZ);
  EXPECT_FALSE(parse_direction("+w"));
  EXPECT_FALSE(parse_direction(""));
  EXPECT_FALSE(parse_direction("+xx"));
}

TEST(Rotation, TwentyFourDistinctProperRotationsClosedUnderComposition) {
  const auto& all = Rotation::all();
  EXPECT_EQ(all[0], Rotation());
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(all[i] == all[j]) << i << " " << j;
    EXPECT_EQ(all[i] * all[i].inverse(), Rotation());
    for (const Rotation& other : all) {
      const Rotation c = all[i] * other;
      EXPECT_NE(std::find(all.begin(), all.end(), c), all.end());
    }
  }
  EXPECT_THROW(Rotation::from_matrix({{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}), std::invalid_argument);  // reflection
  EXPECT_THROW(Rotation::from_matrix({{{1, 1, 0}, {0, 1, 0}, {0, 0, 1}}}), std::invalid_argument);
}

TEST(Rotation, QuarterTurnAboutZMapsXToY) {
  const Rotation r = Rotation::about_axis(2, 1);
  EXPECT_EQ(r.apply(Vec3i{1, 0, 0}), (Vec3i{0, 1, 0}));
  EXPECT_EQ(r.apply(Direction::PosY), Direction::NegX);
  EXPECT_EQ(Rotation::about_axis(2, 4), Rotation());
  const Box b{{0, 0, 0}, {4, 2, 1}};
  EXPECT_EQ(r.apply(b), (Box{{-2, 0, 0}, {0, 4, 1}}));
}

TEST(Transform, InverseAndComposition) {
  const Transform t{Rotation::about_axis(0, 1), {5, -3, 7}};
  const Transform u{Rotation::about_axis(1, 3), {1, 2, 3}};
  const Vec3i p{2, 9, -4};
  EXPECT_EQ(t.inverse().apply(t.apply(p)), p);
  EXPECT_EQ((t * u).apply(p), t.apply(u.apply(p)));
}

TEST(Box, FaceContactNeedsPositiveArea) {
  const Box a{{0, 0, 0}, {10, 10, 10}};
  auto c = face_contact(a, Box{{10, 2, 3}, {20, 8, 30}});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->normal, Direction::PosX);
  EXPECT_EQ(c->rectangle, (Box{{10, 2, 3}, {10, 8, 10}}));
  auto below = face_contact(a, Box{{0, 0, -5}, {10, 10, 0}});
  ASSERT_TRUE(below);
  EXPECT_EQ(below->normal, Direction::NegZ);
  EXPECT_FALSE(face_contact(a, Box{{10, 10, 0}, {20, 20, 10}}));  // shares an edge only
  EXPECT_FALSE(face_contact(a, Box{{10, 10, 10}, {20, 20, 20}}));  // a corner
  EXPECT_FALSE(face_contact(a, Box{{5, 5, 5}, {20, 20, 20}}));     // overlap
  EXPECT_FALSE(face_contact(a, Box{{11, 0, 0}, {20, 10, 10}}));    // gap
}

TEST(Box, SweptPath) {
  const Box a{{0, 0, 0}, {10, 10, 10}};
  const Box far_right{{100, 5, 5}, {110, 20, 20}};
  EXPECT_TRUE(in_swept_path(a, Direction::PosX, far_right));
  EXPECT_FALSE(in_swept_path(a, Direction::NegX, far_right));
  EXPECT_FALSE(in_swept_path(a, Direction::PosY, far_right));
  const Box beside{{10, 0, 0}, {20, 10, 10}};  // touching on +x
  EXPECT_TRUE(in_swept_path(a, Direction::PosX, beside));
  EXPECT_FALSE(in_swept_path(a, Direction::PosZ, beside));
  const Box grazing{{20, 10, 0}, {30, 20, 10}};  // only an edge line in the sweep
  EXPECT_FALSE(in_swept_path(a, Direction::PosX, grazing));
}

}  // namespace
}  // namespace rif

namespace rif {
namespace {

TEST(Box, PatchIouOnAPlane) {
  const Box a{{0, 0, 5}, {10, 10, 5}};
  EXPECT_DOUBLE_EQ(patch_iou(a, a, 2), 1.0);
  EXPECT_DOUBLE_EQ(patch_iou(a, Box{{5, 0, 5}, {15, 10, 5}}, 2), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(patch_iou(a, Box{{20, 0, 5}, {30, 10, 5}}, 2), 0.0);
}

}  // namespace
}  // namespace rif
