// OutputH5: see OutputH5.hpp.
#include "harness/OutputH5.hpp"

#include "harness/Output.hpp"

#include <numeric>
#include <stdexcept>

namespace harness {

H5::Group parentGroup(H5::H5File& file, const std::string& path) {
  std::size_t slash = path.find('/', 1);
  for (; slash != std::string::npos; slash = path.find('/', slash + 1)) {
    const std::string name = path.substr(0, slash);
    if (!file.nameExists(name))
      file.createGroup(name);
  }
  const std::size_t last = path.rfind('/');
  return file.openGroup(last == 0 || last == std::string::npos ? "/" : path.substr(0, last));
}

void writeStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value) {
  const H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(1, value.size()));
  H5::Attribute a = object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value.empty() ? std::string(" ") : value);
}

void writeNumberAttribute(H5::H5Object& object, const std::string& name, double value) {
  H5::Attribute a = object.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_DOUBLE, &value);
}

void writeDoubles(H5::H5File& file, const std::string& path, const std::vector<double>& values,
                  const std::vector<std::size_t>& shape, const std::string& units) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  if (dims.empty())
    dims.push_back(values.size());
  const hsize_t count = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  if (count != values.size())
    throw std::invalid_argument("HDF5 dataset " + path + ": shape does not match the number of values");
  parentGroup(file, path);
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DataSet d = file.createDataSet(path, H5::PredType::NATIVE_DOUBLE, space);
  if (!values.empty())
    d.write(values.data(), H5::PredType::NATIVE_DOUBLE);
  writeStringAttribute(d, "units", units);
}

void writeInts(H5::H5File& file, const std::string& path, const std::vector<long long>& values,
               const std::string& units) {
  parentGroup(file, path);
  const hsize_t dims[1] = {values.size()};
  H5::DataSet d = file.createDataSet(path, H5::PredType::NATIVE_LLONG, H5::DataSpace(1, dims));
  if (!values.empty())
    d.write(values.data(), H5::PredType::NATIVE_LLONG);
  writeStringAttribute(d, "units", units);
}

void writeText(H5::H5File& file, const std::string& path, const std::string& text) {
  parentGroup(file, path);
  const H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(1, text.size()));
  H5::DataSet d = file.createDataSet(path, type, H5::DataSpace(H5S_SCALAR));
  d.write(text.empty() ? std::string(" ") : text, type);
  writeStringAttribute(d, "units", "text");
}

void writeDatasetsFile(const std::string& path, const std::vector<Dataset>& datasets,
                       const std::vector<std::pair<std::string, std::string>>& rootAttributes) {
  writeAtomically(path, [&](const std::filesystem::path& tmp) {
    H5::H5File file(tmp.string(), H5F_ACC_TRUNC);
    H5::Group root = file.openGroup("/");
    for (const auto& [name, value] : rootAttributes)
      writeStringAttribute(root, name, value);
    for (const auto& d : datasets)
      writeDoubles(file, d.path, d.values, d.shape, d.units);
    file.close();
  });
}

} // namespace harness
