#include "stereotrack/pen/svc_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

const std::string kData = std::string(STEREOTRACK_DATA_DIR) + "/bdalab_handwriting_svc/";

TEST(Svc, ReadsBothUnitConventionsOfTheRealRecordings) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP() << "no data at " << kData;
  // Raw units: x 4034..34585 / 200 mm, 125 Hz; the header says 606 but there are 607 rows.
  const std::vector<HandwritingSample> jack =
      ReadSvc(kData + "jack_18-07-2014_M_0006_Doe_12-10-2020.svc");
  ASSERT_EQ(jack.size(), 607u);
  EXPECT_NEAR(jack[0].x_mm, 4034 / 200.0, 1e-12);
  EXPECT_NEAR(jack[1].time_s, 0.008, 1e-9);
  EXPECT_NEAR(jack[0].altitude_deg, 72.0, 1e-12);
  EXPECT_NEAR(jack[0].azimuth_deg, 119.0, 1e-12);
  // Converted units: mm and seconds.
  const std::vector<HandwritingSample> signal = ReadSvc(kData + "signal.svc");
  ASSERT_EQ(signal.size(), 1378u);
  EXPECT_NEAR(signal[0].x_mm, 52.81, 1e-12);
  EXPECT_NEAR(signal.back().time_s, 11.73, 0.01);
  int down = 0;
  for (const HandwritingSample& s : signal) down += s.pen_down;
  EXPECT_NEAR(down / 1378.0, 0.59, 0.01);
}

TEST(Svc, MalformedRowsNameTheLine) {
  TestFolder folder;
  std::ofstream(folder / "bad.svc") << "2\n1 2 0 1 0 900 0\n1 2 x 1 0 900 0\n";
  try {
    ReadSvc(folder / "bad.svc");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadSvc(folder / "missing.svc"), Error);
}

}  // namespace
}  // namespace stereotrack
