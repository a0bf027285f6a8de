#pragma once

// A text file written a whole line at a time, each line flushed as it comes (so that a run cut
// short by a crash or a signal leaves whole lines). A write the system refuses part-way (a full
// disk, a file-size limit) cuts the file back to its last whole line and throws Error naming the
// file: what is on disk always parses, and the run learns at once that it is no longer saved.

#include <cstdint>
#include <fstream>
#include <string>

namespace stereotrack {

class LineFile {
 public:
  // Creates (or replaces) `path`; throws Error naming `what` (the flag or file it is given as)
  // if it cannot.
  LineFile(const std::string& path, const std::string& what);

  // Writes `line` and '\n'.
  void Write(const std::string& line);
  // Flushes and closes; throws Error if the data did not reach the file. After a failed write,
  // the file is already closed and this does nothing.
  void Close();

  bool is_open() const { return file_.is_open(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string what_;
  std::ofstream file_;
  /// Bytes known to be on disk: the whole lines written.
  std::uintmax_t bytes_ = 0;
  long lines_ = 0;
};

}  // namespace stereotrack
