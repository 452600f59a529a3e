// Output: the file contracts every command shares (design.md "Output files").
// - Atomic writes: every file is written under a temporary name in the same folder and renamed
//   when complete, so a killed run never leaves a truncated file that looks whole.
// - summary.json: the design.md schema, built from harness::CaseResult rows; round-trips.
// - Build provenance (version; git sha of the commit built, regenerated at every build by
//   cmake/GitSha.cmake, "-dirty" for uncommitted changes to tracked files) and process figures
//   (wall, CPU, peak RSS) for the summary rows.
#pragma once

#include "dem/Stopwatch.hpp"
#include "harness/Json.hpp"
#include "harness/Suite.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace harness {

// Calls `write(tmp)` with a temporary path next to `path`, then renames tmp to `path`. If write
// throws, the temporary is removed and the exception propagates: `path` is untouched.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tmp)>& write);
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);
// Parses a JSON file; throws std::runtime_error naming the file (and, from nlohmann, the line and
// column) when it cannot be read or is not valid JSON.
Json readJsonFile(const std::filesystem::path& file);
// The temporary name writeAtomically uses for `path` (tests check it is gone): ".NAME.tmp-PID".
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);
// Removes the temporaries in `dir` left by processes that no longer run (a killed run's
// ".NAME.tmp-PID", whose NAME was then never written); returns how many. Commands call it on their
// output folder before writing.
std::size_t removeStaleTemporaries(const std::filesystem::path& dir);

std::string porebenchVersion();
std::string gitSha();
// Folder of harness sources in the build's source tree (plots/ scripts are found relative to it).
std::filesystem::path sourceDir();

using dem::processCpuSeconds;
using dem::Stopwatch; // dem/Stopwatch.hpp: the one timer
double peakRssMb();   // peak resident set of this process so far, MiB
// A case's cost: wall_s and cpu_s from `clock`, peak_rss_mb of this process so far.
void recordCost(CaseResult& c, const Stopwatch& clock);

struct SummaryHeader {
  std::string suite; // suite name, or "run" / "permeability"
  int threads = 1;
  std::string version = porebenchVersion();
  std::string gitSha = harness::gitSha();
  // Non-empty: the run stopped early (e.g. SIGINT) and this says where; written as "partial".
  std::string partial;
};

Json caseToJson(const CaseResult& c);
CaseResult caseFromJson(const Json& j); // throws std::runtime_error naming the case and the field
Json summaryToJson(const SummaryHeader& header, const std::vector<CaseResult>& cases);
// Reads a summary back; throws std::runtime_error naming the first missing or mistyped field.
std::vector<CaseResult> casesFromSummary(const Json& summary, SummaryHeader* header = nullptr);
void writeSummary(const std::filesystem::path& file, const SummaryHeader& header,
                  const std::vector<CaseResult>& cases);

} // namespace harness
