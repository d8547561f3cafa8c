// Sweep grids: axes (text form, spacing, exact ends), task numbering, and the validation of
// ranges and of every point against the model, with messages naming the value.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rheochaos/sweep/settings.hpp"
#include "sweep_test_support.hpp"

namespace {

using namespace rheochaos;
using sweep::parse_axis;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(SweepAxis, LinearAndLogarithmicValuesHitTheEndsExactly) {
  const auto lin = parse_axis("phi:0.79:0.82:4");
  EXPECT_EQ(lin.parameter, sweep::Parameter::phi);
  EXPECT_EQ(lin.spacing, sweep::Spacing::linear);
  const auto v = lin.values();
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v.front(), 0.79);
  EXPECT_EQ(v.back(), 0.82);
  EXPECT_NEAR(v[1], 0.80, 1e-15);
  const auto log = parse_axis("sigma:1e-3:1:4:log").values();
  EXPECT_EQ(log.front(), 1e-3);
  EXPECT_EQ(log.back(), 1.0);
  EXPECT_NEAR(log[1], 1e-2, 1e-16);
  EXPECT_NEAR(log[2], 1e-1, 1e-15);
  EXPECT_EQ(parse_axis("gamma:0.001:0.001:1").values(), std::vector<double>{0.001});
  EXPECT_EQ(parse_axis("L:5:20:3").parameter, sweep::Parameter::length);
  EXPECT_EQ(parse_axis("Gamma:1e-4:1e-2:3:log").text(), "gamma:1e-04:0.01:3:log");
  EXPECT_EQ(parse_axis(parse_axis("sigma:0.1:0.3:5").text()).values(), parse_axis("sigma:0.1:0.3:5").values());
}

TEST(SweepAxis, BadAxesAreRefusedNamingTheValue) {
  EXPECT_NE(message_of([] { (void)parse_axis("phi:0.82:0.79:4"); }).find("empty range 0.82 to 0.79"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("phi:0.8:0.8:4"); }).find("empty range"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("phi:0.79:0.8:0"); }).find("0 points"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("temperature:1:2:3"); }).find("unknown sweep axis 'temperature'"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("phi:a:0.8:3"); }).find("start 'a' is not a number"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("phi:0.7:0.8:2.5"); }).find("points '2.5'"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("sigma:0:1:3:log"); }).find("log spacing needs a start > 0, not 0"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("sigma:0.1:1:3:cubic"); }).find("spacing 'cubic'"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("sigma:0.1:1"); }).find("NAME:FIRST:LAST:POINTS"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_axis("sigma:0.1:inf:3"); }).find("inf"), std::string::npos);
}

TEST(SweepGrid, TasksRunXFastestThenSeeds) {
  sweep::Grid grid{parse_axis("phi:0.79:0.8:3"), parse_axis("sigma:0.1:0.2:2"), 2};
  ASSERT_EQ(grid.points(), 6u);
  ASSERT_EQ(grid.tasks(), 12u);
  const auto t = grid.task(7);  // point 3 (ix 0, iy 1), seed 1
  EXPECT_EQ(t.point, 3u);
  EXPECT_EQ(t.seed, 1);
  EXPECT_EQ(t.ix, 0);
  EXPECT_EQ(t.iy, 1);
  EXPECT_EQ(t.x, 0.79);
  EXPECT_EQ(t.y, 0.2);
  EXPECT_THROW((void)grid.task(12), std::out_of_range);
  grid.y = parse_axis("phi:0.7:0.8:2");
  EXPECT_NE(message_of([&] { grid.validate(); }).find("sweep axis phi given twice"), std::string::npos);
  sweep::Grid no_seeds{parse_axis("phi:0.79:0.8:3"), std::nullopt, 0};
  EXPECT_NE(message_of([&] { no_seeds.validate(); }).find("seeds = 0"), std::string::npos);
}

TEST(SweepSettings, EveryPointIsCheckedAgainstTheModel) {
  auto s = rheochaos::testing::tiny_sweep();
  EXPECT_NO_THROW(s.validate());
  s.grid.x = parse_axis("phi:0.8:1:2");  // a(1) = 0: no flow curve the integrator can take
  EXPECT_NE(message_of([&] { s.validate(); }).find("sweep point phi = 1, sigma = 0.05: phi = 1 gives a(phi) = 0"),
            std::string::npos);
  s.base.problem.model.packing_law =
      std::make_shared<model::TabulatedPacking>(std::vector{0.78, 0.8, 0.82}, std::vector{0.7, 0.4, 0.1});
  s.grid.x = parse_axis("phi:0.79:0.83:3");
  const auto m = message_of([&] { s.validate(); });
  EXPECT_NE(m.find("sweep point phi = 0.83"), std::string::npos) << m;
  EXPECT_NE(m.find("0.83"), m.rfind("0.83")) << "the law's message names it too: " << m;
  s = rheochaos::testing::tiny_sweep();
  s.grid.y = parse_axis("gamma:-1:1:3");
  EXPECT_NE(message_of([&] { s.validate(); }).find("sweep point phi = 0.79, gamma = -1"), std::string::npos);
  s.grid.y = parse_axis("length:0:1:2");
  EXPECT_NE(message_of([&] { s.validate(); }).find("length = 0"), std::string::npos);
}

TEST(SweepSettings, EachPointStartsFlowingWhereFlowExistsElseJammed) {
  auto s = rheochaos::testing::tiny_sweep(3);
  s.grid.x = parse_axis("phi:0.79:0.81:2");
  s.grid.y = parse_axis("sigma:0.3:0.3:1");  // at φ = 0.81, γ̇(0.3) < 0
  const auto flowing = s.task_run(s.grid.task(0));
  const auto jammed = s.task_run(s.grid.task(5));
  EXPECT_EQ(flowing.problem.initial.state, pde::InitialState::stationary_flow);
  EXPECT_EQ(jammed.problem.initial.state, pde::InitialState::jammed);
  EXPECT_EQ(jammed.problem.initial.perturbation.seed, s.base.problem.initial.perturbation.seed + 2);
  EXPECT_EQ(jammed.problem.phi, 0.81);
  EXPECT_EQ(jammed.problem.drive.value, 0.3);
  s.start = sweep::Start::jammed;
  EXPECT_EQ(s.task_run(s.grid.task(0)).problem.initial.state, pde::InitialState::jammed);
}

TEST(SweepSettings, TheFingerprintFollowsWhatFixesTheRows) {
  const auto s = rheochaos::testing::tiny_sweep();
  auto other = s;
  other.base.problem.phi = 0.6;  // swept: its base value does not count
  EXPECT_EQ(other.fingerprint(), s.fingerprint());
  other.classification.lyapunov.max_time = 21;
  EXPECT_NE(other.fingerprint(), s.fingerprint());
  other = s;
  other.base.grid.points = 12;
  EXPECT_NE(other.fingerprint(), s.fingerprint());
  other = s;
  other.grid.seeds = 2;
  EXPECT_NE(other.fingerprint(), s.fingerprint());
  EXPECT_EQ(s.fingerprint().size(), 16u);
}

}  // namespace
