// PackingIo: CSV read/write of sphere packings, header `x,y,z,r`, one sphere per line, SI (m).
// The box and periodicity are not part of the file (the caller passes them, as
// `porebench permeability --box ... --periodic ...` does).
#pragma once

#include "dem/Packing.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace dem {

// Writes with 17 significant digits (round-trips doubles exactly). Throws std::runtime_error if
// the file cannot be written; the file is written to `path.tmp` and renamed when complete.
void writePackingCsv(const std::string& path, const Packing& packing);
void writePackingCsv(std::ostream& out, const Packing& packing);

// Reads centres and radii; box and periodic are copied from the arguments. Throws
// std::runtime_error "FILE:LINE: column N (x|y|z|r): what is wrong; allowed: ..." for a file that
// is not text (a NUL or control byte), an empty file or one without spheres, a missing or wrong
// header, a wrong column count, a non-number, a non-finite value or a non-positive radius. The
// placement (box, walls, overlaps, duplicates) is the caller's check (harness/SceneChecks).
// `lines`, if given, receives the 1-based line of each sphere, for the caller's messages.
Packing readPackingCsv(const std::string& path, const Box& box, std::array<bool, 3> periodic = {},
                       std::vector<int>* lines = nullptr);
Packing readPackingCsv(std::istream& in, const std::string& sourceName, const Box& box,
                       std::array<bool, 3> periodic = {}, std::vector<int>* lines = nullptr);

} // namespace dem
