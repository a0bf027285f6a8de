#pragma once

// The desk's pose of a simulated pen scene (scene.yaml's rig_from_desk) written as the pose CSV
// `calibrate --poses` gives for a board lying there, for `pen --surface`.

#include <Eigen/Geometry>
#include <fstream>
#include <iomanip>
#include <opencv2/core.hpp>
#include <string>

namespace stereotrack {

// False if the scene has no desk pose.
inline bool WriteDeskPose(const std::string& scene_folder, const std::string& csv) {
  cv::FileStorage scene(scene_folder + "/scene.yaml", cv::FileStorage::READ);
  cv::Mat rig_from_desk;
  scene["rig_from_desk"] >> rig_from_desk;
  if (rig_from_desk.rows != 4 || rig_from_desk.cols != 4) return false;
  Eigen::Matrix3d rotation;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) rotation(r, c) = rig_from_desk.at<double>(r, c);
  }
  const Eigen::Quaterniond q(rotation);
  std::ofstream(csv) << std::setprecision(17)
                     << "frame,time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz,found\n0,0,"
                     << rig_from_desk.at<double>(0, 3) << "," << rig_from_desk.at<double>(1, 3)
                     << "," << rig_from_desk.at<double>(2, 3) << "," << q.w() << "," << q.x() << ","
                     << q.y() << "," << q.z() << ",1\n";
  return true;
}

}  // namespace stereotrack
