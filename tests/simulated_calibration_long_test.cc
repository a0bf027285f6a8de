// Long evaluation (ctest label `long`, `make test-long`): the simulated calibration recovers
// the rig within the tolerances for several seeds, not just the one the default suite
// uses, so the figures are not luck.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_binary.h"
#include "stereotrack/sim/default_rig.h"

namespace stereotrack {
namespace {

namespace fs = std::filesystem;

TEST(SimulatedCalibrationLong, RecoversTheRigForEverySeed) {
  const StereoRig truth = sim::DefaultStereoRig();
  for (int seed = 11; seed <= 15; ++seed) {
    SCOPED_TRACE(seed);
    const std::string out =
        (fs::temp_directory_path() /
         ("stereotrack_long_" + std::to_string(::getpid()) + "_" + std::to_string(seed)))
            .string();
    ASSERT_EQ(RunStereotrack("simulate calibration --frames 30 --seed " + std::to_string(seed) +
                             " --out " + out)
                  .exit_code,
              0);
    const RunResult r =
        RunStereotrack("calibrate --left " + out + "/left --right " + out + "/right --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json s = nlohmann::json::parse(r.out);
    for (const auto& [side, camera] : {std::pair{"left", truth.left()}, {"right", truth.right()}}) {
      const nlohmann::json& c = s[side];
      EXPECT_NEAR(c["fx"].get<double>(), camera.fx(), 0.002 * camera.fx()) << side;
      EXPECT_NEAR(c["fy"].get<double>(), camera.fy(), 0.002 * camera.fy()) << side;
      EXPECT_NEAR(c["cx"].get<double>(), camera.cx(), 1.0) << side;
      EXPECT_NEAR(c["cy"].get<double>(), camera.cy(), 1.0) << side;
      EXPECT_NEAR(c["distortion"][0].get<double>(), camera.params()[4], 0.01) << side;
      std::printf("seed %d %s: fx %+.4f %%, cx %+.3f px, cy %+.3f px, k1 %+.5f\n",
                  seed,
                  side,
                  100 * (c["fx"].get<double>() / camera.fx() - 1),
                  c["cx"].get<double>() - camera.cx(),
                  c["cy"].get<double>() - camera.cy(),
                  c["distortion"][0].get<double>() - camera.params()[4]);
    }
    EXPECT_NEAR(s["baseline_mm"].get<double>(), truth.BaselineMm(), 0.005 * truth.BaselineMm());
    std::printf("seed %d: baseline %+.4f %%\n",
                seed,
                100 * (s["baseline_mm"].get<double>() / truth.BaselineMm() - 1));
    fs::remove_all(out);
  }
}

}  // namespace
}  // namespace stereotrack
