#include "stereotrack/pen/svc_file.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr double kRawUnitsPerMm = 200.0;  // 5080 lines per inch

}  // namespace

std::vector<HandwritingSample> ReadSvc(const std::string& path) {
  THROW_CHECK(std::filesystem::is_regular_file(path), "{}: no such file", path);
  std::ifstream file(path);
  std::string line;
  THROW_CHECK(static_cast<bool>(std::getline(file, line)), "{}: empty; expected an SVC file", path);
  int declared = 0;
  THROW_CHECK(static_cast<bool>(std::istringstream(line) >> declared) && declared > 0,
              "{}: line 1 should be the sample count, got '{}'",
              path,
              line);
  struct Raw {
    double x, y, time, status, azimuth, tilt, pressure;
  };
  std::vector<Raw> rows;
  int number = 1;
  while (std::getline(file, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream in(line);
    Raw r{};
    THROW_CHECK(static_cast<bool>(in >> r.x >> r.y >> r.time >> r.status >> r.azimuth >> r.tilt >>
                                  r.pressure),
                "{}: line {} should hold 7 numbers (x y time pen_status azimuth tilt pressure)",
                path,
                number);
    rows.push_back(r);
  }
  THROW_CHECK(rows.size() >= 2, "{}: fewer than 2 samples", path);
  if (static_cast<int>(rows.size()) != declared) {
    spdlog::warn("{}: the header says {} samples but the file has {}; using the rows",
                 path,
                 declared,
                 rows.size());
  }
  // Raw device units have x in the thousands and time in milliseconds since some epoch.
  const double max_x = std::max_element(rows.begin(), rows.end(), [](const Raw& a, const Raw& b) {
                         return a.x < b.x;
                       })->x;
  const bool raw = max_x > 1000.0;
  const double mm = raw ? 1.0 / kRawUnitsPerMm : 1.0;
  const double seconds = raw ? 1e-3 : 1.0;
  std::vector<HandwritingSample> samples;
  for (const Raw& r : rows) {
    HandwritingSample s;
    s.time_s = (r.time - rows.front().time) * seconds;
    s.x_mm = r.x * mm;
    s.y_mm = r.y * mm;
    s.pen_down = r.status != 0;
    s.azimuth_deg = r.azimuth / 10.0;
    s.altitude_deg = r.tilt / 10.0;
    s.pressure = r.pressure;
    samples.push_back(s);
  }
  for (size_t i = 1; i < samples.size(); ++i) {
    THROW_CHECK(samples[i].time_s >= samples[i - 1].time_s,
                "{}: time goes backwards at sample {}",
                path,
                i + 1);
  }
  return samples;
}

}  // namespace stereotrack
