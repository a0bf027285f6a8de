#include "stereotrack/pen/pen_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TEST(PenFile, RoundTripsEveryKey) {
  TestFolder folder;
  PenDescription pen;
  pen.diameter_mm = 8.5;
  pen.green_start_mm = 20;
  pen.green_end_mm = 31;
  pen.yellow_start_mm = 35;
  pen.yellow_end_mm = 47.5;
  pen.tip_offset_mm = 0.7;
  pen.green = HsvBox{{40, 90, 40}, {85, 250, 255}};
  WritePenFile(folder / "pen.yaml", pen);
  const PenDescription read = ReadPenFile(folder / "pen.yaml");
  EXPECT_EQ(read.diameter_mm, 8.5);
  EXPECT_EQ(read.yellow_end_mm, 47.5);
  EXPECT_EQ(read.tip_offset_mm, 0.7);
  EXPECT_EQ(read.green.min, (std::array<int, 3>{40, 90, 40}));
  EXPECT_EQ(read.green.max, (std::array<int, 3>{85, 250, 255}));
  EXPECT_EQ(read.yellow.min, (std::array<int, 3>{20, 100, 50}));
}

TEST(PenFile, BadFilesNameTheFileAndKey) {
  TestFolder folder;
  std::ofstream(folder / "missing.yaml") << "%YAML:1.0\n---\ndiameter_mm: 10\n";
  EXPECT_THAT([&] { ReadPenFile(folder / "missing.yaml"); },
              testing::ThrowsMessage<Error>(testing::AllOf(testing::HasSubstr("missing.yaml"),
                                                           testing::HasSubstr("green_start_mm"))));
  std::ofstream(folder / "order.yaml") << "%YAML:1.0\n---\ndiameter_mm: 10\ngreen_start_mm: 30\n"
                                          "green_end_mm: 20\nyellow_start_mm: 40\n"
                                          "yellow_end_mm: 50\n";
  EXPECT_THAT([&] { ReadPenFile(folder / "order.yaml"); },
              testing::ThrowsMessage<Error>(testing::HasSubstr("green_start_mm (30)")));
  std::ofstream(folder / "box.yaml")
      << "%YAML:1.0\n---\ndiameter_mm: 10\ngreen_start_mm: 20\ngreen_end_mm: 30\n"
         "yellow_start_mm: 40\nyellow_end_mm: 50\ngreen_hsv_min: [90, 0, 0]\n"
         "green_hsv_max: [45, 255, 255]\n";
  EXPECT_THAT([&] { ReadPenFile(folder / "box.yaml"); },
              testing::ThrowsMessage<Error>(testing::HasSubstr("green_hsv_min/max channel H")));
}

}  // namespace
}  // namespace stereotrack
