#pragma once
// Gauge and probe samples over time: a "time" column, then one column per gauge (water
// level, m) and per probe (pressure, Pa). Read and written as CSV.
#include <optional>
#include <string>
#include <vector>

namespace sph {

struct SampleTable {
  std::vector<std::string> columns;  // "time", then gauges, then probes, by their scene names
  std::vector<std::vector<double>> rows;

  // Index of a column, or none.
  std::optional<size_t> findColumn(const std::string& name) const;
  // Index of a column; throws std::invalid_argument naming the known columns.
  size_t columnIndex(const std::string& name) const;
  std::vector<double> column(size_t index) const;
  std::vector<double> column(const std::string& name) const { return column(columnIndex(name)); }
};

// Throws std::runtime_error naming the file and the line on unreadable or malformed CSV.
SampleTable readSampleTable(const std::string& path);
void writeSampleTable(const SampleTable& table, const std::string& path);

}  // namespace sph
