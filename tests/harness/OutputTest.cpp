// Output contracts: summary.json round-trips through the design.md schema, and an atomic write
// that fails leaves neither a partial file nor a temporary behind (and keeps an older file).
#include "harness/Output.hpp"

#include "harness/Json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

harness::CaseResult fullCase() {
  harness::CaseResult c;
  c.name = "restitution \"e\"=0.3\n";
  c.method = "dem";
  c.params = {{"e_set", 0.3}, {"tiny", 1.25e-300}};
  c.metrics = {{"measured", 0.29876543210987654}, {"huge", -6.02e23}};
  c.reference = harness::ReferenceValue{0.3, "set value, see reference/hertz"};
  c.tolerance = 0.02;
  c.pass = true;
  c.wall_s = 1.5;
  c.cpu_s = 2.75;
  c.peak_rss_mb = 31.0;
  c.effects = {"gravity", "hertz_mindlin"};
  c.effect_wall_s = {{"contact", 0.125}, {"integration", 0.0625}};
  return c;
}

TEST(Summary, RoundTripsEveryField) {
  harness::CaseResult informational;
  informational.name = "info";
  informational.method = "pnm";
  informational.metrics["nan_metric"] = std::nan("");
  const harness::SummaryHeader header{"quick", 2, "9.9.9", "abc1234"};
  const std::string text = harness::summaryToJson(header, {fullCase(), informational}).dump(2);
  harness::SummaryHeader back;
  const auto cases = harness::casesFromSummary(harness::Json::parse(text), &back);
  EXPECT_EQ(back.suite, "quick");
  EXPECT_EQ(back.threads, 2);
  EXPECT_EQ(back.version, "9.9.9");
  EXPECT_EQ(back.gitSha, "abc1234");
  ASSERT_EQ(cases.size(), 2u);
  const auto& a = cases[0];
  const auto expected = fullCase();
  EXPECT_EQ(a.name, expected.name);
  EXPECT_EQ(a.method, expected.method);
  EXPECT_EQ(a.params, expected.params);
  EXPECT_EQ(a.metrics, expected.metrics); // exact: numbers are written in shortest round-trip form
  ASSERT_TRUE(a.reference);
  EXPECT_EQ(a.reference->value, 0.3);
  EXPECT_EQ(a.reference->source, expected.reference->source);
  EXPECT_EQ(a.tolerance, expected.tolerance);
  EXPECT_EQ(a.pass, expected.pass);
  EXPECT_EQ(a.wall_s, 1.5);
  EXPECT_EQ(a.cpu_s, 2.75);
  EXPECT_EQ(a.peak_rss_mb, 31.0);
  EXPECT_EQ(a.effects, expected.effects);
  EXPECT_EQ(a.effect_wall_s, expected.effect_wall_s);
  const auto& b = cases[1];
  EXPECT_FALSE(b.reference);
  EXPECT_FALSE(b.tolerance);
  EXPECT_FALSE(b.pass);
  EXPECT_TRUE(std::isnan(b.metrics.at("nan_metric"))); // written as null
}

TEST(Summary, SchemaFieldsInDesignOrder) {
  const std::string text = harness::summaryToJson({"run", 1}, {fullCase()}).dump(-1);
  std::size_t at = 0;
  for (const char* key :
       {"\"porebench_version\"", "\"git_sha\"", "\"suite\"", "\"threads\"", "\"cases\"", "\"name\"",
        "\"method\"", "\"params\"", "\"metrics\"", "\"reference\"", "\"tolerance\"", "\"pass\"", "\"wall_s\"",
        "\"cpu_s\"", "\"peak_rss_mb\"", "\"effects\"", "\"effect_wall_s\""}) {
    const std::size_t next = text.find(key, at);
    ASSERT_NE(next, std::string::npos) << key << " missing or out of order in " << text;
    at = next;
  }
}

TEST(Summary, MissingFieldIsNamed) {
  harness::Json j = harness::summaryToJson({"run", 1}, {fullCase()});
  std::string text = j.dump(-1);
  const std::string drop = "\"cpu_s\":2.75,";
  ASSERT_NE(text.find(drop), std::string::npos) << text;
  text.erase(text.find(drop), drop.size());
  try {
    harness::casesFromSummary(harness::Json::parse(text));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cpu_s"), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, FailedWriteLeavesNoPartialFileAndKeepsTheOldOne) {
  const fs::path dir = fs::temp_directory_path() / ("porebench_atomic_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path target = dir / "summary.json";
  auto failing = [](const fs::path& tmp) {
    std::ofstream(tmp) << "{\"porebench_version\": \"trunc";
    throw std::runtime_error("killed mid-write");
  };
  EXPECT_THROW(harness::writeAtomically(target, failing), std::runtime_error);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(harness::temporaryPathFor(target)));

  harness::writeTextAtomically(target, "old complete content\n");
  EXPECT_THROW(harness::writeAtomically(target, failing), std::runtime_error);
  std::ifstream in(target);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "old complete content\n");
  EXPECT_FALSE(fs::exists(harness::temporaryPathFor(target)));
  // While a write is under way, the target name holds the old file only.
  harness::writeAtomically(target, [&](const fs::path& tmp) {
    std::ofstream(tmp) << "new";
    std::ifstream during(target);
    std::stringstream seen;
    seen << during.rdbuf();
    EXPECT_EQ(seen.str(), "old complete content\n");
  });
  std::ifstream after(target);
  std::stringstream now;
  now << after.rdbuf();
  EXPECT_EQ(now.str(), "new");
  fs::remove_all(dir);
}

TEST(Json, ParsesWhatItWritesAndRejectsGarbage) {
  harness::Json j = harness::Json::object();
  j["s"] = "tab\t quote\" backslash\\ é";
  j["a"] = harness::Json::numberArray({1.0, -2.5e-10, 3e300});
  j["b"] = false;
  j["n"] = harness::Json();
  const harness::Json back = harness::Json::parse(j.dump(2));
  EXPECT_EQ(back.at("s").asString(), j.at("s").asString());
  EXPECT_EQ(back.at("a").asArray()[1].asNumber(), -2.5e-10);
  EXPECT_FALSE(back.at("b").asBool());
  EXPECT_TRUE(back.at("n").isNull());
  EXPECT_THROW(harness::Json::parse("{\"a\": 1,}"), std::runtime_error);
  EXPECT_THROW(harness::Json::parse("[1, 2"), std::runtime_error);
  EXPECT_THROW(harness::Json::parse("{} x"), std::runtime_error);
}

} // namespace
