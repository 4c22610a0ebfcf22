// SignalCodec against bytes worked out by hand from the DBC bit numbering, round trips within
// half an LSB, two's complement signals and the clamp at the range.

#include "can/signal_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace awdsim {
namespace {

DbcSignal Signal(int start, int length, ByteOrder order, bool is_signed, double factor = 1.0,
                 double offset = 0.0, double min = 0.0, double max = 0.0) {
  DbcSignal s;
  s.start_bit = start;
  s.length = length;
  s.byte_order = order;
  s.is_signed = is_signed;
  s.factor = factor;
  s.offset = offset;
  s.minimum = min;
  s.maximum = max;
  return s;
}

FrameData Bytes(std::int64_t raw, const DbcSignal& s) {
  FrameData d{};
  SignalCodec(s).Insert(raw, d);
  return d;
}

TEST(SignalCodec, IntelPlacesTheLsbAtTheStartBit) {
  // 0|16@1+: 0x1234 little endian, low byte first
  FrameData d = Bytes(0x1234, Signal(0, 16, ByteOrder::kIntel, false));
  EXPECT_EQ(d[0], 0x34);
  EXPECT_EQ(d[1], 0x12);
  // 4|12@1+: raw bits 0..3 in the high nibble of byte 0, bits 4..11 in byte 1
  d = Bytes(0xABC, Signal(4, 12, ByteOrder::kIntel, false));
  EXPECT_EQ(d[0], 0xC0);
  EXPECT_EQ(d[1], 0xAB);
  // 17|1@1+: one bit, bit 1 of byte 2
  d = Bytes(1, Signal(17, 1, ByteOrder::kIntel, false));
  EXPECT_EQ(d[2], 0x02);
  for (std::size_t i : {0u, 1u, 3u}) EXPECT_EQ(d[i], 0) << i;
}

TEST(SignalCodec, MotorolaPlacesTheMsbAtTheStartBit) {
  // 7|16@0+: 0x1234 big endian, high byte first
  FrameData d = Bytes(0x1234, Signal(7, 16, ByteOrder::kMotorola, false));
  EXPECT_EQ(d[0], 0x12);
  EXPECT_EQ(d[1], 0x34);
  // 3|12@0+: raw bits 11..8 in bits 3..0 of byte 0, bits 7..0 in byte 1
  d = Bytes(0xABC, Signal(3, 12, ByteOrder::kMotorola, false));
  EXPECT_EQ(d[0], 0x0A);
  EXPECT_EQ(d[1], 0xBC);
  // 5|10@0+: 0x2A5 = 10 1010 0101b: bits 9..4 (101010b) in bits 5..0 of byte 0, bits 3..0
  // (0101b) in bits 7..4 of byte 1
  d = Bytes(0x2A5, Signal(5, 10, ByteOrder::kMotorola, false));
  EXPECT_EQ(d[0], 0x2A);
  EXPECT_EQ(d[1], 0x50);
}

TEST(SignalCodec, ExtractInvertsInsertAndLeavesOtherBits) {
  const DbcSignal s = Signal(5, 10, ByteOrder::kMotorola, false);
  FrameData d;
  d.fill(0xFF);
  SignalCodec(s).Insert(0, d);
  // exactly the 10 bits of the signal were cleared: bits 5..0 of byte 0, 7..4 of byte 1
  EXPECT_EQ(d[0], 0xC0);
  EXPECT_EQ(d[1], 0x0F);
  for (std::size_t i = 2; i < 8; ++i) EXPECT_EQ(d[i], 0xFF);
  SignalCodec(s).Insert(0x2A5, d);
  EXPECT_EQ(SignalCodec(s).Extract(d), 0x2A5);
}

TEST(SignalCodec, SignedValuesAreTwosComplement) {
  // the shipped EngineTorque: 7|16@0- (0.5,0): -100 Nm = raw -200 = 0xFF38, big endian
  const DbcSignal torque = Signal(7, 16, ByteOrder::kMotorola, true, 0.5, 0.0, -500, 1000);
  const SignalCodec codec(torque);
  FrameData d{};
  EXPECT_TRUE(codec.Encode(-100.0, d));
  EXPECT_EQ(d[0], 0xFF);
  EXPECT_EQ(d[1], 0x38);
  EXPECT_EQ(codec.Decode(d), -100.0);
  // an 8-bit Intel signed signal spans [-128, 127]
  const SignalCodec byte(Signal(8, 8, ByteOrder::kIntel, true));
  d = FrameData{};
  EXPECT_TRUE(byte.Encode(-1.0, d));
  EXPECT_EQ(d[1], 0xFF);
  EXPECT_EQ(byte.Decode(d), -1.0);
  EXPECT_TRUE(byte.Encode(-128.0, d));
  EXPECT_EQ(d[1], 0x80);
  EXPECT_EQ(byte.Decode(d), -128.0);
  EXPECT_FALSE(byte.Encode(-129.0, d));  // beyond the bits: clamped
  EXPECT_EQ(byte.Decode(d), -128.0);
  EXPECT_FALSE(byte.Encode(200.0, d));
  EXPECT_EQ(byte.Decode(d), 127.0);
}

TEST(SignalCodec, RoundTripIsWithinHalfAnLsb) {
  struct Case {
    DbcSignal s;
    double lo, hi;
  };
  // the shipped DBC's resolutions, both byte orders and signs
  const Case cases[] = {
      {Signal(0, 16, ByteOrder::kIntel, false, 0.01, 0, 0, 655.35), 0, 655.35},
      {Signal(7, 16, ByteOrder::kMotorola, true, 0.5, 0, -500, 1000), -500, 1000},
      {Signal(23, 8, ByteOrder::kMotorola, false, 0.4, 0, 0, 100), 0, 100},
      {Signal(7, 8, ByteOrder::kMotorola, false, 1, -40, -40, 150), -40, 150},
      {Signal(3, 13, ByteOrder::kMotorola, true, 0.03125, 2.5, 0, 0), -125, 125},
  };
  std::mt19937_64 rng(20261212);  // seeded: the same values every run
  for (const Case& c : cases) {
    const SignalCodec codec(c.s);
    std::uniform_real_distribution<double> value(c.lo, c.hi);
    for (int i = 0; i < 2000; ++i) {
      const double v = value(rng);
      FrameData d{};
      ASSERT_TRUE(codec.Encode(v, d)) << v;
      // half an LSB, plus the rounding of (v - offset) / factor and of offset + factor * raw
      const double tol =
          0.5 * codec.resolution() + 8 * std::numeric_limits<double>::epsilon() * std::abs(v);
      EXPECT_LE(std::abs(codec.Decode(d) - v), tol) << v;
    }
  }
}

TEST(SignalCodec, ClampsToThePhysicalRange) {
  // AcceleratorPedal 23|8@0+ (0.4,0) [0|100]: raw 0..250 of the 0..255 the bits hold
  const SignalCodec pedal(Signal(23, 8, ByteOrder::kMotorola, false, 0.4, 0, 0, 100));
  EXPECT_EQ(pedal.raw_min(), 0);
  EXPECT_EQ(pedal.raw_max(), 250);
  FrameData d{};
  EXPECT_FALSE(pedal.Encode(101.0, d));
  EXPECT_EQ(pedal.Decode(d), 100.0);
  EXPECT_TRUE(pedal.Encode(100.1, d));  // within half an LSB of the end: rounds onto it
  EXPECT_EQ(pedal.Decode(d), 100.0);
  EXPECT_FALSE(pedal.Encode(-0.3, d));  // rounds to raw -1: below the range
  EXPECT_EQ(pedal.Decode(d), 0.0);
  EXPECT_FALSE(pedal.Encode(std::nan(""), d));  // NaN is reported, and sends the minimum
  EXPECT_EQ(pedal.Decode(d), 0.0);
  // VehicleSpeed [0|655.35]: the end is raw 65535 although 655.35 / 0.01 is not exactly 65535
  const SignalCodec speed(Signal(0, 16, ByteOrder::kIntel, false, 0.01, 0, 0, 655.35));
  EXPECT_EQ(speed.raw_max(), 65535);
  EXPECT_FALSE(speed.Encode(700.0, d));
  EXPECT_DOUBLE_EQ(speed.Decode(d), 655.35);
  // OilTemperature (1,-40) [-40|150]
  const SignalCodec oil(Signal(7, 8, ByteOrder::kMotorola, false, 1, -40, -40, 150));
  EXPECT_FALSE(oil.Encode(-50.0, d));
  EXPECT_EQ(oil.Decode(d), -40.0);
  EXPECT_EQ(d[0], 0x00);
  EXPECT_TRUE(oil.Encode(90.0, d));
  EXPECT_EQ(d[0], 130);
}

TEST(SignalCodec, MaskAndEmptyRange) {
  std::uint64_t mask = 0;
  EXPECT_TRUE(SignalBitMask(Signal(5, 10, ByteOrder::kMotorola, false), 2, &mask));
  EXPECT_EQ(mask, 0xF03Fu);  // bits 0..5 and 12..15
  EXPECT_FALSE(SignalBitMask(Signal(5, 10, ByteOrder::kMotorola, false), 1, &mask));
  EXPECT_FALSE(SignalBitMask(Signal(60, 8, ByteOrder::kIntel, false), 8, &mask));
  // Motorola running past byte 7
  EXPECT_FALSE(SignalBitMask(Signal(57, 8, ByteOrder::kMotorola, false), 8, &mask));
  EXPECT_TRUE(SignalCodec::RawRangeIsEmpty(Signal(0, 4, ByteOrder::kIntel, false, 1, 0, 20, 30)));
  EXPECT_FALSE(SignalCodec::RawRangeIsEmpty(Signal(0, 4, ByteOrder::kIntel, false, 1, 0, 0, 0)));
}

}  // namespace
}  // namespace awdsim
