#include "stereotrack/io/line_file.h"

#include <filesystem>

#include "stereotrack/util/error.h"

namespace stereotrack {

LineFile::LineFile(const std::string& path, const std::string& what)
    : path_(path), what_(what), file_(path) {
  THROW_CHECK(file_.good(), "{}: cannot be written (does the folder exist?)", what_);
}

void LineFile::Write(const std::string& line) {
  THROW_CHECK(file_.is_open(), "{}: the file was closed after a failed write", what_);
  file_ << line << '\n';
  file_.flush();
  if (file_.good()) {
    bytes_ += line.size() + 1;
    ++lines_;
    return;
  }
  // The line may be on disk in part: cut it off, so that the file ends with a whole line.
  file_.close();
  std::error_code error;
  std::filesystem::resize_file(path_, bytes_, error);
  throw Error(fmt::format(
      "{}: writing failed (disk full or a file-size limit?); the file keeps "
      "its {} whole lines{}",
      what_,
      lines_,
      error ? " (cutting off the last, partly written, failed: " + error.message() + ")" : ""));
}

void LineFile::Close() {
  if (!file_.is_open()) return;
  file_.close();
  THROW_CHECK(!file_.fail(), "{}: closing failed", what_);
}

}  // namespace stereotrack
