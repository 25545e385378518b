// DEVStone: the closed-form counts of atomics, transitions and events for each shape.
#include <gtest/gtest.h>

#include <tuple>

#include "scn/devs/devs.hpp"
#include "scn/devs/devstone.hpp"

using namespace scn::devs;
namespace ds = scn::devs::devstone;

namespace {

struct Counts {
  std::uint64_t atomics, internal, external, events;
};

// Runs one DEVStone model; the generator's own transition is not counted.
Counts run(ds::Shape shape, int w, int d) {
  Simulator sim(ds::make(shape, w, d));
  sim.run();
  const auto& gen = static_cast<const Atomic&>(sim.root().component("generator"));
  const auto& st = sim.statistics();
  return {sim.atomic_count() - 1, st.transitions.internal + st.transitions.confluent - gen.counts().internal,
          st.transitions.external + st.transitions.confluent, st.events};
}

}  // namespace

class DevstoneCounts : public ::testing::TestWithParam<std::tuple<ds::Shape, int, int>> {};

TEST_P(DevstoneCounts, MatchClosedForm) {
  auto [shape, w, d] = GetParam();
  const Counts got = run(shape, w, d);
  const ds::Expected want = ds::expected(shape, w, d);
  EXPECT_EQ(got.atomics, want.atomics);
  EXPECT_EQ(got.internal, want.internal_transitions);
  EXPECT_EQ(got.external, want.external_transitions);
  EXPECT_EQ(got.events, want.events);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, DevstoneCounts,
    ::testing::Values(std::make_tuple(ds::Shape::kLI, 1, 1), std::make_tuple(ds::Shape::kLI, 5, 4),
                      std::make_tuple(ds::Shape::kLI, 100, 100), std::make_tuple(ds::Shape::kHI, 5, 4),
                      std::make_tuple(ds::Shape::kHI, 100, 100), std::make_tuple(ds::Shape::kHO, 5, 4),
                      std::make_tuple(ds::Shape::kHO, 100, 100), std::make_tuple(ds::Shape::kHOmod, 3, 3),
                      std::make_tuple(ds::Shape::kHOmod, 6, 5), std::make_tuple(ds::Shape::kHOmod, 20, 20)),
    [](const auto& param_info) {
      return std::string(ds::shape_name(std::get<0>(param_info.param))) + "_" +
             std::to_string(std::get<1>(param_info.param)) + "x" + std::to_string(std::get<2>(param_info.param));
    });

// The figures quoted by the peers' tests tie the closed forms above (and so the runs checked
// against them) to published numbers.
TEST(Devstone, PublishedFigures) {
  EXPECT_EQ(ds::expected(ds::Shape::kLI, 100, 100).internal_transitions, 9802u);
  EXPECT_EQ(ds::expected(ds::Shape::kHI, 100, 100).internal_transitions, 490051u);
  EXPECT_EQ(ds::expected(ds::Shape::kHO, 100, 100).internal_transitions, 490051u);
  EXPECT_EQ(ds::expected(ds::Shape::kHOmod, 20, 20).events, 4097389u);
  EXPECT_EQ(ds::expected(ds::Shape::kHI, 300, 300).internal_transitions, 13410151u);
  EXPECT_EQ(ds::expected(ds::Shape::kHOmod, 30, 30).events, 34569364u);
}

TEST(Devstone, BadArguments) {
  EXPECT_THROW(ds::make(ds::Shape::kLI, 0, 3), std::invalid_argument);
  EXPECT_THROW(ds::parse_shape("XX"), std::invalid_argument);
}
