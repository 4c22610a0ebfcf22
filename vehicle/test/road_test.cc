#include "vehicle/road.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace awdsim {
namespace {

using ::testing::HasSubstr;

TEST(Road, DefaultEverywhereWithoutPatches) {
  const Road road(0.8);
  EXPECT_EQ(road.MuAt(0.0, 0.0), 0.8);
  EXPECT_EQ(road.MuAt(-1.0e4, 3.0e3), 0.8);
}

TEST(Road, LaterPatchesWinAndEdgesBelongToThePatch) {
  const Road road(1.0, {{0.0, 100.0, -10.0, 10.0, 0.6}, {50.0, 60.0, -10.0, 10.0, 0.1}});
  EXPECT_EQ(road.MuAt(-0.001, 0.0), 1.0);
  EXPECT_EQ(road.MuAt(0.0, 0.0), 0.6);   // edge included
  EXPECT_EQ(road.MuAt(55.0, 0.0), 0.1);  // the later patch overlays the earlier
  EXPECT_EQ(road.MuAt(60.0, 10.0), 0.1);
  EXPECT_EQ(road.MuAt(70.0, 0.0), 0.6);
  EXPECT_EQ(road.MuAt(70.0, 10.001), 1.0);
}

TEST(Road, SplitFrictionIsTwoPatches) {
  // left wheels (y > 0) on ice, right on tarmac
  const Road road(1.0, {{-1.0e3, 1.0e3, 0.0, 50.0, SurfaceMu("ice")},
                        {-1.0e3, 1.0e3, -50.0, 0.0, SurfaceMu("tarmac")}});
  EXPECT_EQ(road.MuAt(10.0, 0.76), 0.1);
  EXPECT_EQ(road.MuAt(10.0, -0.76), 1.0);
}

TEST(Road, NamedSurfaces) {
  EXPECT_EQ(SurfaceMu("tarmac"), 1.0);
  EXPECT_EQ(SurfaceMu("wet"), 0.7);
  EXPECT_EQ(SurfaceMu("gravel"), 0.6);
  EXPECT_EQ(SurfaceMu("snow"), 0.3);
  EXPECT_EQ(SurfaceMu("ice"), 0.1);
}

TEST(Road, UnknownSurfaceIsRefusedWithTheKnownNames) {
  try {
    SurfaceMu("sand");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("unknown surface 'sand'"));
    EXPECT_THAT(e.problem(), HasSubstr("tarmac, wet, gravel, snow, ice"));
  }
}

TEST(Road, BadFrictionOrRectangleIsRefused) {
  try {
    const Road road(0.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "road.mu");
  }
  try {
    const Road road(1.0, {{0.0, 1.0, 0.0, 1.0, 0.5}, {0.0, 1.0, 0.0, 1.0, NAN}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "road.patches[1].mu");
  }
  try {
    const Road road(1.0, {{1.0, 0.0, 0.0, 1.0, 0.5}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "road.patches[0]");
    EXPECT_THAT(e.what(), HasSubstr("x_min_m <= x_max_m"));
  }
}

}  // namespace
}  // namespace awdsim
