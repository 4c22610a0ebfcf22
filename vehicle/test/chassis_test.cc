#include "vehicle/chassis.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "common/input_error.h"

namespace awdsim {
namespace {

constexpr double kStep_s = 1.0e-3;
constexpr std::array<TyreForces, 4> kNoForces{};

// runs n steps with constant tyre forces
void StepFor(Chassis& car, int steps, const std::array<TyreForces, 4>& forces = kNoForces) {
  for (int i = 0; i < steps; ++i) car.Step(forces);
}

struct AxleLoads {
  double front_N;
  double rear_N;
};

AxleLoads Loads(const Chassis& car) {
  const auto w = car.Wheels();
  return {w[0].fz_N + w[1].fz_N, w[2].fz_N + w[3].fz_N};
}

VehicleParams NoResistances() {
  VehicleParams p;
  p.drag_area_m2 = 0.0;
  p.rolling_resistance_coeff = 0.0;
  return p;
}

// the 2 % bound on static and transferred axle loads (issue 3, "Must show")
constexpr double kAxleLoadTolerance = 0.02;

TEST(Chassis, StaticAxleLoadsAfterSettlingFromADrop) {
  // dropped from 30 mm (the rear tyres leave the road: their static deflection is 15.8 mm) and
  // held still for 8 s: ride and pitch decay by exp(−ζ·ω·t) ≈ e^−20, so what is left is the
  // equilibrium the springs and tyres find, not the one SetInitialState imposed
  const VehicleParams p;
  Chassis car(p, kStep_s);
  car.SetInitialState(0.0, 0.0, 0.0, 0.0, 0.03);
  StepFor(car, 8000);
  const double g = p.gravity_m_s2;
  const double L = p.wheelbase_m;
  const double b = p.front_weight_fraction * L;
  const double a = L - b;
  const AxleLoads loads = Loads(car);
  const double front_error = loads.front_N / (p.mass_kg * g * b / L) - 1.0;
  const double rear_error = loads.rear_N / (p.mass_kg * g * a / L) - 1.0;
  std::printf("static axle loads: front %.3f N (rel. error %.2e), rear %.3f N (%.2e)\n",
              loads.front_N, front_error, loads.rear_N, rear_error);
  EXPECT_LT(std::abs(front_error), kAxleLoadTolerance);
  EXPECT_LT(std::abs(rear_error), kAxleLoadTolerance);
}

TEST(Chassis, ErpCfmReproduceTheStaticSpringDeflection) {
  // the stop's ERP/CFM make λ = k·x at rest for any h (chassis.h); checked at 1 ms and 5 ms.
  // 1 % is the bound; the derivation predicts equality to solver round-off
  const VehicleParams p;
  for (const double h_s : {1.0e-3, 5.0e-3}) {
    Chassis car(p, h_s);
    car.SetInitialState(0.0, 0.0, 0.0, 0.0, 0.01);
    StepFor(car, static_cast<int>(8.0 / h_s));
    const auto compression = car.SuspensionCompression_m();
    for (int i = 0; i < 4; ++i) {
      const bool front = i < 2;
      const double m_u = front ? p.unsprung_mass_front_kg : p.unsprung_mass_rear_kg;
      const double k = front ? p.spring_rate_front_N_m : p.spring_rate_rear_N_m;
      // spring force = corner load − unsprung weight, so deflection = m_s,corner·g/k
      const double expected_m = (car.static_wheel_load_N(i) - m_u * p.gravity_m_s2) / k;
      const double error = compression[i] / expected_m - 1.0;
      std::printf("h %.0e s corner %d: deflection %.6f m, expected %.6f m, rel. error %.2e\n", h_s,
                  i, compression[i], expected_m, error);
      EXPECT_LT(std::abs(error), 0.01);
    }
  }
}

TEST(Chassis, StartsInStaticEquilibriumAtSpeed) {
  // SetInitialState puts every spring and tyre at its static deflection: without resistances
  // nothing may move relative to the car. Bound: 1e-6 of the static load (solver round-off is
  // ~1e-12; the rigid rows' CFM 1e-10 adds a sub-micrometre sag)
  Chassis car(NoResistances(), kStep_s);
  car.SetInitialState(10.0, -5.0, 0.7, 25.0);
  const auto start = car.Wheels();
  double worst = 0.0;
  for (int step = 0; step < 1000; ++step) {
    car.Step(kNoForces);
    const auto w = car.Wheels();
    for (int i = 0; i < 4; ++i) {
      worst = std::max(worst, std::abs(w[i].fz_N / start[i].fz_N - 1.0));
    }
  }
  std::printf("largest relative F_z change over 1 s at 25 m/s: %.2e\n", worst);
  EXPECT_LT(worst, 1.0e-6);
  EXPECT_NEAR(car.Speed_m_s(), 25.0, 1.0e-9);
  EXPECT_NEAR(car.Yaw_rad(), 0.7, 1.0e-9);
  EXPECT_NEAR(car.X_m(), 10.0 + 25.0 * std::cos(0.7), 1.0e-6);
  EXPECT_NEAR(car.Y_m(), -5.0 + 25.0 * std::sin(0.7), 1.0e-6);
  EXPECT_NEAR(car.CgHeight_m(), car.params().cg_height_m, 1.0e-6);
}

// steady load transfer of the compliant car [N per axle]. Moment balance about the CG with the
// forces at the road: ΔF·L = m·a·h + m·g·Δx, where Δx is the CG's shift towards the loaded
// axle: the chassis pitches by θ = ΔF·(1/k_rf + 1/k_rr)/(2L) (k_r: spring and tyre in series
// per corner) and the carriers pitch with it, so the CG moves by θ·(h − z_w) relative to the
// contact points (z_w: wheel-centre height). Hence ΔF = m·a·h/(L − m·g·(h − z_w)·(1/k_rf +
// 1/k_rr)/(2L)); the rigid car's m·a·h/L is its limit of stiff springs.
double CompliantLoadTransfer_N(const Chassis& car, double accel_m_s2) {
  const VehicleParams& p = car.params();
  const double k_t = p.tyre_vertical_stiffness_N_m;
  const double compliance_m_N =
      1.0 / p.spring_rate_front_N_m + 1.0 / p.spring_rate_rear_N_m + 2.0 / k_t;
  const double wheel_centre_m =
      p.tyre_unloaded_radius_m -
      0.5 * (car.static_wheel_load_N(0) + car.static_wheel_load_N(2)) / k_t;
  const double L = p.wheelbase_m;
  const double m = p.mass_kg;
  return m * accel_m_s2 * p.cg_height_m /
         (L - m * p.gravity_m_s2 * (p.cg_height_m - wheel_centre_m) * compliance_m_N / (2.0 * L));
}

TEST(Chassis, LoadTransferUnderSteadyAcceleration) {
  // equal longitudinal forces summing to m·a at the four contact points; after 6 s the pitch
  // oscillation (ζ ≈ 0.3, ω ≈ 8 rad/s) has decayed by e^−14. Two cars: the default, whose
  // pitch compliance (3.1°/g) shifts its CG by 2.5 % of the transfer, against the compliant
  // closed form; and one with 30× stiffer springs (dampers ×√30) against the rigid m·a·h/L. Bound:
  // the 2 %; the neglected terms (tyre and spring deflection moving h, θ² terms) are ~0.2 %
  // at 0.4 g.
  for (const double spring_scale : {1.0, 30.0}) {
    VehicleParams p = NoResistances();
    p.spring_rate_front_N_m *= spring_scale;
    p.spring_rate_rear_N_m *= spring_scale;
    p.damper_rate_front_N_s_m *= std::sqrt(spring_scale);  // same damping ratio
    p.damper_rate_rear_N_s_m *= std::sqrt(spring_scale);
    // on stiff springs the car bounces on its tyres, whose own damping (50 N·s/m) is ζ ≈ 0.003:
    // give them ζ ≈ 0.3 so that the pitch settles within the 6 s
    if (spring_scale > 1.0) p.tyre_vertical_damping_N_s_m = 6000.0;
    for (const double accel_m_s2 : {2.0, -4.0}) {
      Chassis car(p, kStep_s);
      car.SetInitialState(0.0, 0.0, 0.0, 20.0);
      const AxleLoads rest = Loads(car);
      std::array<TyreForces, 4> forces{};
      for (TyreForces& f : forces) f.fx_N = p.mass_kg * accel_m_s2 / 4.0;
      StepFor(car, 6000, forces);
      const AxleLoads loads = Loads(car);
      const double rigid_N = p.mass_kg * accel_m_s2 * p.cg_height_m / p.wheelbase_m;
      const double expected_N =
          spring_scale == 1.0 ? CompliantLoadTransfer_N(car, accel_m_s2) : rigid_N;
      const double rear_error = (loads.rear_N - rest.rear_N) / expected_N - 1.0;
      const double front_error = (rest.front_N - loads.front_N) / expected_N - 1.0;
      std::printf(
          "springs ×%.0f, a = %+.1f m/s²: ΔF_rear %.2f N, −ΔF_front %.2f N, expected %.2f N "
          "(rel. errors %.2e / %.2e), rigid m·a·h/L %.2f N (%+.2e), pitch %.5f rad\n",
          spring_scale, accel_m_s2, loads.rear_N - rest.rear_N, rest.front_N - loads.front_N,
          expected_N, rear_error, front_error, rigid_N,
          (loads.rear_N - rest.rear_N) / rigid_N - 1.0, car.Pitch_rad());
      EXPECT_LT(std::abs(rear_error), kAxleLoadTolerance);
      EXPECT_LT(std::abs(front_error), kAxleLoadTolerance);
      EXPECT_NEAR(car.LongitudinalAccel_m_s2(), accel_m_s2, 1.0e-12);
    }
  }
}

// ride-mode damped frequency [rad/s] of the two-mass corner: sprung m_s on k_s, c_s over the
// unsprung m_u on the tyre k_t, c_t
double RideFrequency_rad_s(double m_s, double m_u, double k_s, double c_s, double k_t, double c_t) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = 1.0;
  A(1, 3) = 1.0;
  A(2, 0) = -k_s / m_s;
  A(2, 1) = k_s / m_s;
  A(2, 2) = -c_s / m_s;
  A(2, 3) = c_s / m_s;
  A(3, 0) = k_s / m_u;
  A(3, 1) = -(k_s + k_t) / m_u;
  A(3, 2) = c_s / m_u;
  A(3, 3) = -(c_s + c_t) / m_u;
  const Eigen::Vector4cd lambda = Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues();
  double ride = INFINITY;
  for (int i = 0; i < 4; ++i) {
    if (lambda(i).imag() > 0.0) ride = std::min(ride, lambda(i).imag());
  }
  return ride;
}

// mean damped period of the CG height's oscillation about its rest value, from interpolated
// upward zero crossings after t_start
double MeasuredRideFrequency_rad_s(const VehicleParams& p, double h_s) {
  Chassis car(p, h_s);
  car.SetInitialState(0.0, 0.0, 0.0, 0.0, 0.01);
  const double rest_m = p.cg_height_m;
  constexpr double kStart_s = 0.3;  // the wheel-hop mode (~12 Hz, ζ ≈ 0.1) has decayed
  std::vector<double> crossings_s;
  double previous = car.CgHeight_m() - rest_m;
  const int steps = static_cast<int>(6.0 / h_s);
  for (int i = 1; i <= steps; ++i) {
    car.Step(kNoForces);
    const double now = car.CgHeight_m() - rest_m;
    const double t_s = i * h_s;
    if (t_s > kStart_s && previous < 0.0 && now >= 0.0) {
      crossings_s.push_back(t_s - h_s * now / (now - previous));
    }
    previous = now;
  }
  EXPECT_GE(crossings_s.size(), 3u);
  const double period_s =
      (crossings_s.back() - crossings_s.front()) / static_cast<double>(crossings_s.size() - 1);
  return 2.0 * std::numbers::pi / period_s;
}

TEST(Chassis, QuarterCornerBounceFrequencyMatchesTheTwoMassSystem) {
  // a car symmetric front/rear (50/50, equal corners) dropped level: pitch and roll are not
  // excited, so each corner is an independent two-mass system. Damping lowered to ζ ≈ 0.1 so
  // that several periods remain measurable.
  VehicleParams p = NoResistances();
  p.front_weight_fraction = 0.5;
  p.track_rear_m = p.track_front_m;
  p.unsprung_mass_rear_kg = p.unsprung_mass_front_kg;
  p.spring_rate_rear_N_m = p.spring_rate_front_N_m;
  p.damper_rate_front_N_s_m = 700.0;
  p.damper_rate_rear_N_s_m = 700.0;
  const double m_u = p.unsprung_mass_front_kg;
  const double m_s = (p.mass_kg - 4.0 * m_u) / 4.0;
  const double exact =
      RideFrequency_rad_s(m_s, m_u, p.spring_rate_front_N_m, p.damper_rate_front_N_s_m,
                          p.tyre_vertical_stiffness_N_m, p.tyre_vertical_damping_N_s_m);
  // the step's leading error is first order: the implicit stop adds damping h·k_s, which
  // raises ζ by ~ω·h/2 and lowers ω_d by ζ·ω·h/2 (chassis.h). Bound at each h: twice that;
  // and the first-order error must halve with h, so the Richardson extrapolate 2·f(h/2) − f(h)
  // must match the closed form to second order (bound 1e-4: (ω·h)² ≈ 8e-5 at 1 ms)
  const double zeta = 0.1;
  std::array<double, 3> measured{};
  const std::array<double, 3> steps_s{2.0e-3, 1.0e-3, 0.5e-3};
  for (int k = 0; k < 3; ++k) {
    measured[k] = MeasuredRideFrequency_rad_s(p, steps_s[k]);
    const double error = measured[k] / exact - 1.0;
    const double bound = zeta * exact * steps_s[k];
    std::printf(
        "h %.1e s: ride %.5f rad/s, closed form %.5f rad/s, rel. error %.2e, bound "
        "%.2e\n",
        steps_s[k], measured[k], exact, error, bound);
    EXPECT_LT(std::abs(error), bound);
  }
  for (int k = 0; k < 2; ++k) {
    const double extrapolated = 2.0 * measured[k + 1] - measured[k];
    std::printf("Richardson h %.1e/%.1e s: %.6f rad/s, rel. error %.2e\n", steps_s[k],
                steps_s[k + 1], extrapolated, extrapolated / exact - 1.0);
    EXPECT_LT(std::abs(extrapolated / exact - 1.0), 1.0e-4);
  }
}

TEST(Chassis, CoastDownMatchesTheClosedForm) {
  // m·dv/dt = −k·v², k = ½ρC_dA → v(t) = v0/(1 + v0·k·t/m). The integrator's first-order error
  // is ~h·k·v0/m ≈ 8e-6 relative; 1e-4 leaves room for the pitch the drag at CG height causes
  VehicleParams p;
  p.rolling_resistance_coeff = 0.0;
  Chassis car(p, kStep_s);
  constexpr double kV0_m_s = 40.0;
  car.SetInitialState(0.0, 0.0, 0.0, kV0_m_s);
  const double k = 0.5 * p.air_density_kg_m3 * p.drag_area_m2;
  double worst = 0.0;
  for (int i = 1; i <= 30000; ++i) {
    car.Step(kNoForces);
    const double t_s = i * kStep_s;
    const double exact = kV0_m_s / (1.0 + kV0_m_s * k * t_s / p.mass_kg);
    worst = std::max(worst, std::abs(car.Speed_m_s() / exact - 1.0));
  }
  std::printf("coast-down 40 m/s over 30 s: final %.4f m/s, largest rel. error %.2e\n",
              car.Speed_m_s(), worst);
  EXPECT_LT(worst, 1.0e-4);
}

TEST(Chassis, RollingResistanceDeceleratesByFrG) {
  // F = f_r·F_z on every wheel sums to f_r·m·g: a = −f_r·g while v_x > v_r. Bound 1e-6: the
  // only error is the load transfer's effect on nothing (the sum of F_z is m·g at steady pitch)
  VehicleParams p;
  p.drag_area_m2 = 0.0;
  Chassis car(p, kStep_s);
  car.SetInitialState(0.0, 0.0, 0.0, 10.0);
  StepFor(car, 3000);
  EXPECT_NEAR(car.LongitudinalAccel_m_s2(), -p.rolling_resistance_coeff * p.gravity_m_s2,
              1.0e-6 * p.gravity_m_s2);
}

// the two front wheel axes (lines through the contact points, perpendicular to each heading)
// meet at a point; returns it in the vehicle's rest frame (yaw 0 at the origin)
Eigen::Vector2d FrontAxesIntersection(const std::array<Chassis::WheelGround, 4>& w) {
  const Eigen::Vector2d p0(w[0].x_m, w[0].y_m);
  const Eigen::Vector2d p1(w[1].x_m, w[1].y_m);
  const Eigen::Vector2d d0(-std::sin(w[0].steer_rad), std::cos(w[0].steer_rad));
  const Eigen::Vector2d d1(-std::sin(w[1].steer_rad), std::cos(w[1].steer_rad));
  Eigen::Matrix2d m;
  m << d0, -d1;
  const Eigen::Vector2d t = m.partialPivLu().solve(p1 - p0);
  return p0 + t(0) * d0;
}

TEST(Chassis, AckermannAxesMeetOnTheRearAxleLine) {
  // geometry only: exact up to round-off, bound 1e-9 m
  Chassis car(VehicleParams{}, kStep_s);
  car.SetInitialState(0.0, 0.0, 0.0, 0.0);
  const double L = car.params().wheelbase_m;
  for (const double radius_m : {5.0, 12.0, 40.0, -7.0, -300.0}) {
    car.SetSteeringWheelAngle(car.SteeringWheelAngleForRadius_rad(radius_m));
    const auto w = car.Wheels();
    const Eigen::Vector2d centre = FrontAxesIntersection(w);
    const double rear_axle_x = w[2].x_m;
    const double rear_axle_y = 0.5 * (w[2].y_m + w[3].y_m);
    EXPECT_NEAR(centre.x(), rear_axle_x, 1.0e-9) << "R = " << radius_m;
    EXPECT_NEAR(centre.y() - rear_axle_y, radius_m, 1.0e-9 * std::abs(radius_m) / L * 10.0);
    // the inner wheel steers more
    const int inner = radius_m > 0.0 ? 0 : 1;
    EXPECT_GT(std::abs(w[inner].steer_rad), std::abs(w[1 - inner].steer_rad));
    EXPECT_EQ(w[2].steer_rad, 0.0);
    EXPECT_EQ(w[3].steer_rad, 0.0);
  }
  VehicleParams parallel;
  parallel.ackermann_fraction = 0.0;
  const Chassis parallel_car(parallel, kStep_s);
  const auto angles = parallel_car.FrontSteerAngles_rad(1.0);
  EXPECT_DOUBLE_EQ(angles[0], 1.0 / parallel.steering_ratio);
  EXPECT_DOUBLE_EQ(angles[1], 1.0 / parallel.steering_ratio);
}

// a crude linear tyre, enough to exercise every path of Step: F_y = −C·v_y/max(|v_x|, 1 m/s),
// capped at μ·F_z, plus a constant drive force
constexpr double kCorneringStiffness_N_rad = 6.0e4;  // per wheel
std::array<TyreForces, 4> LinearTyres(const std::array<Chassis::WheelGround, 4>& w,
                                      double drive_N) {
  std::array<TyreForces, 4> f{};
  for (int i = 0; i < 4; ++i) {
    const double alpha = -w[i].vy_m_s / std::max(std::abs(w[i].vx_m_s), 1.0);
    f[i].fy_N = std::clamp(kCorneringStiffness_N_rad * alpha, -w[i].fz_N, w[i].fz_N);
    f[i].fx_N = drive_N;
    f[i].mz_Nm = -0.02 * f[i].fy_N;
  }
  return f;
}

TEST(Chassis, LowSpeedCircleFollowsTheKinematicRadius) {
  // 3 m/s on a 20 m radius (0.45 m/s²) with the linear tyre: the yaw rate is the kinematic
  // u/R reduced by the bicycle model's understeer, r = u·(L/R)/(L + K·u²) with
  // K = (m/L)·(b/C_f − a/C_r) per axle (Gillespie ch. 6). Bound 0.5 %: what the bicycle model
  // leaves out here (Ackermann vs one front wheel, M_z, the tyres' lateral load transfer is
  // absent since C does not depend on F_z) is ~0.1 %.
  const VehicleParams p;
  Chassis car(p, kStep_s);
  constexpr double kRadius_m = 20.0;
  constexpr double kSpeed_m_s = 3.0;
  car.SetInitialState(0.0, 0.0, 0.0, kSpeed_m_s);
  car.SetSteeringWheelAngle(car.SteeringWheelAngleForRadius_rad(kRadius_m));
  const double resist_N = p.rolling_resistance_coeff * p.mass_kg * p.gravity_m_s2 / 4.0;
  for (int i = 0; i < 10000; ++i) car.Step(LinearTyres(car.Wheels(), resist_N));
  const double L = p.wheelbase_m;
  const double b = p.front_weight_fraction * L;
  const double a = L - b;
  const double axle_stiffness_N_rad = 2.0 * kCorneringStiffness_N_rad;
  const double understeer_rad_s2_m = p.mass_kg / L * (b - a) / axle_stiffness_N_rad;
  // the rear-axle centre's forward speed, what the kinematic radius refers to
  const double u_m_s = 0.5 * (car.Wheels()[2].vx_m_s + car.Wheels()[3].vx_m_s);
  const double kinematic = u_m_s / kRadius_m;
  const double expected = u_m_s * (L / kRadius_m) / (L + understeer_rad_s2_m * u_m_s * u_m_s);
  std::printf(
      "circle R = 20 m: yaw rate %.6f rad/s, kinematic %.6f (%+.2e), with understeer "
      "%.6f rad/s (%+.2e)\n",
      car.YawRate_rad_s(), kinematic, car.YawRate_rad_s() / kinematic - 1.0, expected,
      car.YawRate_rad_s() / expected - 1.0);
  EXPECT_NEAR(car.YawRate_rad_s() / expected, 1.0, 0.005);
}

struct Sample {
  double x, y, yaw, speed, pitch, fz_fl;
  bool operator==(const Sample&) const = default;
};

std::vector<Sample> Trajectory(double steer_amplitude_rad) {
  Chassis car(VehicleParams{}, kStep_s);
  car.SetInitialState(1.0, 2.0, 0.3, 15.0);
  std::vector<Sample> out;
  out.reserve(3000);
  for (int i = 0; i < 3000; ++i) {
    car.SetSteeringWheelAngle(steer_amplitude_rad * std::sin(2.0 * i * kStep_s));
    car.Step(LinearTyres(car.Wheels(), 300.0));
    out.push_back({car.X_m(), car.Y_m(), car.Yaw_rad(), car.Speed_m_s(), car.Pitch_rad(),
                   car.Wheels()[0].fz_N});
  }
  return out;
}

TEST(Chassis, TwoThreadsMatchASequentialRunBitForBit) {
  const std::vector<Sample> a = Trajectory(1.0);
  const std::vector<Sample> b = Trajectory(-2.0);
  std::vector<Sample> a_thread;
  std::vector<Sample> b_thread;
  std::thread ta([&] { a_thread = Trajectory(1.0); });
  std::thread tb([&] { b_thread = Trajectory(-2.0); });
  ta.join();
  tb.join();
  EXPECT_TRUE(a == a_thread);
  EXPECT_TRUE(b == b_thread);
  EXPECT_FALSE(a == b);
}

TEST(Chassis, BadParametersAreRefusedWithTheirKey) {
  VehicleParams p;
  p.pitch_inertia_kg_m2 = -1.0;
  try {
    const Chassis car(p, kStep_s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "vehicle.pitch_inertia_kg_m2");
  }
  p = VehicleParams{};
  p.yaw_inertia_kg_m2 = 100.0;  // less than the carriers alone contribute
  EXPECT_THROW(Chassis(p, kStep_s), InputError);
  try {
    const Chassis car(VehicleParams{}, 0.0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "step_s");
  }
}

}  // namespace
}  // namespace awdsim
