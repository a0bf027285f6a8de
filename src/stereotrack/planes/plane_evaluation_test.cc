#include "stereotrack/planes/plane_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "stereotrack/io/test_folder.h"

namespace stereotrack {
namespace {

TEST(PlaneEvaluation, MatchesPlanesPerFrameAndScoresTheirPoints) {
  TestFolder folder;
  // Frame 0: a floor (y = 1000 below the camera) and a wall (z = 3000); the wall hidden in 1.
  std::ofstream(folder / "truth.csv")
      << "frame,time_s,plane_id,nx,ny,nz,d_mm,area_mm2,class,found,visible_fraction\n"
         "0,0,0,0,-1,0,1000,1,floor,1,0.5\n0,0,1,0,0,-1,3000,1,wall,1,0.4\n"
         "1,0.1,0,0,-1,0,1000,1,floor,1,0.5\n1,0.1,1,0,0,-1,3000,1,wall,0,0\n";
  // The floor tilted 1 degree and 10 mm off; the wall 30 mm off; in frame 1 a spurious plane.
  const double t = std::tan(M_PI / 180);
  std::ofstream(folder / "planes.csv")
      << "frame,time_s,plane_id,nx,ny,nz,d_mm,inliers,area_mm2,class,rms_mm\n"
      << "0,0,4,0," << -1 / std::sqrt(1 + t * t) << "," << t / std::sqrt(1 + t * t)
      << ",1010,3,1,floor,1\n0,0,5,0,0,-1,3030,2,1,wall,1\n"
         "1,0.1,4,0,-1,0,1000,3,1,floor,1\n1,0.1,6,1,0,0,500,3,1,other,1\n";
  // Frame 0's points: three on the floor given to it, one floor point left out, one wall
  // point given to the floor by mistake.
  std::ofstream(folder / "points.csv") << "frame,x_mm,y_mm,z_mm,sigma_mm,plane_id,xl,yl\n"
                                          "0,0,1000,2000,5,4,0,0\n0,100,1000,2500,5,4,0,0\n"
                                          "0,-100,1000,1500,5,4,0,0\n0,0,1001,1800,5,-1,0,0\n"
                                          "0,0,0,3000,5,4,0,0\n";
  const PlaneEvaluation e = EvaluatePlanes(CsvTable::Read(folder / "truth.csv"),
                                           CsvTable::Read(folder / "planes.csv"),
                                           CsvTable::Read(folder / "points.csv"));
  EXPECT_EQ(e.truth_planes, 3);
  EXPECT_EQ(e.matched, 3);
  EXPECT_EQ(e.false_planes, 1);
  EXPECT_NEAR(e.normal_deg.max, 1.0, 1e-5);  // the CSV holds 6 digits
  EXPECT_NEAR(e.offset_mm.max, 30, 1e-9);
  EXPECT_NEAR(e.offset_percent.max, 1.0, 1e-9);
  // Floor: 4 points found on it (one the wall's), 4 truly on it, 3 both; the wall: 1 point on
  // it, none given to it.
  EXPECT_EQ(e.points_on_found, 4);
  EXPECT_EQ(e.points_on_truth, 5);
  EXPECT_EQ(e.points_right, 3);
  EXPECT_TRUE(IsPlaneEvaluation(CsvTable::Read(folder / "truth.csv"),
                                CsvTable::Read(folder / "planes.csv")));
  EXPECT_FALSE(IsPlaneEvaluation(CsvTable::Read(folder / "truth.csv"),
                                 CsvTable::Read(folder / "points.csv")));
}

}  // namespace
}  // namespace stereotrack
