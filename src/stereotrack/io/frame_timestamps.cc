#include "stereotrack/io/frame_timestamps.h"

#include <fmt/format.h>

#include <algorithm>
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
    // The bound keeps the frame number a long long (found by fuzz/: 4e58 was cast).
    THROW_CHECK(frame >= 0 && frame < 1e15 && frame == std::floor(frame) && std::isfinite(time_s),
                "{} line {}: expected a frame number (a whole number from 0 to 10^15) and a "
                "finite time, "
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

std::map<long long, double> SteadyTimes(const std::map<long long, double>& stamps) {
  std::map<long long, double> steady = stamps;
  if (stamps.size() < 8) return steady;
  std::vector<std::pair<long long, double>> rows(stamps.begin(), stamps.end());
  std::vector<double> steps;
  for (size_t i = 1; i < rows.size(); ++i) {
    steps.push_back((rows[i].second - rows[i - 1].second) / (rows[i].first - rows[i - 1].first));
  }
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double period = steps[steps.size() / 2];
  if (!(period > 0)) return steady;
  size_t start = 0;
  for (size_t end = 1; end <= rows.size(); ++end) {
    const bool stall =
        end < rows.size() && rows[end].second - rows[end - 1].second >
                                 1.5 * period * (rows[end].first - rows[end - 1].first);
    if (end < rows.size() && !stall) continue;
    const size_t n = end - start;
    if (n >= 8) {
      double mean_frame = 0, mean_time = 0;
      for (size_t i = start; i < end; ++i) mean_frame += rows[i].first, mean_time += rows[i].second;
      mean_frame /= n, mean_time /= n;
      double sxy = 0, sxx = 0;
      for (size_t i = start; i < end; ++i) {
        sxy += (rows[i].first - mean_frame) * (rows[i].second - mean_time);
        sxx += (rows[i].first - mean_frame) * (rows[i].first - mean_frame);
      }
      const double slope = sxy / sxx;
      double scatter = 0;
      for (size_t i = start; i < end; ++i) {
        const double fitted = mean_time + slope * (rows[i].first - mean_frame);
        scatter += (rows[i].second - fitted) * (rows[i].second - fitted);
      }
      if (std::sqrt(scatter / n) <= 0.25 * period) {
        for (size_t i = start; i < end; ++i) {
          steady[rows[i].first] = mean_time + slope * (rows[i].first - mean_frame);
        }
      }
    }
    start = end;
  }
  return steady;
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
