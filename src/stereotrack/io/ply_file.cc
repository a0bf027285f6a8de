#include "stereotrack/io/ply_file.h"

#include <fmt/format.h>

#include "stereotrack/io/atomic_file.h"

namespace stereotrack {

void WritePly(const std::string& path, const std::vector<PlyPoint>& points) {
  std::string text = fmt::format(
      "ply\nformat ascii 1.0\ncomment stereotrack points, mm\nelement vertex {}\n"
      "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nproperty int label\nend_header\n",
      points.size());
  for (const PlyPoint& p : points) {
    text += fmt::format("{:.3f} {:.3f} {:.3f} {} {} {} {}\n",
                        p.x.x(),
                        p.x.y(),
                        p.x.z(),
                        p.rgb[0],
                        p.rgb[1],
                        p.rgb[2],
                        p.label);
  }
  WriteTextFile(path, text);
}

}  // namespace stereotrack
