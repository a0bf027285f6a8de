#pragma once

// Reads OpenCV FileStorage files (YAML, XML or JSON) with errors that name the file, the key and
// what was expected. Also reads plain YAML that lacks OpenCV's "%YAML:1.0" header (ROS
// camera_info), which cv::FileStorage on its own rejects. YAML and JSON go through libyaml
// first, XML through expat (yaml_to_file_storage.h, well_formed_xml.h): cv::FileStorage's own
// parsers are not safe on malformed files.

#include <opencv2/core.hpp>
#include <string>

#include "stereotrack/core/camera.h"

namespace stereotrack {

class FileStorageReader {
 public:
  // Opens `path`; throws Error if it is missing, unreadable or not valid YAML, XML or JSON.
  explicit FileStorageReader(const std::string& path);

  const std::string& path() const { return path_; }
  bool Has(const std::string& key) const;
  cv::FileNode Node(const std::string& key) const { return storage_[key]; }

  // A matrix of exactly rows x cols (CV_64F), stored as !!opencv-matrix, as a ROS-style
  // mapping {rows, cols, data} or as a flat sequence. Throws Error naming the key if it is
  // missing, of another shape, or has non-finite values.
  cv::Mat Matrix(const std::string& key, int rows, int cols) const;
  // A vector of any length (a 1xN or Nx1 matrix or a sequence), as 1xN CV_64F.
  cv::Mat Vector(const std::string& key) const;
  int Int(const std::string& key) const;
  double Real(const std::string& key) const;
  std::string String(const std::string& key) const;

 private:
  cv::Mat AnyMatrix(const std::string& key, const std::string& expected) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;

  std::string path_;
  cv::FileStorage storage_;
};

// A camera from a 3x3 camera-matrix key and a distortion-vector key of `reader`, for an image of
// `size`; throws Error naming the file and both keys if they do not make a camera.
Camera ReadCameraKeys(const FileStorageReader& reader,
                      const std::string& matrix_key,
                      const std::string& distortion_key,
                      cv::Size size);

}  // namespace stereotrack
