// PackingIo: CSV `x,y,z,r` packings (format in PackingIo.hpp).
#include "dem/PackingIo.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace dem {

void writePackingCsv(std::ostream& out, const Packing& packing) {
  out << "x,y,z,r\n" << std::setprecision(17);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const Vec3& c = packing.centre[i];
    out << c.x << ',' << c.y << ',' << c.z << ',' << packing.radius[i] << '\n';
  }
}

void writePackingCsv(const std::string& path, const Packing& packing) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out)
      throw std::runtime_error("cannot open '" + tmp + "' for writing");
    writePackingCsv(out, packing);
    out.flush();
    if (!out)
      throw std::runtime_error("error while writing '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos)
    return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

} // namespace

Packing readPackingCsv(std::istream& in, const std::string& sourceName, const Box& box,
                       std::array<bool, 3> periodic, std::vector<int>* lines) {
  static const char* const kColumns[4] = {"x", "y", "z", "r"};
  Packing packing;
  packing.box = box;
  packing.periodic = periodic;
  std::string line;
  int lineNo = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(sourceName + ":" + std::to_string(lineNo) + ": " + what);
  };
  if (lines)
    lines->clear();
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const auto byte = static_cast<unsigned char>(line[k]);
      if (byte < 0x20 && byte != '\t' && byte != '\r')
        fail("column " + std::to_string(k + 1) + ": byte 0x" + "0123456789abcdef"[byte >> 4] +
             "0123456789abcdef"[byte & 15] +
             ": not a text file; allowed: a CSV text file with the header x,y,z,r, SI (m)");
    }
    line = trim(line);
    if (line.empty())
      continue;
    if (!header) {
      std::string h;
      for (char ch : line)
        if (ch != ' ' && ch != '\t')
          h += ch;
      if (h != "x,y,z,r")
        fail("expected the header 'x,y,z,r' (centre x, y, z and radius r, m), found '" + line.substr(0, 80) +
             "'");
      header = true;
      continue;
    }
    std::stringstream ss(line);
    std::string field;
    double v[4];
    int n = 0;
    while (std::getline(ss, field, ',')) {
      if (n == 4)
        fail("column 5: more than 4 columns; allowed: exactly x,y,z,r");
      field = trim(field);
      std::size_t used = 0;
      try {
        v[n] = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      const std::string where = "column " + std::to_string(n + 1) + " (" + kColumns[n] + "): ";
      if (used == 0 || used != field.size())
        fail(where + "'" + field.substr(0, 40) + "' is not a number; allowed: a finite decimal number (m)");
      if (!std::isfinite(v[n]))
        fail(where + "'" + field + "' is not finite; allowed: a finite decimal number (m)");
      ++n;
    }
    if (n != 4)
      fail("column " + std::to_string(n + 1) + " (" + kColumns[std::min(n, 3)] + "): missing; found " +
           std::to_string(n) + " columns, allowed: exactly 4 (x,y,z,r)");
    if (!(v[3] > 0.0)) {
      std::ostringstream r;
      r << std::setprecision(6) << v[3];
      fail("column 4 (r): radius " + r.str() + " is not positive; allowed: r > 0 (m)");
    }
    packing.centre.push_back({v[0], v[1], v[2]});
    packing.radius.push_back(v[3]);
    if (lines)
      lines->push_back(lineNo);
  }
  if (!header)
    fail("empty file: expected the header 'x,y,z,r' and one sphere per line");
  if (packing.size() == 0)
    fail("no spheres after the header; allowed: at least one line x,y,z,r");
  return packing;
}

Packing readPackingCsv(const std::string& path, const Box& box, std::array<bool, 3> periodic,
                       std::vector<int>* lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot open packing file '" + path + "'");
  return readPackingCsv(in, path, box, periodic, lines);
}

} // namespace dem
