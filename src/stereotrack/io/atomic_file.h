#pragma once

// Output files are written to a temporary beside the target and renamed over it at the end,
// so an existing file is never left half written and a failed write loses nothing.

#include <opencv2/core.hpp>
#include <string>

namespace stereotrack {

// A temporary path beside `path` with the same extension (so OpenCV picks the same format).
std::string TemporaryPathFor(const std::string& path);
// Renames `temporary` to `path`; throws Error naming `path` if that fails.
void CommitTemporary(const std::string& temporary, const std::string& path);
// Writes `text` to `path` through a temporary.
void WriteTextFile(const std::string& path, const std::string& text);
// Encodes `image` by the extension of `path` (PNG, JPEG, ...) and writes it through a
// temporary.
void WriteImageFile(const std::string& path, const cv::Mat& image);

// An OpenCV FileStorage opened for writing on a temporary beside `path`; Commit() closes it
// and renames it over `path`. Without Commit() the target is left as it was.
class AtomicFileStorage {
 public:
  // Throws Error naming `path` if it cannot be opened.
  explicit AtomicFileStorage(const std::string& path);
  AtomicFileStorage(const AtomicFileStorage&) = delete;
  AtomicFileStorage& operator=(const AtomicFileStorage&) = delete;

  cv::FileStorage& storage() { return storage_; }
  void Commit();

 private:
  std::string path_;
  std::string temporary_;
  cv::FileStorage storage_;
};

}  // namespace stereotrack
