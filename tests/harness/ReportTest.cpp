// Report writer: all four files land; report.html is self-contained (PNG embedded as base64,
// inline CSS, no external resource); a missing plot interpreter degrades to a note, not a crash.
#include "harness/Report.hpp"

#include "harness/Plot.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

harness::PlotSpec spec() {
  harness::PlotSpec p;
  p.name = "test-plot";
  p.title = "a test plot";
  p.xLabel = "x (m)";
  p.yLabel = "y (s)";
  p.logY = true;
  p.series = {{"one", {1, 2, 3}, {1, 10, 100}, {}, "linepoints"},
              {"two", {1, 2, 3}, {2, 20, 200}, {}, "scatter"}};
  p.lines = {{50.0, false, "limit"}};
  p.caption = "caption of the test plot";
  return p;
}

TEST(Report, WritesSelfContainedHtml) {
  const fs::path dir = fs::temp_directory_path() / ("porebench_report_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  harness::SuiteResult r;
  r.suite = "unit";
  harness::CaseResult c;
  c.name = "case | with pipe";
  c.method = "dem";
  c.metrics["measured"] = 0.5;
  c.reference = harness::ReferenceValue{0.5, "closed form"};
  c.tolerance = 0.01;
  c.pass = false;
  r.cases.push_back(c);
  r.datasets.push_back({"/unit/x", {1, 2, 3, 4, 5, 6}, {2, 3}, "m"});
  r.markdown = "### Section\n\nSome **bold** and `code`.\n\n| a | b |\n|---|---|\n| 1 | 2 |\n";
  const harness::Plot plot = harness::makePlot(spec(), dir);
  ASSERT_FALSE(plot.png.empty()) << "plot not drawn: " << plot.caption;
  r.plots.push_back(plot);
  harness::writeReport(r, {dir, 2, true, "porebench suite unit"});

  for (const char* f : {"summary.json", "results.h5", "report.md", "report.html", "test-plot.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("<style>"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos); // PNG signature
  EXPECT_EQ(html.find("test-plot.png\""), std::string::npos) << "image referenced by file, not embedded";
  // No external resource of any kind.
  EXPECT_FALSE(std::regex_search(html, std::regex(R"((src|href)\s*=\s*"(?!data:))")));
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\">FAIL</td>"), std::string::npos);
  EXPECT_NE(html.find("case | with pipe"), std::string::npos);
  EXPECT_NE(html.find("<strong>bold</strong>"), std::string::npos);
  const std::string md = slurp(dir / "report.md");
  EXPECT_NE(md.find("0 pass"), std::string::npos);
  EXPECT_NE(md.find("1 fail"), std::string::npos);
  EXPECT_NE(md.find("2 threads"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, MissingPythonGivesAClearNoteNotACrash) {
  const fs::path dir = fs::temp_directory_path() / ("porebench_nopython_" + std::to_string(getpid()));
  fs::create_directories(dir);
  setenv("POREBENCH_PYTHON", "/nonexistent/python3", 1);
  const harness::Plot plot = harness::makePlot(spec(), dir);
  unsetenv("POREBENCH_PYTHON");
  EXPECT_TRUE(plot.png.empty());
  EXPECT_NE(plot.caption.find("/nonexistent/python3 is missing"), std::string::npos) << plot.caption;
  EXPECT_TRUE(fs::exists(dir / "plot-data" / "test-plot.json")); // the data is kept for a later redraw
  harness::SuiteResult r;
  r.suite = "unit";
  r.plots.push_back(plot);
  harness::writeReport(r, {dir, 1, false, ""});
  EXPECT_NE(slurp(dir / "report.html").find("was not drawn"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, Base64) {
  EXPECT_EQ(harness::base64Encode(""), "");
  EXPECT_EQ(harness::base64Encode("f"), "Zg==");
  EXPECT_EQ(harness::base64Encode("fo"), "Zm8=");
  EXPECT_EQ(harness::base64Encode("foo"), "Zm9v");
  EXPECT_EQ(harness::base64Encode("foobar"), "Zm9vYmFy");
}

} // namespace
