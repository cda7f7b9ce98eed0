#include "clever/core/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace clever {
namespace {

TEST(NumberFormat, KeepsThreeSignificantDigitsWithTrailingZeros) {
  EXPECT_EQ(FormatNumber(9.28889), "9.29");
  EXPECT_EQ(FormatNumber(0.98), "0.980");
  EXPECT_EQ(FormatNumber(0.853778), "0.854");
  EXPECT_EQ(FormatNumber(12.0), "12.0");
  EXPECT_EQ(FormatNumber(123.456), "123");
  EXPECT_EQ(FormatNumber(1234.5), "1230");
  EXPECT_EQ(FormatNumber(-41.777), "-41.8");
  EXPECT_EQ(FormatNumber(0.00123456), "0.00123");
}

TEST(NumberFormat, CarriesARoundingIntoTheNextDecade) {
  EXPECT_EQ(FormatNumber(9.996), "10.0");
  EXPECT_EQ(FormatNumber(99.96), "100");
  EXPECT_EQ(FormatNumber(0.99996), "1.00");
  EXPECT_EQ(FormatNumber(999999.0), "1.00e+06");
}

TEST(NumberFormat, UsesExponentsOnlyForVerySmallOrVeryLargeMagnitudes) {
  EXPECT_EQ(FormatNumber(1.5e-5), "1.50e-05");
  EXPECT_EQ(FormatNumber(2.5e7), "2.50e+07");
  EXPECT_EQ(FormatNumber(0.001), "0.00100");
}

TEST(NumberFormat, WritesZeroWithoutASign) {
  EXPECT_EQ(FormatNumber(0.0), "0");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatFixed(-0.0001, 3), "0.000");
  EXPECT_EQ(FormatFixed(-0.0, 2), "0.00");
  EXPECT_EQ(FormatFixed(-0.0006, 3), "-0.001");
}

TEST(NumberFormat, NamesNonFiniteValues) {
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberFormat, PutsTheUnitAfterTheNumber) {
  EXPECT_EQ(FormatQuantity(2.0, "s"), "2.00 s");
  EXPECT_EQ(FormatQuantity(9.28889, "x"), "9.29x");
  EXPECT_EQ(FormatQuantity(0.5, "m/s"), "0.500 m/s");
  EXPECT_EQ(FormatQuantity(3.0, ""), "3.00");
}

}  // namespace
}  // namespace clever
