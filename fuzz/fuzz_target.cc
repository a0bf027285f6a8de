#include "fuzz_target.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// A folder of this process's own for the input files, removed when the process ends.
class ScratchFolder {
 public:
  ScratchFolder()
      : path_(std::filesystem::temp_directory_path() /
              ("stereotrack-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string WriteInput(const std::string& name, const uint8_t* data, size_t size) {
  static const ScratchFolder folder;
  const std::string path = folder.File(name);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  file.close();
  CHECK(file.good(), "cannot write the fuzz input {}", path);
  return path;
}

}  // namespace

const FuzzTarget& FindFuzzTarget(const std::string& name) {
  std::string known;
  for (const FuzzTarget& target : FuzzTargets()) {
    if (target.name == name) return target;
    known += (known.empty() ? "" : ", ") + target.name;
  }
  ThrowError("no fuzz target '{}'; there are: {}", name, known);
}

void RunFuzzTarget(const FuzzTarget& target, const uint8_t* data, size_t size) {
  const std::string input = target.file_name.empty()
                                ? std::string(reinterpret_cast<const char*>(data), size)
                                : WriteInput(target.file_name, data, size);
  try {
    target.read(input);
  } catch (const Error&) {
    // The contract: bad input is an Error with a message. UsageError is one too.
  }
}

namespace internal {
void FuzzFail(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: a reader returned an invalid object: %s\n", file, line, condition);
  std::abort();
}
}  // namespace internal

}  // namespace stereotrack
