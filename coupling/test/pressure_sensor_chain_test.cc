#include "coupling/pressure_sensor_chain.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace awdsim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

CouplingParams Unfiltered() {
  CouplingParams p;
  p.pressure_filter = false;
  return p;
}

TEST(PressureSensorChain, LsbIsTheChainsClosedForm) {
  const CouplingParams p;
  const PressureSensorChain chain(p);
  // 10 MPa over 5 V, ×5 ÷5, 5 V over 1024 codes: 1e7/1024 Pa, every factor exact in binary
  EXPECT_EQ(chain.Lsb_Pa(), 1.0e7 / 1024);
}

TEST(PressureSensorChain, QuantisedErrorIsAtMostHalfAnLsb) {
  const CouplingParams p = Unfiltered();
  PressureSensorChain chain(p);
  const double lsb_Pa = chain.Lsb_Pa();
  // LSB/2 from the mid-tread calibration, plus a few roundings of values up to the range
  const double tol = 0.5 * lsb_Pa + 4 * kEps * p.sensor_range_Pa;
  for (int i = 0; i <= 10000; ++i) {
    const double pressure_Pa = p.sensor_range_Pa * i / 10000;
    ASSERT_LE(std::abs(chain.Sample(pressure_Pa) - pressure_Pa), tol) << "p = " << pressure_Pa;
  }
  std::mt19937_64 rng(20240611);  // seeded: the same inputs every run
  std::uniform_real_distribution<double> uniform(0.0, p.sensor_range_Pa);
  for (int i = 0; i < 10000; ++i) {
    const double pressure_Pa = uniform(rng);
    ASSERT_LE(std::abs(chain.Sample(pressure_Pa) - pressure_Pa), tol) << "p = " << pressure_Pa;
  }
}

TEST(PressureSensorChain, CodeSaturatesAtBothEndsOfTheScale) {
  const CouplingParams p = Unfiltered();
  PressureSensorChain chain(p);
  const int max_code = (1 << p.adc_bits) - 1;
  chain.Sample(p.sensor_range_Pa);
  EXPECT_EQ(chain.LastCode(), max_code);
  chain.Sample(2 * p.sensor_range_Pa);
  EXPECT_EQ(chain.LastCode(), max_code);
  EXPECT_EQ(chain.Measured_Pa(), (max_code + 0.5) * chain.Lsb_Pa());
  chain.Sample(0.0);
  EXPECT_EQ(chain.LastCode(), 0);
  chain.Sample(-1.0e5);
  EXPECT_EQ(chain.LastCode(), 0);
  EXPECT_EQ(chain.Measured_Pa(), 0.5 * chain.Lsb_Pa());
  // one LSB in pressure is one code
  chain.Sample(100.5 * chain.Lsb_Pa());
  EXPECT_EQ(chain.LastCode(), 100);
}

TEST(PressureSensorChain, AmplifierTooStrongSaturatesTheAdBeforeTheSensor) {
  CouplingParams p = Unfiltered();
  p.amplifier_gain = 6.0;  // A/D full scale reached at 5/6 of the sensor range
  PressureSensorChain chain(p);
  const double ad_full_scale_Pa = p.sensor_range_Pa * 5.0 / 6.0;
  EXPECT_NEAR(chain.Lsb_Pa() * (1 << p.adc_bits), ad_full_scale_Pa,
              4 * kEps * ad_full_scale_Pa);  // a product of four ratios
  chain.Sample(0.9 * p.sensor_range_Pa);
  EXPECT_EQ(chain.LastCode(), (1 << p.adc_bits) - 1);
  const double pressure_Pa = 0.5 * p.sensor_range_Pa;
  EXPECT_LE(std::abs(chain.Sample(pressure_Pa) - pressure_Pa),
            0.5 * chain.Lsb_Pa() + 4 * kEps * p.sensor_range_Pa);
  p.adc_quantisation = false;
  PressureSensorChain continuous(p);
  // clamped at 2^bits·LSB, the same product of four ratios as above: 4 eps
  EXPECT_NEAR(continuous.Sample(0.9 * p.sensor_range_Pa), ad_full_scale_Pa,
              4 * kEps * ad_full_scale_Pa);
}

TEST(PressureSensorChain, FilterStepResponseIsTheExactExponentialAtSamples) {
  CouplingParams p;
  p.adc_quantisation = false;  // continuous reading: the filter alone
  PressureSensorChain chain(p);
  const double p0_Pa = 1.0e6;
  const double p1_Pa = 6.0e6;
  chain.Reset(p0_Pa);
  EXPECT_EQ(chain.Measured_Pa(), p0_Pa);
  const double h_s = p.adc_period_s;
  const double t_f_s = p.filter_time_constant_s;
  for (int k = 1; k <= 50; ++k) {  // 10 T_f
    const double y_Pa = chain.Sample(p1_Pa);
    const double exact_Pa = p1_Pa + (p0_Pa - p1_Pa) * std::exp(-k * h_s / t_f_s);
    // each update rounds ≈ 3 eps·p1; the filter damps old errors by (1 − a) per sample, so
    // they sum to ≤ 3 eps·p1/a = 17 eps·p1 (a = 0.18); the rounding of a itself adds
    // ≤ eps·Δp·max k(1−a)^k ≈ 2 eps·Δp: 32 eps·p1 bounds both
    ASSERT_NEAR(y_Pa, exact_Pa, 32 * kEps * p1_Pa) << "sample " << k;
  }
}

TEST(PressureSensorChain, FilteredQuantisedReadingSettlesWithinHalfAnLsb) {
  const CouplingParams p;  // everything on
  PressureSensorChain chain(p);
  chain.Reset(0.0);
  const double pressure_Pa = 3.3e6;
  for (int k = 0; k < 500; ++k) chain.Sample(pressure_Pa);  // 100 T_f: e^-100 of the step left
  EXPECT_LE(std::abs(chain.Measured_Pa() - pressure_Pa),
            0.5 * chain.Lsb_Pa() + 4 * kEps * p.sensor_range_Pa);
}

TEST(PressureSensorChain, IdealChainReturnsThePressureExactly) {
  CouplingParams p;
  p.ideal = true;
  PressureSensorChain chain(p);
  chain.Reset(2.5e6);
  EXPECT_EQ(chain.Measured_Pa(), 2.5e6);
  for (double pressure_Pa : {0.0, 123456.789, 3.0e5, 7.77e6, 1.0e7}) {
    EXPECT_EQ(chain.Sample(pressure_Pa), pressure_Pa);
    EXPECT_EQ(chain.Measured_Pa(), pressure_Pa);
  }
}

}  // namespace
}  // namespace awdsim
