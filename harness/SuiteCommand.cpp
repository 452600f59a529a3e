// SuiteCommand: `porebench suite NAME [--quick] [--out DIR]` — runs a registered suite and hands
// its SuiteResult to the report writer (harness/Report.hpp).
#include "harness/Commands.hpp"
#include "harness/Output.hpp"
#include "harness/Progress.hpp"
#include "harness/Report.hpp"
#include "harness/SceneReader.hpp"
#include "harness/Suite.hpp"

#include <H5Cpp.h>

#include <iostream>
#include <unistd.h>

namespace harness {

namespace fs = std::filesystem;

int suiteCommand(const SuiteCommandOptions& o) {
  const auto it = suiteRegistry().find(o.name);
  if (it == suiteRegistry().end()) {
    std::string names;
    for (const auto& [name, factory] : suiteRegistry())
      names += (names.empty() ? "" : ", ") + name;
    std::cerr << "error: no suite named \"" << o.name << "\"; allowed: " << names << "\n";
    return kExitBadInput;
  }
  const fs::path outDir = o.outDir.empty() ? fs::path("report-" + o.name) : o.outDir;
  const int threads = applyThreads(o.threads);
  try {
    fs::create_directories(outDir);
    SuiteContext context;
    context.quick = o.quick;
    context.outDir = outDir;
    context.threads = o.threads;
    SuiteProgress progress(o.name, previousCaseWall(outDir / "summary.json"), isatty(STDERR_FILENO) != 0);
    SuiteResult result;
    {
      const SuiteProgress::Scope installed(progress);
      result = it->second()->run(context);
    }
    progress.finish();
    ReportOptions report;
    report.outDir = outDir;
    report.threads = threads;
    report.quick = o.quick || o.name == "quick";
    report.commandLine = o.commandLine;
    writeReport(result, report);
    std::size_t failed = 0;
    for (const auto& c : result.cases)
      failed += c.pass && !*c.pass;
    std::cerr << "suite " << o.name << ": " << result.cases.size() << " cases, " << failed
              << " failed; report: " << (outDir / "report.html").string() << "\n";
    return o.strict && failed > 0 ? kExitCasesFailed : kExitOk;
  } catch (const SceneError& e) {
    std::cerr << "error: suite " << o.name << ": a case file is invalid: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const H5::Exception& e) {
    std::cerr << "error: HDF5: " << e.getDetailMsg() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: suite " << o.name << ": " << e.what() << "\n";
  }
  return kExitRunFailed;
}

} // namespace harness
