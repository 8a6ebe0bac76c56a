// Unit tests of navbox-wcet's own parts: the nearest-rank statistics, the rig
// that brings the LR-INS to full capacity in both worst-case slot orders,
// every step doing what its name says without allocating, a step that does
// not do its work being caught, and the Cortex-A8 estimate's scaling.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "rt_core/executive/allocation_counter.hpp"
#include "tools/wcet/callgrind_probe.hpp"
#include "tools/wcet/wcet_report.hpp"
#include "tests/wcet/wcet_report_check.hpp"
#include "tools/wcet/wcet_steps.hpp"

namespace navbox::wcet {
namespace {

/// A report as navbox-wcet writes it, with every checked step timed.
nlohmann::json complete_report() {
  Report r;
  for (const std::string& name : checked_steps()) {
    StepResult s;
    s.name = name;
    s.what = "a step";
    s.warm = TimeSummary{.runs = 3, .min_us = 1.0, .median_us = 2.0, .p99_us = 3.0, .max_us = 4.0};
    s.instructions = 1000;
    r.steps.push_back(s);
  }
  return nlohmann::json::parse(json(r));
}

TEST(WcetReportCheck, PassesACompleteReport) { EXPECT_NO_THROW(check_wcet_report(complete_report())); }

TEST(WcetReportCheck, FailsWhenAKeyIsMissing) {
  nlohmann::json no_worst_cycle = complete_report();
  no_worst_cycle.erase("worst_cycle_us");
  EXPECT_THROW(check_wcet_report(no_worst_cycle), std::runtime_error);
  nlohmann::json no_p99 = complete_report();
  no_p99.at("steps").at("marginalize").erase("p99_us");
  EXPECT_THROW(check_wcet_report(no_p99), std::runtime_error);
  nlohmann::json no_step = complete_report();
  no_step.at("steps").erase("worst_cycle");
  EXPECT_THROW(check_wcet_report(no_step), std::runtime_error);
}

TEST(WcetReportCheck, FailsOnAWrongPeriod) {
  nlohmann::json report = complete_report();
  report["period_us"] = 2000;
  EXPECT_THROW(check_wcet_report(report), std::runtime_error);
}

TEST(WcetStatistics, NearestRank) {
  std::vector<double> s;
  for (int i = 100; i >= 1; --i) s.push_back(double(i));
  const TimeSummary t = summarize(s);
  EXPECT_EQ(t.runs, 100);
  EXPECT_DOUBLE_EQ(t.min_us, 1.0);
  EXPECT_DOUBLE_EQ(t.median_us, 50.0);
  EXPECT_DOUBLE_EQ(t.p99_us, 99.0);
  EXPECT_DOUBLE_EQ(t.max_us, 100.0);
  std::vector<double> one{7.0};
  const TimeSummary u = summarize(one);
  EXPECT_DOUBLE_EQ(u.p99_us, 7.0);
  EXPECT_DOUBLE_EQ(u.median_us, 7.0);
}

TEST(WcetRig, FullCapacityInBothWorstCaseOrders) {
  const WcetRig<double> rig(10);
  const auto a = rig.full_capacity(SlotOrder::kClonesAtPeak);
  ASSERT_EQ(a.filter->covariance().size(), estimation::kStateCapacity);
  EXPECT_EQ(a.filter->slot(0).kind, estimation::SlotKind::kPrf);
  EXPECT_EQ(a.filter->slot(1).kind, estimation::SlotKind::kPrf);
  EXPECT_EQ(a.filter->slot(estimation::kMaxSlots - 1).kind, estimation::SlotKind::kClone);
  const auto b = rig.full_capacity(SlotOrder::kPrfsAtPeak);
  ASSERT_EQ(b.filter->covariance().size(), estimation::kStateCapacity);
  EXPECT_EQ(b.filter->slot(0).kind, estimation::SlotKind::kClone);
  EXPECT_EQ(b.filter->slot(estimation::kMaxSlots - 2).kind, estimation::SlotKind::kPrf);
  EXPECT_EQ(b.filter->slot(estimation::kMaxSlots - 1).kind, estimation::SlotKind::kPrf);
  EXPECT_TRUE(a.filter->covariance().valid());
  EXPECT_TRUE(b.filter->covariance().valid());
}

void run_all_steps(int imu_per_cycle) {
  const WcetRig<double> rig(imu_per_cycle);
  auto steps = make_steps(rig);
  ASSERT_EQ(steps.size(), 11u);
  for (auto& s : steps) {
    for (int k = 0; k < 3; ++k) {  // a step must be repeatable from its saved state
      s->restore();
      if (k == 2) s->run_on_a_copy();  // --cold-split: leaves the state run() uses as restored
      std::size_t allocations = 0;
      {
        const executive::AllocationScope scope;
        s->run();
        allocations = scope.allocations();
      }
      EXPECT_EQ(s->verify(), "") << s->name();
      EXPECT_EQ(allocations, 0u) << s->name();
    }
  }
}

TEST(WcetSteps, EveryStepDoesItsWorkWithoutAllocating) { run_all_steps(10); }
TEST(WcetSteps, OneImuSamplePerCycle) { run_all_steps(1); }

TEST(WcetSteps, AStepThatDoesNotDoItsWorkIsCaught) {
  const WcetRig<double> rig(10);
  auto st = rig.full_capacity(SlotOrder::kClonesAtPeak);
  rig.feed_imu(*st.filter, 10);
  ExpectedEffect claims_a_clone;
  claims_a_clone.counters.predictions = 1;
  claims_a_clone.counters.clones_taken = 1;  // a plain cycle takes none
  FilterStep<double, ProductCovariance<double>> step("bogus", "plain cycle claiming a clone",
                                                     std::move(st), StepInputs{}, claims_a_clone);
  step.restore();
  step.run();
  EXPECT_NE(step.verify().find("clones_taken"), std::string::npos) << step.verify();
}

TEST(WcetSteps, MeasuredTrampolineRunsTheStep) {
  int calls = 0;
  navbox_wcet_measured([](void* c) { ++*static_cast<int*>(c); }, &calls);
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(running_on_valgrind());
}

TEST(WcetA8Estimate, ScalesWithInstructionsAndDoubleCostsMore) {
  const A8Estimate d = a8_estimate(1'000'000, false), f = a8_estimate(1'000'000, true);
  EXPECT_LT(d.low_us, d.mid_us);
  EXPECT_LT(d.mid_us, d.high_us);
  EXPECT_GT(d.mid_us, f.mid_us);
  EXPECT_NEAR(a8_estimate(2'000'000, false).mid_us, 2.0 * d.mid_us, 1e-9);
}

}  // namespace
}  // namespace navbox::wcet
