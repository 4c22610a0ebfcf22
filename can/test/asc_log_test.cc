// The ASC log's text: the header python-can's ASCReader needs, one line per frame in Vector's
// column layout.

#include "can/asc_log.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace awdsim {
namespace {

TEST(AscLog, HeaderAndFrameLines) {
  std::vector<CanFrame> frames(2);
  frames[0].time_s = 0.01;
  frames[0].id = 0x1A0;
  frames[0].data = {0x00, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77};
  frames[1].time_s = 12.345678;
  frames[1].id = 0x18FEF100;
  frames[1].extended = true;
  frames[1].dlc = 2;
  frames[1].data = {0xAB, 0x0C};
  std::istringstream in(AscLog(frames));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0], "date Thu Jan 1 12:00:00.000 am 1970");
  EXPECT_EQ(lines[1], "base hex  timestamps absolute");
  EXPECT_EQ(lines[2], "internal events logged");
  EXPECT_EQ(lines[4], "Begin Triggerblock Thu Jan 1 12:00:00.000 am 1970");
  EXPECT_EQ(lines[5], "   0.000000 Start of measurement");
  EXPECT_EQ(lines[6], "   0.010000 1  1A0             Rx   d 8 00 11 22 33 44 55 66 77");
  EXPECT_EQ(lines[7], "  12.345678 1  18FEF100x       Rx   d 2 AB 0C");
  EXPECT_EQ(lines[8], "End TriggerBlock");
}

}  // namespace
}  // namespace awdsim
