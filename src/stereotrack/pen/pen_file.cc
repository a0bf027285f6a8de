#include "stereotrack/pen/pen_file.h"

#include "stereotrack/io/atomic_file.h"
#include "stereotrack/io/file_storage_reader.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

HsvBox ReadBox(const FileStorageReader& reader, const std::string& name, const HsvBox& fallback) {
  HsvBox box = fallback;
  for (int bound = 0; bound < 2; ++bound) {
    const std::string key = name + (bound == 0 ? "_hsv_min" : "_hsv_max");
    if (!reader.Has(key)) continue;
    const cv::Mat values = reader.Matrix(key, 1, 3);
    for (int c = 0; c < 3; ++c) {
      (bound == 0 ? box.min : box.max)[c] = static_cast<int>(std::lround(values.at<double>(0, c)));
    }
  }
  return box;
}

void WriteBox(cv::FileStorage& fs, const std::string& name, const HsvBox& box) {
  cv::Mat min(1, 3, CV_64F), max(1, 3, CV_64F);
  for (int c = 0; c < 3; ++c) {
    min.at<double>(0, c) = box.min[c];
    max.at<double>(0, c) = box.max[c];
  }
  fs << name + "_hsv_min" << min << name + "_hsv_max" << max;
}

}  // namespace

PenDescription ReadPenFile(const std::string& path) {
  const FileStorageReader reader(path);
  PenDescription pen;
  pen.diameter_mm = reader.Real("diameter_mm");
  pen.green_start_mm = reader.Real("green_start_mm");
  pen.green_end_mm = reader.Real("green_end_mm");
  pen.yellow_start_mm = reader.Real("yellow_start_mm");
  pen.yellow_end_mm = reader.Real("yellow_end_mm");
  if (reader.Has("tip_offset_mm")) pen.tip_offset_mm = reader.Real("tip_offset_mm");
  pen.green = ReadBox(reader, "green", pen.green);
  pen.yellow = ReadBox(reader, "yellow", pen.yellow);
  pen.Check(path);
  return pen;
}

void WritePenFile(const std::string& path, const PenDescription& pen) {
  // A file ReadPenFile would refuse is not written.
  pen.Check(path);
  AtomicFileStorage file(path);
  cv::FileStorage& fs = file.storage();
  fs << "diameter_mm" << pen.diameter_mm << "green_start_mm" << pen.green_start_mm << "green_end_mm"
     << pen.green_end_mm << "yellow_start_mm" << pen.yellow_start_mm << "yellow_end_mm"
     << pen.yellow_end_mm << "tip_offset_mm" << pen.tip_offset_mm;
  WriteBox(fs, "green", pen.green);
  WriteBox(fs, "yellow", pen.yellow);
  file.Commit();
}

}  // namespace stereotrack
