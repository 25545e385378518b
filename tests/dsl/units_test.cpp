#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scn/dsl/units.hpp"

namespace scn::dsl {
namespace d = plugin::dim;

TEST(Units, SimpleUnitsAreSI) {
  UnitTable u;
  EXPECT_DOUBLE_EQ(u.parse("mm")->si, 1e-3);
  EXPECT_DOUBLE_EQ(u.parse("km")->si, 1e3);
  EXPECT_DOUBLE_EQ(u.parse("min")->si, 60);
  EXPECT_DOUBLE_EQ(u.parse("h")->si, 3600);
  EXPECT_DOUBLE_EQ(u.parse("t")->si, 1000);
  EXPECT_DOUBLE_EQ(u.parse("tf")->si, 9806.65);
  EXPECT_DOUBLE_EQ(u.parse("MN")->si, 1e6);
  EXPECT_DOUBLE_EQ(u.parse("deg")->si, std::numbers::pi / 180);
  EXPECT_EQ(u.parse("deg")->dim, d::angle);
  EXPECT_EQ(u.parse("tf")->dim, d::force);
  EXPECT_EQ(u.parse("t")->dim, d::mass);
}

TEST(Units, CompoundUnits) {
  UnitTable u;
  EXPECT_DOUBLE_EQ(u.parse("m/min")->si, 1.0 / 60);
  EXPECT_EQ(u.parse("m/min")->dim, d::velocity);
  EXPECT_DOUBLE_EQ(u.parse("deg/min")->si, std::numbers::pi / 180 / 60);
  EXPECT_EQ(u.parse("deg/min")->dim, d::angular_velocity);
  EXPECT_EQ(u.parse("rad/s")->dim, d::angular_velocity);
  EXPECT_EQ(u.parse("deg/s")->dim, d::angular_velocity);
  EXPECT_EQ(u.parse("N/m")->dim, d::stiffness);
  EXPECT_DOUBLE_EQ(u.parse("kN/m")->si, 1e3);
  EXPECT_EQ(u.parse("N.s/m")->dim, d::damping);
  EXPECT_EQ(u.parse("N\xC2\xB7s/m")->dim, d::damping);  // N·s/m
  EXPECT_EQ(u.parse("kg.m^2")->dim, d::inertia);
  EXPECT_EQ(u.parse("kg\xC2\xB7m^2")->dim, d::inertia);
  EXPECT_EQ(u.parse("m/s^2")->dim, d::acceleration);
  EXPECT_EQ(u.parse("s^-1")->dim, d::time.pow(-1));
  EXPECT_DOUBLE_EQ(u.parse("kN.m.s/rad")->si, 1e3);
}

TEST(Units, AngleIsItsOwnDimension) {
  UnitTable u;
  // A joint rate in m/min must not pass for deg/min.
  EXPECT_NE(u.parse("m/min")->dim, u.parse("deg/min")->dim);
  EXPECT_NE(u.parse("rad")->dim, d::none);
}

TEST(Units, UnknownSymbolIsReported) {
  UnitTable u;
  UnitParseError e{};
  EXPECT_FALSE(u.parse("deg/mn", &e));
  EXPECT_EQ(e.symbol, "mn");
  EXPECT_EQ(e.offset, 4u);
}

}  // namespace scn::dsl
