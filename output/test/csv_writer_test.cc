#include "output/csv_writer.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "output/output_error.h"

namespace awdsim {
namespace {

using Limits = std::numeric_limits<double>;

// the data lines of a CSV text (after the header), each split at ','
std::vector<std::vector<std::string_view>> Fields(std::string_view text) {
  std::vector<std::vector<std::string_view>> rows;
  text.remove_prefix(text.find('\n') + 1);
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text.remove_prefix(eol + 1);
    auto& row = rows.emplace_back();
    for (std::size_t comma; (comma = line.find(',')) != std::string_view::npos;) {
      row.push_back(line.substr(0, comma));
      line.remove_prefix(comma + 1);
    }
    row.push_back(line);
  }
  return rows;
}

double Parse(std::string_view s) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(ec, std::errc()) << s;
  EXPECT_EQ(ptr, s.data() + s.size()) << s;
  return v;
}

TEST(CsvWriter, HeaderListsTheColumns) {
  CsvWriter w({"time_s", "pressure_Pa", "slip_speed_rad_s"});
  EXPECT_EQ(w.str(), "time_s,pressure_Pa,slip_speed_rad_s\n");
  EXPECT_EQ(w.columns().size(), 3u);
}

TEST(CsvWriter, HeaderQuotesNamesThatNeedIt) {
  CsvWriter w({"a,b", "say \"hi\"", "plain"});
  EXPECT_EQ(w.str(), "\"a,b\",\"say \"\"hi\"\"\",plain\n");
}

// Exactness, not closeness: every number must parse back to the same bits. Seeded random bit
// patterns cover all exponents (subnormals included); the edge values are listed explicitly.
TEST(CsvWriter, NumbersRoundTripBitExactly) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1e-300,
                                -1e-300,
                                0.1,
                                1.0 / 3.0,
                                Limits::denorm_min(),
                                -Limits::denorm_min(),
                                Limits::min(),
                                Limits::min() - Limits::denorm_min(),  // largest subnormal
                                Limits::max(),
                                Limits::lowest(),
                                Limits::epsilon(),
                                1e21,
                                123456789012345680.0,
                                -2.2250738585072014e-308};
  std::mt19937_64 rng(20240611);  // seeded: reproducible
  while (values.size() < 4000) {
    const double v = std::bit_cast<double>(rng());
    if (std::isfinite(v)) values.push_back(v);
  }
  // and subnormals specifically: exponent bits zero, random mantissa and sign
  for (int i = 0; i < 1000; ++i) {
    values.push_back(std::bit_cast<double>(rng() & 0x800F'FFFF'FFFF'FFFFull));
  }
  constexpr std::size_t kColumns = 5;
  while (values.size() % kColumns != 0) values.push_back(0.5);

  CsvWriter w({"a", "b", "c", "d", "e"});
  for (std::size_t i = 0; i < values.size(); i += kColumns) {
    w.AddRow(std::span<const double>(values).subspan(i, kColumns));
  }
  const auto rows = Fields(w.str());
  ASSERT_EQ(rows.size(), values.size() / kColumns);
  EXPECT_EQ(w.rows(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), kColumns);
    for (std::size_t c = 0; c < kColumns; ++c) {
      const double expected = values[r * kColumns + c];
      EXPECT_EQ(std::bit_cast<std::uint64_t>(Parse(rows[r][c])),
                std::bit_cast<std::uint64_t>(expected))
          << rows[r][c];
      EXPECT_LE(rows[r][c].size(), CsvWriter::kMaxNumberChars);
    }
  }
}

TEST(CsvWriter, ShortestTextAndSpecialValues) {
  CsvWriter w({"x"});
  for (double v : {0.1, -0.0, 1e-300, 5e-324, 2.0, Limits::quiet_NaN(), -Limits::quiet_NaN(),
                   Limits::infinity(), -Limits::infinity()}) {
    const double row[] = {v};
    w.AddRow(row);
  }
  EXPECT_EQ(w.str(), "x\n0.1\n-0\n1e-300\n5e-324\n2\nnan\nnan\ninf\n-inf\n");
}

// The worst-case row is kColumns numbers of kMaxNumberChars; after Reserve(n) adding n of them
// must neither reallocate nor move the buffer.
TEST(CsvWriter, ReserveAvoidsAllocationPerRow) {
  constexpr std::size_t kRows = 1000;
  CsvWriter w({"a", "b", "c"});
  w.Reserve(kRows);
  const std::size_t capacity = w.str().capacity();
  const char* data = w.str().data();
  const double worst[] = {-2.2250738585072014e-308, -2.2250738585072014e-308,
                          -2.2250738585072014e-308};
  for (std::size_t i = 0; i < kRows; ++i) w.AddRow(worst);
  EXPECT_EQ(w.str().capacity(), capacity);
  EXPECT_EQ(w.str().data(), data);
}

TEST(CsvWriter, IdenticalInputGivesIdenticalBytes) {
  auto write = [] {
    CsvWriter w({"t_s", "y"});
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (int i = 0; i < 100; ++i) {
      const double row[] = {i * 1e-3, u(rng)};
      w.AddRow(row);
    }
    return w.Take();
  };
  EXPECT_EQ(write(), write());
}

TEST(CsvWriter, TakeAndFlushEmptyTheBuffer) {
  CsvWriter w({"x"});
  const double row[] = {1.5};
  w.AddRow(row);
  EXPECT_EQ(w.Take(), "x\n1.5\n");
  EXPECT_EQ(w.str(), "");
  w.AddRow(row);

  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  w.FlushTo(f);
  EXPECT_EQ(w.str(), "");
  w.AddRow(row);
  w.FlushTo(f);
  std::rewind(f);
  char buf[32] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf, n), "1.5\n1.5\n");
}

TEST(CsvWriter, FlushToAStreamThatRefusesThrows) {
  CsvWriter w({"x"});
  std::FILE* f = std::fopen("/dev/null", "r");  // read-only: every write fails
  ASSERT_NE(f, nullptr);
  EXPECT_THROW(w.FlushTo(f), OutputError);
  std::fclose(f);
}

TEST(CsvWriterDeathTest, RowOfTheWrongWidthAborts) {
  CsvWriter w({"a", "b"});
  const double row[] = {1.0};
  EXPECT_DEATH(w.AddRow(row), "one value per column");
}

}  // namespace
}  // namespace awdsim
