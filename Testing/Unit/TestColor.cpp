// SPDX-License-Identifier: BSD-3-Clause
#include "io/Color.h"

#include <gtest/gtest.h>

#include <limits>

using surfelkit::colorByte;

TEST(Color, IntegerRangeIsClampedAndRounded)
{
  EXPECT_EQ(colorByte(0, false), 0);
  EXPECT_EQ(colorByte(128, false), 128);
  EXPECT_EQ(colorByte(254.6, false), 255);
  EXPECT_EQ(colorByte(300, false), 255);
  EXPECT_EQ(colorByte(-5, false), 0);
}

TEST(Color, UnitRangeIsScaled)
{
  EXPECT_EQ(colorByte(0.5, true), 128);
  EXPECT_EQ(colorByte(1.0, true), 255);
  EXPECT_EQ(colorByte(2.0, true), 255);
  EXPECT_EQ(colorByte(-1.0, true), 0);
}

TEST(Color, NonFiniteValuesAreDefined)
{
  // Casting these to uint8_t directly would be undefined behaviour.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(colorByte(nan, true), 0);
  EXPECT_EQ(colorByte(nan, false), 0);
  EXPECT_EQ(colorByte(inf, true), 255);
  EXPECT_EQ(colorByte(-inf, false), 0);
}
