#include "stereotrack/io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "stereotrack/util/error.h"

namespace stereotrack {

std::string TemporaryPathFor(const std::string& path) {
  return path + ".tmp" + std::filesystem::path(path).extension().string();
}

void CommitTemporary(const std::string& temporary, const std::string& path) {
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    ThrowError("{}: cannot be written: {}", path, error.message());
  }
}

void WriteTextFile(const std::string& path, const std::string& text) {
  const std::string temporary = TemporaryPathFor(path);
  {
    std::ofstream file(temporary, std::ios::binary);
    THROW_CHECK(file.good(), "{}: cannot be written (does the folder exist?)", path);
    file << text;
    THROW_CHECK(file.good(), "{}: writing failed", path);
  }
  CommitTemporary(temporary, path);
}

void WriteImageFile(const std::string& path, const cv::Mat& image) {
  const std::string temporary = TemporaryPathFor(path);
  bool written = false;
  try {
    written = cv::imwrite(temporary, image);
  } catch (const cv::Exception& e) {
    ThrowError("{}: cannot be written: {}", path, e.err);
  }
  THROW_CHECK(written, "{}: cannot be written (does the folder exist?)", path);
  CommitTemporary(temporary, path);
}

AtomicFileStorage::AtomicFileStorage(const std::string& path)
    : path_(path), temporary_(TemporaryPathFor(path)) {
  try {
    storage_.open(temporary_, cv::FileStorage::WRITE);
  } catch (const cv::Exception& e) {
    ThrowError("{}: cannot be written: {}", path, e.err);
  }
  THROW_CHECK(storage_.isOpened(), "{}: cannot be written (does the folder exist?)", path);
}

void AtomicFileStorage::Commit() {
  storage_.release();
  CommitTemporary(temporary_, path_);
}

}  // namespace stereotrack
