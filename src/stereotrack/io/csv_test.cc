#include "stereotrack/io/csv.h"

#include <gtest/gtest.h>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TEST(Csv, WritesAndReadsBack) {
  TestFolder folder;
  CsvWriter writer(folder / "t.csv", {"frame", "time_s", "x_mm"});
  writer.Row({0, 0.0, 1.25});
  writer.Row({1, 1.0 / 30, -3e-7});
  writer.Close();
  const CsvTable table = CsvTable::Read(folder / "t.csv");
  ASSERT_EQ(table.NumRows(), 2);
  EXPECT_EQ(table.columns(), (std::vector<std::string>{"frame", "time_s", "x_mm"}));
  EXPECT_DOUBLE_EQ(table.Number(1, "time_s"), 1.0 / 30);
  EXPECT_NEAR(table.Number(1, "x_mm"), -3e-7, 1e-16);
  EXPECT_THROW(table.Number(0, "y_mm"), Error);
}

TEST(Csv, BadFilesNameTheLine) {
  TestFolder folder;
  std::ofstream(folder / "bad.csv") << "frame,x_mm\n0,1\n1,2,3\n";
  try {
    CsvTable::Read(folder / "bad.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::ofstream(folder / "text.csv") << "frame,x_mm\n0,abc\n";
  EXPECT_THROW(CsvTable::Read(folder / "text.csv").Number(0, "x_mm"), Error);
  EXPECT_THROW(CsvTable::Read(folder / "none.csv"), Error);
}

// Frame numbers and ids: whole numbers that fit an int, or an Error naming the cell (a cast of
// 4e58 to int, what eval did before, is undefined behaviour).
TEST(Csv, IntegersAreWholeNumbersThatFitAnInt) {
  TestFolder folder;
  std::ofstream(folder / "t.csv") << "frame,id\n12,-3\n7.0,4e58\n1.5,nan\n";
  const CsvTable table = CsvTable::Read(folder / "t.csv");
  EXPECT_EQ(table.Integer(0, "frame"), 12);
  EXPECT_EQ(table.Integer(0, "id"), -3);
  EXPECT_EQ(table.Integer(1, "frame"), 7);
  for (const auto& [row, column] :
       std::vector<std::pair<int, std::string>>{{1, "id"}, {2, "frame"}, {2, "id"}}) {
    try {
      table.Integer(row, column);
      FAIL() << row << " " << column;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("column '" + column + "': expected a"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace stereotrack
