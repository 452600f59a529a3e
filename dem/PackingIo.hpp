// PackingIo: CSV read/write of sphere packings, header `x,y,z,r`, one sphere per line, SI (m).
// The box and periodicity are not part of the file (the caller passes them, as
// `porebench permeability --box ... --periodic ...` does).
#pragma once

#include "dem/Packing.hpp"

#include <iosfwd>
#include <string>

namespace dem {

// Writes with 17 significant digits (round-trips doubles exactly). Throws std::runtime_error if
// the file cannot be written; the file is written to `path.tmp` and renamed when complete.
void writePackingCsv(const std::string& path, const Packing& packing);
void writePackingCsv(std::ostream& out, const Packing& packing);

// Reads centres and radii; box and periodic are copied from the arguments. Throws
// std::runtime_error naming the file and line for a missing/bad header, a wrong column count, a
// non-number, or a non-positive radius.
Packing readPackingCsv(const std::string& path, const Box& box, std::array<bool, 3> periodic = {});
Packing readPackingCsv(std::istream& in, const std::string& sourceName, const Box& box,
                       std::array<bool, 3> periodic = {});

} // namespace dem
