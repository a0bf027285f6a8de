#pragma once

// Fuzz targets (README "Reliability"): one per file format and per string grammar that
// stereotrack reads from its users. Each hands the raw input to the same function the program
// calls and holds it to its contract: the function returns a valid object or throws
// stereotrack::Error. Anything else is a finding: another exception (InternalError, cv::Exception,
// std::bad_alloc, ...) escapes, an invalid object trips a FUZZ_EXPECT (which aborts), and the
// sanitizers report memory errors, leaks and undefined behaviour.
//
// The same table runs under libFuzzer (fuzz_main.cc, a binary per target, `make fuzz`) and in
// the regression test (fuzz_regression_test.cc), which replays every kept input in `make test`.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace stereotrack {

struct FuzzTarget {
  /// The target's name: its binary is fuzz_<name>, its inputs fuzz/corpus/<name>/.
  std::string name;
  /// The file the input is written to for a reader that takes a path (its name matters to
  /// some readers: calib.txt, timestamps.csv); empty for a string grammar, which gets the input
  /// as text.
  std::string file_name;
  /// What the program reads this way, for the README's table.
  std::string what;
  /// Reads the path (or the text) as the program does and checks what it returned.
  std::function<void(const std::string& path_or_text)> read;
};

// Every target.
const std::vector<FuzzTarget>& FuzzTargets();
// The target of that name; throws Error naming the known ones otherwise.
const FuzzTarget& FindFuzzTarget(const std::string& name);

// Runs `target` on one input. Returns when the reader returned a valid object or threw
// stereotrack::Error; everything else propagates (or aborts), for libFuzzer to report.
void RunFuzzTarget(const FuzzTarget& target, const uint8_t* data, size_t size);

// Aborts, printing the condition, unless it holds: a reader returned an object that breaks
// its own contract.
#define FUZZ_EXPECT(condition)        \
  ((condition) ? static_cast<void>(0) \
               : ::stereotrack::internal::FuzzFail(#condition, __FILE__, __LINE__))

namespace internal {
[[noreturn]] void FuzzFail(const char* condition, const char* file, int line);
}  // namespace internal

}  // namespace stereotrack
