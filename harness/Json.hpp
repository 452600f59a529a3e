// Json: porebench's JSON value is nlohmann::ordered_json (Debian nlohmann-json3-dev), used for
// summary.json, `permeability --json` and the plot specs handed to harness/plots/*.py. The ordered
// variant keeps insertion order, so files read in the order the schema lists the keys.
//
// Numbers: doubles are written in shortest round-trip form (read back bit for bit); integral doubles
// keep a ".0" ("2.0"), integers are written as integers. Non-finite numbers are written as null
// (JSON has no NaN or infinity); numberOrNaN() reads null back as NaN, so a NaN metric round-trips.
// Errors are nlohmann::json::exception (parse_error, type_error, out_of_range), all std::exception;
// readJsonFile (Output.hpp) adds the file name to a parse error.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>

namespace harness {

using Json = nlohmann::ordered_json;

// A number of a file porebench wrote: null (a non-finite number) reads as NaN; a non-number throws
// nlohmann::json::type_error.
inline double numberOrNaN(const Json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

} // namespace harness
