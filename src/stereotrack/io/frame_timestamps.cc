#include "stereotrack/io/frame_timestamps.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "stereotrack/io/csv.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/natural_sort.h"

namespace stereotrack {

FrameTimestamps ReadFrameTimestamps(const std::string& path) {
  const CsvTable table = CsvTable::Read(path);
  for (const char* column : {"frame", "time_s"}) {
    THROW_CHECK(table.Has(column),
                "{}: no column '{}'; a timestamps file has the columns frame,time_s",
                path,
                column);
  }
  FrameTimestamps timestamps;
  timestamps.path = path;
  std::map<long long, double> rows;
  for (int r = 0; r < table.NumRows(); ++r) {
    const double frame = table.Number(r, "frame");
    const double time_s = table.Number(r, "time_s");
    // Line r + 2: the header is line 1.
    THROW_CHECK(frame >= 0 && frame == std::floor(frame) && std::isfinite(time_s),
                "{} line {}: expected a frame number (a whole number >= 0) and a finite time, "
                "got {} and {}",
                path,
                r + 2,
                table.Text(r, "frame"),
                table.Text(r, "time_s"));
    THROW_CHECK(rows.emplace(static_cast<long long>(frame), time_s).second,
                "{} line {}: frame {} is given twice",
                path,
                r + 2,
                static_cast<long long>(frame));
  }
  std::optional<double> last;
  for (const auto& [frame, time_s] : rows) {
    if (last && time_s <= *last) {
      timestamps.dropped.emplace(frame,
                                 fmt::format("{}: frame {} at {:.6f} s {} {:.6f} s before it",
                                             path,
                                             frame,
                                             time_s,
                                             time_s == *last ? "repeats" : "goes back from",
                                             *last));
      continue;
    }
    timestamps.time_s.emplace(frame, time_s);
    last = time_s;
  }
  return timestamps;
}

std::optional<double> FrameTimestamps::TimeOf(long long frame, std::string* why) const {
  const auto found = time_s.find(frame);
  if (found != time_s.end()) return found->second;
  const auto reason = dropped.find(frame);
  *why = reason != dropped.end() ? reason->second
                                 : fmt::format("{}: no row for frame {}", path, frame);
  return std::nullopt;
}

std::optional<FrameTimestamps> TimestampsBeside(const std::vector<std::string>& files) {
  if (files.empty()) return std::nullopt;
  const std::filesystem::path csv =
      std::filesystem::path(files.front()).parent_path() / "timestamps.csv";
  if (!std::filesystem::exists(csv)) return std::nullopt;
  return ReadFrameTimestamps(csv.string());
}

std::vector<long long> FrameNumbers(const std::vector<std::string>& files) {
  std::vector<long long> numbers;
  std::set<long long> seen;
  for (const std::string& file : files) {
    const std::optional<long long> number = NumberInFileName(file);
    if (!number || !seen.insert(*number).second) break;
    numbers.push_back(*number);
  }
  if (numbers.size() == files.size()) return numbers;
  numbers.clear();
  for (size_t i = 0; i < files.size(); ++i) numbers.push_back(static_cast<long long>(i));
  return numbers;
}

}  // namespace stereotrack
