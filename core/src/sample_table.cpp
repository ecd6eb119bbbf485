#include "sphflume/sample_table.hpp"

#include "sphflume/run_errors.hpp"

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sph {

std::optional<size_t> SampleTable::findColumn(const std::string& name) const {
  for (size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return c;
  return std::nullopt;
}

size_t SampleTable::columnIndex(const std::string& name) const {
  if (const auto c = findColumn(name)) return *c;
  std::string known;
  for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
  throw std::invalid_argument("no column '" + name + "' in the samples (columns: " + known + ")");
}

std::vector<double> SampleTable::column(size_t index) const {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r.at(index));
  return v;
}

SampleTable readSampleTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open samples file '" + path + "'");
  SampleTable t;
  std::string line, cell;
  // A file written with CRLF line ends (Python's csv module, a spreadsheet) reads the same.
  auto nextLine = [&]() {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!nextLine()) throw std::runtime_error("samples file '" + path + "' is empty");
  std::stringstream header(line);
  while (std::getline(header, cell, ',')) t.columns.push_back(cell);
  if (t.columns.empty() || t.columns[0] != "time") throw std::runtime_error("samples file '" + path + "' must start with a 'time' column");
  for (size_t lineNo = 2; nextLine(); ++lineNo) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str()) throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": '" + cell + "' is not a number");
      row.push_back(v);
    }
    if (row.size() != t.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": " + std::to_string(row.size()) + " values for " +
                               std::to_string(t.columns.size()) + " columns");
    t.rows.push_back(std::move(row));
  }
  return t;
}

void writeSampleTable(const SampleTable& t, const std::string& path) {
  std::ofstream csv(path);
  for (size_t c = 0; c < t.columns.size(); ++c) csv << (c ? "," : "") << t.columns[c];
  csv << "\n" << std::setprecision(9);
  for (const auto& row : t.rows) {
    for (size_t c = 0; c < row.size(); ++c) csv << (c ? "," : "") << row[c];
    csv << "\n";
  }
  if (!csv) throw OutputError("cannot write '" + path + "'");
}

}  // namespace sph
