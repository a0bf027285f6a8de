#include "stereotrack/pen/stroke_files.h"

#include <fmt/format.h>

#include <algorithm>

#include "stereotrack/io/atomic_file.h"

namespace stereotrack {

void WriteStrokesSvg(const std::string& path, const std::vector<Stroke>& strokes) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Stroke& stroke : strokes) {
    for (const HandwritingSample& s : stroke) {
      x0 = std::min(x0, s.x_mm), x1 = std::max(x1, s.x_mm);
      y0 = std::min(y0, s.y_mm), y1 = std::max(y1, s.y_mm);
    }
  }
  if (x0 > x1) x0 = x1 = y0 = y1 = 0;
  const double margin = 5;
  const double width = x1 - x0 + 2 * margin, height = y1 - y0 + 2 * margin;
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.3f}mm\" height=\"{:.3f}mm\" "
      "viewBox=\"0 0 {:.3f} {:.3f}\">\n"
      "<g fill=\"none\" stroke=\"#000\" stroke-width=\"0.4\" stroke-linecap=\"round\" "
      "stroke-linejoin=\"round\">\n",
      width,
      height,
      width,
      height);
  for (const Stroke& stroke : strokes) {
    svg += "<polyline points=\"";
    for (const HandwritingSample& s : stroke) {
      // Surface y points away from the writer: up on the page.
      svg += fmt::format("{:.3f},{:.3f} ", s.x_mm - x0 + margin, y1 - s.y_mm + margin);
    }
    svg += "\"/>\n";
  }
  svg += "</g>\n</svg>\n";
  WriteTextFile(path, svg);
}

void WriteStrokesInkml(const std::string& path, const std::vector<Stroke>& strokes) {
  std::string ink =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<ink xmlns=\"http://www.w3.org/2003/InkML\">\n"
      "  <definitions>\n"
      "    <context xml:id=\"ctx0\">\n"
      "      <traceFormat>\n"
      "        <channel name=\"X\" type=\"decimal\" units=\"mm\"/>\n"
      "        <channel name=\"Y\" type=\"decimal\" units=\"mm\"/>\n"
      "        <channel name=\"T\" type=\"decimal\" units=\"s\"/>\n"
      "        <channel name=\"OA\" type=\"decimal\" units=\"deg\"/>\n"
      "        <channel name=\"OE\" type=\"decimal\" units=\"deg\"/>\n"
      "      </traceFormat>\n"
      "    </context>\n"
      "  </definitions>\n";
  for (const Stroke& stroke : strokes) {
    ink += "  <trace contextRef=\"#ctx0\">";
    for (size_t i = 0; i < stroke.size(); ++i) {
      const HandwritingSample& s = stroke[i];
      ink += fmt::format("{}{:.3f} {:.3f} {:.4f} {:.2f} {:.2f}",
                         i ? ", " : "",
                         s.x_mm,
                         s.y_mm,
                         s.time_s,
                         s.azimuth_deg,
                         s.altitude_deg);
    }
    ink += "</trace>\n";
  }
  ink += "</ink>\n";
  WriteTextFile(path, ink);
}

}  // namespace stereotrack
