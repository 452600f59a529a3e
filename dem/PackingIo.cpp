// PackingIo: CSV `x,y,z,r` packings (format in PackingIo.hpp).
#include "dem/PackingIo.hpp"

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
                       std::array<bool, 3> periodic) {
  Packing packing;
  packing.box = box;
  packing.periodic = periodic;
  std::string line;
  std::size_t lineNo = 0;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(sourceName + ":" + std::to_string(lineNo) + ": " + what);
  };
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    line = trim(line);
    if (line.empty())
      continue;
    if (!header) {
      std::string h;
      for (char ch : line)
        if (ch != ' ' && ch != '\t')
          h += ch;
      if (h != "x,y,z,r")
        fail("expected the header 'x,y,z,r', found '" + line + "'");
      header = true;
      continue;
    }
    std::stringstream ss(line);
    std::string field;
    double v[4];
    int n = 0;
    while (std::getline(ss, field, ',')) {
      if (n == 4)
        fail("expected 4 columns x,y,z,r, found more");
      field = trim(field);
      std::size_t used = 0;
      try {
        v[n] = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != field.size())
        fail("column " + std::to_string(n + 1) + " is not a number: '" + field + "'");
      ++n;
    }
    if (n != 4)
      fail("expected 4 columns x,y,z,r, found " + std::to_string(n));
    if (!(v[3] > 0.0))
      fail("radius must be positive, found " + std::to_string(v[3]));
    packing.centre.push_back({v[0], v[1], v[2]});
    packing.radius.push_back(v[3]);
  }
  if (!header)
    fail("empty file: expected the header 'x,y,z,r'");
  return packing;
}

Packing readPackingCsv(const std::string& path, const Box& box, std::array<bool, 3> periodic) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open packing file '" + path + "'");
  return readPackingCsv(in, path, box, periodic);
}

} // namespace dem
