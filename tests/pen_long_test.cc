// `make test-long`: the pen pipeline on whole tablet recordings (BDALab's, in ../shared/data),
// rendered in full, against the issue's figures. signal.svc opens with a nearly straight stroke
// and a long hover, the case that once tilted the fitted writing surface by 18 degrees.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_binary.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

void ExpectIssueFigures(const std::string& recording, int frames) {
  const std::string svc =
      std::string(STEREOTRACK_DATA_DIR) + "/bdalab_handwriting_svc/" + recording;
  if (!fs::exists(svc)) GTEST_SKIP() << "no data at " << svc;
  const std::string folder =
      (fs::temp_directory_path() / ("stereotrack_penlong_" + std::to_string(::getpid()))).string();
  fs::remove_all(folder);
  RunResult r = RunStereotrack("simulate pen --trajectory " + svc + " --frames " +
                               std::to_string(frames) + " --out " + folder);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunStereotrack("pen --input " + folder + " --out " + folder + "/trace.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunStereotrack("eval --truth " + folder + "/truth.csv --estimate " + folder +
                     "/trace.csv --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json score = nlohmann::json::parse(r.out);
  EXPECT_GE(score["detection_rate"].get<double>(), 0.99);
  EXPECT_EQ(score["false_detections"], 0);
  EXPECT_LE(score["position_mm"]["rms"].get<double>(), 0.3);
  EXPECT_LE(score["position_mm"]["p95"].get<double>(), 0.6);
  EXPECT_LE(score["angles"]["altitude_deg"]["rms"].get<double>(), 1.0);
  EXPECT_LE(score["angles"]["azimuth_deg"]["rms"].get<double>(), 1.0);
  EXPECT_GE(score["events"]["pen_down"]["f1"].get<double>(), 0.98);
  fs::remove_all(folder);
}

TEST(PenLong, SignalRecordingFirst120Frames) { ExpectIssueFigures("signal.svc", 120); }

TEST(PenLong, JackRecordingWhole) {
  ExpectIssueFigures("jack_18-07-2014_M_0006_Doe_12-10-2020.svc", 272);
}

}  // namespace
}  // namespace stereotrack
