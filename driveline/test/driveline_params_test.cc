#include "driveline/driveline_params.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "driveline/driveline_model.h"
#include "driveline/test/test_tyre.h"

namespace awdsim {
namespace {

// the message names the key and what was expected (CONVENTIONS: errors are loud and precise)
void ExpectRefused(const DrivelineParams& p, const std::string& key, const std::string& what) {
  try {
    ValidateDrivelineParams(p);
    FAIL() << "accepted a bad " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "driveline." + key);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(DrivelineParams, DefaultsAreValidAndMatchTheReferenceCar) {
  const DrivelineParams p;
  EXPECT_NO_THROW(ValidateDrivelineParams(p));
  EXPECT_DOUBLE_EQ(p.GearRatio(), 2.06);  // 2nd gear of the AW50-42
  EXPECT_DOUBLE_EQ(p.FrontOverallRatio(), 2.06 * 2.70);
  EXPECT_DOUBLE_EQ(p.RearFinalDriveRatio(), p.angle_gear_ratio);  // matched by default
}

TEST(DrivelineParams, RefusesAGearThatDoesNotExist) {
  DrivelineParams p;
  p.gear = 5;
  ExpectRefused(p, "gear", "a gear in [1, 4], got 5");
  p.gear = 0;
  ExpectRefused(p, "gear", "got 0");
}

TEST(DrivelineParams, RefusesNegativeInertiaAndStiffness) {
  DrivelineParams p;
  p.front_wheel_inertia_kg_m2 = -1.1;
  ExpectRefused(p, "front_wheel_inertia_kg_m2", "> 0");
  p = DrivelineParams{};
  p.propshaft_stiffness_Nm_rad = 0.0;
  ExpectRefused(p, "propshaft_stiffness_Nm_rad", "> 0");
  p = DrivelineParams{};
  p.clutch_damping_Nm_s_rad = std::nan("");
  ExpectRefused(p, "clutch_damping_Nm_s_rad", ">= 0");
}

TEST(DrivelineParams, RefusesBadTables) {
  DrivelineParams p;
  p.full_load_torque_Nm = {{100.0, 200.0}, {50.0, 250.0}};
  ExpectRefused(p, "full_load_torque_Nm", "increasing speed");
  p = DrivelineParams{};
  p.throttle_map = {{0.0, 0.0}, {0.5, 0.4}, {1.0, 0.9}};
  ExpectRefused(p, "throttle_map", "{1, 1}");
}

TEST(DrivelineParams, ModelRefusesInvalidParameters) {
  DrivelineParams p;
  p.gear = 7;
  const CouplingParams c;
  const test::SaturatingTyre tyre;
  EXPECT_THROW(DrivelineModel(p, c, tyre, tyre), InputError);
}

}  // namespace
}  // namespace awdsim
