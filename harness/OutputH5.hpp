// OutputH5: HDF5 (C++ API) helpers for every file porebench writes. Every dataset carries a
// `units` attribute ("1" for dimensionless numbers and counts, "text" for stored text), groups
// along a dataset path are created on demand.
#pragma once

#include "harness/Suite.hpp"

#include <H5Cpp.h>

#include <cstddef>
#include <string>
#include <vector>

namespace harness {

// Creates (or opens) every group of `path`'s parent ("/a/b/c" creates /a and /a/b) in `file`.
H5::Group parentGroup(H5::H5File& file, const std::string& path);
void writeStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value);
void writeNumberAttribute(H5::H5Object& object, const std::string& name, double value);
// Row-major `shape` (empty: 1-D of values.size()); the product must equal values.size().
void writeDoubles(H5::H5File& file, const std::string& path, const std::vector<double>& values,
                  const std::vector<std::size_t>& shape, const std::string& units);
void writeInts(H5::H5File& file, const std::string& path, const std::vector<long long>& values,
               const std::string& units);
void writeText(H5::H5File& file, const std::string& path, const std::string& text);
// All of a suite's datasets into one file (results.h5), atomically.
void writeDatasetsFile(const std::string& path, const std::vector<Dataset>& datasets,
                       const std::vector<std::pair<std::string, std::string>>& rootAttributes);

} // namespace harness
