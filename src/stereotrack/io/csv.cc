#include "stereotrack/io/csv.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "stereotrack/util/error.h"
#include "stereotrack/util/parse.h"

namespace stereotrack {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : columns_(std::move(columns)), file_(path, path) {
  std::string header;
  for (size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  file_.Write(header);
}

std::string CsvWriter::Format(double value) {
  return fmt::format("{}", value);  // the shortest text that reads back as the same double
}

void CsvWriter::Row(const std::vector<double>& values) {
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double value : values) cells.push_back(Format(value));
  Row(cells);
}

void CsvWriter::Row(const std::vector<std::string>& cells) {
  CHECK(cells.size() == columns_.size(), "{} cells for {} columns", cells.size(), columns_.size());
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    CHECK(cells[i].find_first_of(",\n") == std::string::npos, "cell '{}' has a comma", cells[i]);
    line += (i ? "," : "") + cells[i];
  }
  file_.Write(line);
}

void CsvWriter::Close() { file_.Close(); }

CsvTable CsvTable::Read(const std::string& path) {
  THROW_CHECK(std::filesystem::is_regular_file(path), "{}: no such file", path);
  std::ifstream file(path);
  THROW_CHECK(file.good(), "{}: cannot be read", path);
  CsvTable table;
  table.path_ = path;
  std::string line;
  THROW_CHECK(static_cast<bool>(std::getline(file, line)) && !line.empty(),
              "{}: empty; expected a header line such as frame,time_s,...",
              path);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  table.columns_ = Split(line, ',');
  int number = 1;
  while (std::getline(file, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells = Split(line, ',');
    THROW_CHECK(cells.size() == table.columns_.size(),
                "{}: line {} has {} cells but the header has {} columns",
                path,
                number,
                cells.size(),
                table.columns_.size());
    table.rows_.push_back(std::move(cells));
  }
  return table;
}

std::optional<int> CsvTable::Index(const std::string& column) const {
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == column) return static_cast<int>(i);
  }
  return std::nullopt;
}

int CsvTable::RequireIndex(const std::string& column) const {
  const std::optional<int> index = Index(column);
  THROW_CHECK(index.has_value(),
              "{}: no column '{}' (its columns: {})",
              path_,
              column,
              fmt::join(columns_, ","));
  return *index;
}

void CsvTable::Require(const std::vector<std::string>& columns) const {
  for (const std::string& column : columns) RequireIndex(column);
}

double CsvTable::Number(int row, const std::string& column) const {
  const std::string& cell = rows_.at(row)[RequireIndex(column)];
  return ParseDouble(cell, fmt::format("{}: row {} column '{}'", path_, row + 2, column));
}

int CsvTable::Integer(int row, const std::string& column) const {
  const double value = Number(row, column);
  THROW_CHECK(value == std::floor(value) && std::abs(value) <= std::numeric_limits<int>::max(),
              "{}: row {} column '{}': expected a whole number, got '{}'",
              path_,
              row + 2,
              column,
              Text(row, column));
  return static_cast<int>(value);
}

const std::string& CsvTable::Text(int row, const std::string& column) const {
  return rows_.at(row)[RequireIndex(column)];
}

}  // namespace stereotrack
