// SuiteProgress: the estimate of the time left from a previous run's case times (scaled by this
// run's pace), from the finished parts without one; nothing printed when stderr is no terminal.
#include "harness/Progress.hpp"

#include <gtest/gtest.h>

namespace {

TEST(SuiteProgress, EstimatesFromThePreviousRun) {
  harness::SuiteProgress p("quick", {{"a", 10.0}, {"b", 20.0}, {"c", 30.0}}, false);
  EXPECT_DOUBLE_EQ(p.estimateLeft(0.0), 60.0);
  p.partStarted("dem", 0, 2);
  p.caseStarted("a");
  EXPECT_NE(p.line(3.0).find("dem (1/2), case a, 0/3 cases done, 3s elapsed, ~57s left"), std::string::npos)
      << p.line(3.0);
  p.caseDone("a", 5.0); // twice as fast as last time
  EXPECT_DOUBLE_EQ(p.estimateLeft(5.0), 25.0);
  EXPECT_NE(p.line(5.0).find("1/3 cases done, 5s elapsed, ~25s left"), std::string::npos) << p.line(5.0);
}

TEST(SuiteProgress, WithoutAPreviousRunTheFinishedPartsGiveTheEstimate) {
  harness::SuiteProgress p("quick", {}, false);
  EXPECT_LT(p.estimateLeft(1.0), 0.0);
  EXPECT_NE(p.line(1.0).find("time left unknown"), std::string::npos);
  p.partStarted("dem", 0, 4);
  p.partDone(3);
  EXPECT_GE(p.estimateLeft(1.0), 0.0);
  EXPECT_NE(p.line(1.0).find("3 cases done"), std::string::npos) << p.line(1.0);
}

TEST(SuiteProgress, ScopeInstallsAndRemoves) {
  EXPECT_EQ(harness::SuiteProgress::current(), nullptr);
  harness::SuiteProgress p("x", {}, false);
  {
    const harness::SuiteProgress::Scope scope(p);
    EXPECT_EQ(harness::SuiteProgress::current(), &p);
    harness::CaseResult c;
    c.name = "one";
    harness::recordCost(c, harness::Stopwatch{}); // reports the finished case
  }
  EXPECT_EQ(harness::SuiteProgress::current(), nullptr);
  EXPECT_NE(p.line(0.0).find("1 cases done"), std::string::npos) << p.line(0.0);
}

} // namespace
