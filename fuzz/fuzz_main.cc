// A libFuzzer binary for one target of fuzz_targets.cc, chosen when it is compiled
// (STEREOTRACK_FUZZ_TARGET, set by fuzz/CMakeLists.txt).

#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const stereotrack::FuzzTarget& target =
      stereotrack::FindFuzzTarget(STEREOTRACK_FUZZ_TARGET);
  stereotrack::RunFuzzTarget(target, data, size);
  return 0;
}
