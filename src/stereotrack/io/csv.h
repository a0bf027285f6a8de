#pragma once

// Trajectory CSV files (DESIGN.md): a header line, then one row per frame, `frame,time_s,`
// then the pipeline's columns. A simulated scene's truth.csv and a pipeline's output use the
// same column names, so `eval` can compare them directly.

#include <optional>
#include <string>
#include <vector>

#include "stereotrack/io/line_file.h"

namespace stereotrack {

// Writes rows as they come; each row is flushed whole, so a file cut short by a crash or a
// signal still parses up to its last row, and one the disk refuses is cut back to its last
// whole row (LineFile).
class CsvWriter {
 public:
  // Creates (or replaces) `path` and writes the header; throws Error if it cannot.
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  // Writes one row of numbers (the shortest text that reads back exactly); as many values as
  // columns.
  void Row(const std::vector<double>& values);
  // Writes one row of cells as given (text without commas); as many cells as columns.
  void Row(const std::vector<std::string>& cells);
  // A number as Row writes it.
  static std::string Format(double value);
  // Flushes and closes; throws Error if the data did not reach the file.
  void Close();

 private:
  std::vector<std::string> columns_;
  LineFile file_;
};

// A whole CSV file read into memory: named columns of text cells.
class CsvTable {
 public:
  // Reads `path`; throws Error for a missing file, an empty one, or a row whose number of
  // cells differs from the header (naming the line).
  static CsvTable Read(const std::string& path);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  int NumRows() const { return static_cast<int>(rows_.size()); }
  bool Has(const std::string& column) const { return Index(column).has_value(); }
  // Throws Error naming the first of `columns` (in their order) the file lacks, and the
  // columns it has; a check before reading a row's cells, whose order of reading is not theirs.
  void Require(const std::vector<std::string>& columns) const;
  // The cell as a number; throws Error naming the file, line and column if it is not one.
  double Number(int row, const std::string& column) const;
  // The cell as a whole number that fits an int (frame numbers, ids); throws Error naming the
  // file, line and column otherwise.
  int Integer(int row, const std::string& column) const;
  const std::string& Text(int row, const std::string& column) const;

 private:
  std::optional<int> Index(const std::string& column) const;
  int RequireIndex(const std::string& column) const;

  std::string path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace stereotrack
