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

// The unit a user writes, and it reads back to the same dimension with factor 1.
TEST(Units, UnitTextIsWhatAUserWrites) {
  EXPECT_EQ(unit_text(d::stiffness), "N/m");
  EXPECT_EQ(unit_text(d::torque), "N.m");
  EXPECT_EQ(unit_text(d::damping), "N.s/m");
  EXPECT_EQ(unit_text(d::torque * d::time / d::angle), "N.m.s/rad");
  EXPECT_EQ(unit_text(d::force * d::time), "N.s");
  EXPECT_EQ(unit_text(d::force / d::velocity / d::velocity), "kg/m");  // N.s^2/m^2 is kg/m
  EXPECT_EQ(unit_text(d::none), "1");
  EXPECT_EQ(unit_text(Dimension{0, 0, -1, -2}), "s^-1.rad^-2");
  UnitTable u;
  for (int l = -3; l <= 3; ++l)
    for (int m = -1; m <= 2; ++m)
      for (int t = -3; t <= 2; ++t)
        for (int a = -1; a <= 1; ++a) {
          const Dimension dim{static_cast<std::int8_t>(l), static_cast<std::int8_t>(m), static_cast<std::int8_t>(t),
                              static_cast<std::int8_t>(a)};
          if (dim.dimensionless()) continue;
          const auto q = u.parse(unit_text(dim));
          ASSERT_TRUE(q) << unit_text(dim);
          EXPECT_EQ(q->dim, dim) << unit_text(dim);
          EXPECT_DOUBLE_EQ(q->si, 1.0) << unit_text(dim);
        }
}

}  // namespace scn::dsl
