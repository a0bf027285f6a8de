#include "stereotrack/io/middlebury_calib.h"

#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

std::string Trim(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

// Numbers of `text`, with '[', ']' and ';' read as spaces; nothing if any word is not one.
std::optional<std::vector<double>> Numbers(std::string text) {
  for (char& c : text) {
    if (c == '[' || c == ']' || c == ';') c = ' ';
  }
  std::istringstream words(text);
  std::vector<double> numbers;
  std::string word;
  while (words >> word) {
    try {
      size_t used = 0;
      numbers.push_back(std::stod(word, &used));
      if (used != word.size()) return std::nullopt;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return numbers;
}

}  // namespace

StereoRig MiddleburyCalib::Rig() const {
  const Camera left(width, height, {f, f, cx0, cy, 0, 0, 0, 0, 0, 0, 0, 0});
  const Camera right(width, height, {f, f, cx1, cy, 0, 0, 0, 0, 0, 0, 0, 0});
  return StereoRig(
      left, right, Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(baseline_mm, 0, 0)));
}

MiddleburyCalib ReadMiddleburyCalib(const std::string& path) {
  std::ifstream file(path);
  THROW_CHECK(file.is_open(), "{}: cannot be read (expected Middlebury's calib.txt)", path);
  std::map<std::string, std::string> values;
  std::string line;
  while (std::getline(file, line)) {
    const size_t equals = line.find('=');
    if (Trim(line).empty()) continue;
    THROW_CHECK(equals != std::string::npos, "{}: line '{}' is not KEY=VALUE", path, Trim(line));
    values[Trim(line.substr(0, equals))] = line.substr(equals + 1);
  }
  auto numbers = [&](const std::string& key, size_t count) {
    const auto it = values.find(key);
    THROW_CHECK(
        it != values.end(),
        "{}: no '{}' (a Middlebury calib.txt has cam0, cam1, doffs, baseline, width, height)",
        path,
        key);
    const std::optional<std::vector<double>> parsed = Numbers(it->second);
    THROW_CHECK(parsed && parsed->size() == count,
                "{}: '{}' is '{}'; expected {} number{}",
                path,
                key,
                Trim(it->second),
                count,
                count == 1 ? "" : "s");
    return *parsed;
  };
  MiddleburyCalib calib;
  const std::vector<double> cam0 = numbers("cam0", 9);
  const std::vector<double> cam1 = numbers("cam1", 9);
  calib.f = cam0[0];
  calib.cx0 = cam0[2];
  calib.cy = cam0[5];
  calib.cx1 = cam1[2];
  THROW_CHECK(cam0[0] > 0 && cam0[4] == cam0[0] && cam1[0] == cam0[0] && cam1[5] == cam0[5],
              "{}: cam0 and cam1 must share one focal length and cy (a rectified pair)",
              path);
  calib.doffs = numbers("doffs", 1)[0];
  calib.baseline_mm = numbers("baseline", 1)[0];
  THROW_CHECK(calib.baseline_mm > 0, "{}: baseline {} mm; expected > 0", path, calib.baseline_mm);
  calib.width = static_cast<int>(numbers("width", 1)[0]);
  calib.height = static_cast<int>(numbers("height", 1)[0]);
  THROW_CHECK(calib.width > 0 && calib.height > 0, "{}: width and height must be positive", path);
  if (values.count("ndisp")) calib.ndisp = static_cast<int>(numbers("ndisp", 1)[0]);
  if (values.count("vmin")) calib.vmin = numbers("vmin", 1)[0];
  if (values.count("vmax")) calib.vmax = numbers("vmax", 1)[0];
  return calib;
}

}  // namespace stereotrack
