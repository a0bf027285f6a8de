#include "stereotrack/markerpen/ur_script.h"

#include <fmt/format.h>

namespace stereotrack {

std::string UrScript(const std::vector<Rigid3d>& poses, const UrScriptOptions& options) {
  std::string text = fmt::format("def {}():\n", options.program);
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::AngleAxisd r(poses[i].rotation);
    const Eigen::Vector3d v = r.angle() * r.axis();
    const Eigen::Vector3d x = poses[i].translation / 1000.0;
    // No blend into the last waypoint, so the robot stops exactly there.
    const double blend = i + 1 < poses.size() ? options.blend_m : 0.0;
    text += fmt::format(
        "  movel(p[{:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f}], a={}, v={}, r={})\n",
        x.x(),
        x.y(),
        x.z(),
        v.x(),
        v.y(),
        v.z(),
        options.acceleration_m_s2,
        options.speed_m_s,
        blend);
  }
  text += "end\n";
  return text;
}

}  // namespace stereotrack
