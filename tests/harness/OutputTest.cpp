// Output contracts: summary.json round-trips through the design.md schema, and an atomic write
// that fails leaves neither a partial file nor a temporary behind (and keeps an older file).
#include "harness/Output.hpp"

#include "harness/Json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

TEST(Json, NumbersRoundTripAndNonFiniteReadsBackAsNaN) {
  harness::Json j = harness::Json::object();
  j["s"] = "tab\t quote\" backslash\\ é";
  j["a"] = std::vector<double>{0.1 + 0.2, -2.5e-10, 3e300, 4.9e-324};
  j["nan"] = std::nan("");
  j["inf"] = -HUGE_VAL;
  const std::string text = j.dump(2);
  EXPECT_NE(text.find("\"nan\": null"), std::string::npos) << text;
  EXPECT_NE(text.find("\"inf\": null"), std::string::npos) << text;
  const harness::Json back = harness::Json::parse(text);
  EXPECT_EQ(back.at("s").get<std::string>(), j.at("s").get<std::string>());
  EXPECT_EQ(back.at("a").get<std::vector<double>>(), j.at("a").get<std::vector<double>>()); // bit for bit
  EXPECT_TRUE(std::isnan(harness::numberOrNaN(back.at("nan"))));
  EXPECT_TRUE(std::isnan(harness::numberOrNaN(back.at("inf"))));
  EXPECT_EQ(harness::numberOrNaN(back.at("a")[1]), -2.5e-10);
  EXPECT_THROW(harness::numberOrNaN(back.at("s")), harness::Json::type_error);
}

TEST(Json, MalformedFileErrorNamesTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("porebench_json_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "truncated.json";
  std::ofstream(file) << "{\"porebench_version\": \"0.1.0\", \"cases\": [1, 2";
  try {
    harness::readJsonFile(file);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("parse error"), std::string::npos) << what;
  }
  EXPECT_THROW(harness::readJsonFile(dir / "absent.json"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(Summary, MistypedFieldIsNamed) {
  harness::Json j = harness::summaryToJson({"run", 1}, {fullCase()});
  j["cases"][0]["wall_s"] = "slow";
  try {
    harness::casesFromSummary(j);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field wall_s"), std::string::npos) << e.what();
  }
}

} // namespace
