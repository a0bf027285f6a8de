// Replays every kept fuzz input (fuzz/corpus/<target>/: seeds and what libFuzzer found worth
// keeping; fuzz/crashes/<target>/: every input that ever crashed a reader) through its target,
// in the program's own build: `make test` holds each fixed crash fixed.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "fuzz_target.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = STEREOTRACK_FUZZ_DIR;

std::vector<fs::path> FilesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Contents(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

std::vector<std::string> TargetNames() {
  std::vector<std::string> names;
  for (const FuzzTarget& target : FuzzTargets()) names.push_back(target.name);
  return names;
}

class FuzzRegression : public testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, EveryKeptInputReadsOrFailsWithAnError) {
  const FuzzTarget& target = FindFuzzTarget(GetParam());
  const std::vector<fs::path> seeds = FilesIn(kFuzzDir / "corpus" / target.name);
  // A handful of seeds from real and simulated files at least, for libFuzzer to start from.
  EXPECT_GE(seeds.size(), 3u) << "fuzz/corpus/" << target.name;
  std::vector<fs::path> inputs = seeds;
  for (const fs::path& crash : FilesIn(kFuzzDir / "crashes" / target.name)) inputs.push_back(crash);
  for (const fs::path& input : inputs) {
    const std::string bytes = Contents(input);
    try {
      RunFuzzTarget(target, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << input << ": not stereotrack::Error: " << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Targets,
                         FuzzRegression,
                         testing::ValuesIn(TargetNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// fuzz/CMakeLists.txt makes a libFuzzer binary for each folder of fuzz/corpus: one per target.
TEST(FuzzTargets, EachHasItsCorpusFolderAndNoFolderLacksATarget) {
  std::set<std::string> folders;
  for (const auto& entry : fs::directory_iterator(kFuzzDir / "corpus")) {
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  }
  const std::vector<std::string> names = TargetNames();
  EXPECT_EQ(folders, std::set<std::string>(names.begin(), names.end()));
}

TEST(FuzzTargets, AnUnknownNameIsAnErrorNamingTheKnownOnes) {
  try {
    FindFuzzTarget("nothing");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("calibration"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stereotrack
