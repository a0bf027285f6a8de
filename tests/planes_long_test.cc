// stereotrack planes on Middlebury with other seeds of the plane search: the floors (each
// scene's largest plane but Shelves' wall) must meet the 2 degrees and 2 % whatever
// the seed, not only with the default one that planes_cli_test runs.

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "middlebury_planes.h"
#include "run_binary.h"
#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

TEST(PlanesLong, MiddleburyFloorsForEverySeed) {
  if (!std::filesystem::exists(kMiddlebury)) GTEST_SKIP() << "no data at " << kMiddlebury;
  TestFolder folder;
  for (const std::string scene : {"Piano", "Playtable", "PlaytableP", "Motorcycle"}) {
    const ReferencePlane floor = MiddleburyPlane(scene, 0);
    for (int seed = 1; seed <= 8; ++seed) {
      const std::string csv = folder / (scene + std::to_string(seed) + ".csv");
      const RunResult run = RunStereotrack("planes --middlebury " + kMiddlebury + scene +
                                           " --seed " + std::to_string(seed) + " --out " + csv);
      ASSERT_EQ(run.exit_code, 0) << run.err;
      const PlaneError e = Nearest(CsvTable::Read(csv), floor);
      std::cout << scene << " seed " << seed << ": floor " << e.angle_deg << " deg, "
                << 100 * e.offset_fraction << " %\n";
      EXPECT_LE(e.angle_deg, 2.0) << scene << " seed " << seed;
      EXPECT_LE(e.offset_fraction, 0.02) << scene << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace stereotrack
