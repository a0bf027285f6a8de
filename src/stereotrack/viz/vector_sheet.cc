#include "stereotrack/viz/vector_sheet.h"

#include <cairo-pdf.h>
#include <cairo.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "stereotrack/io/atomic_file.h"
#include "stereotrack/util/error.h"

namespace stereotrack::viz {
namespace {

constexpr double kPointsPerMm = 72 / 25.4;

std::string Grey(double level) {
  const int v = static_cast<int>(std::lround(255 * std::clamp(level, 0.0, 1.0)));
  if (v == 0) return "black";
  if (v == 255) return "white";
  return fmt::format("#{0:02x}{0:02x}{0:02x}", v);
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

void DrawShape(cairo_t* cr, const VectorSheet::Shape& shape) {
  if (shape.points.empty()) return;
  cairo_new_path(cr);
  cairo_move_to(cr, shape.points[0].x(), shape.points[0].y());
  for (size_t k = 1; k < shape.points.size(); ++k) {
    cairo_line_to(cr, shape.points[k].x(), shape.points[k].y());
  }
  if (shape.closed) cairo_close_path(cr);
  if (shape.closed && shape.fill_grey >= 0) {
    cairo_set_source_rgb(cr, shape.fill_grey, shape.fill_grey, shape.fill_grey);
    cairo_fill_preserve(cr);
  }
  if (shape.stroke_mm > 0) {
    cairo_set_source_rgb(cr, shape.stroke_grey, shape.stroke_grey, shape.stroke_grey);
    cairo_set_line_width(cr, shape.stroke_mm);
    if (shape.dash_mm > 0) {
      cairo_set_dash(cr, &shape.dash_mm, 1, 0);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void DrawText(cairo_t* cr, const VectorSheet::Text& text) {
  cairo_save(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, text.size_mm);
  cairo_translate(cr, text.at.x(), text.at.y());
  cairo_rotate(cr, text.angle_rad);
  double x = 0, y = 0;
  if (text.centred) {
    cairo_text_extents_t extents;
    cairo_text_extents(cr, text.text.c_str(), &extents);
    x = -extents.x_bearing - extents.width / 2;
    y = -extents.y_bearing - extents.height / 2;
  }
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.text.c_str());
  cairo_restore(cr);
}

}  // namespace

std::string SheetSvg(const VectorSheet& sheet, const std::string& comment) {
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.2f}mm\" height=\"{1:.2f}mm\" "
      "viewBox=\"0 0 {0:.2f} {1:.2f}\">\n",
      sheet.size_mm.x(),
      sheet.size_mm.y());
  if (!comment.empty()) svg += "<!-- " + comment + " -->\n";
  for (const VectorSheet::Shape& shape : sheet.shapes) {
    std::string points;
    for (const Eigen::Vector2d& p : shape.points)
      points += fmt::format("{:.3f},{:.3f} ", p.x(), p.y());
    std::string style = fmt::format(
        "fill=\"{}\"", shape.closed && shape.fill_grey >= 0 ? Grey(shape.fill_grey) : "none");
    if (shape.stroke_mm > 0) {
      style += fmt::format(
          " stroke=\"{}\" stroke-width=\"{:g}\"", Grey(shape.stroke_grey), shape.stroke_mm);
      if (shape.dash_mm > 0) style += fmt::format(" stroke-dasharray=\"{:g}\"", shape.dash_mm);
    }
    svg += fmt::format(
        "<{} points=\"{}\" {}/>\n", shape.closed ? "polygon" : "polyline", points, style);
  }
  for (const VectorSheet::Text& text : sheet.texts) {
    std::string place = fmt::format("x=\"{:.2f}\" y=\"{:.2f}\"", text.at.x(), text.at.y());
    if (text.angle_rad != 0) {
      place += fmt::format(" transform=\"rotate({:.3f} {:.2f} {:.2f})\"",
                           text.angle_rad * 180 / M_PI,
                           text.at.x(),
                           text.at.y());
    }
    svg += fmt::format("<text {} font-family=\"sans-serif\" font-size=\"{:g}\"{}>{}</text>\n",
                       place,
                       text.size_mm,
                       text.centred ? " text-anchor=\"middle\" dominant-baseline=\"central\"" : "",
                       Escape(text.text));
  }
  return svg + "</svg>\n";
}

void WriteSheetsPdf(const std::string& path, const std::vector<VectorSheet>& sheets) {
  THROW_CHECK(!sheets.empty(), "{}: no pages to write", path);
  const std::string temporary = TemporaryPathFor(path);
  cairo_surface_t* surface = cairo_pdf_surface_create(temporary.c_str(),
                                                      sheets[0].size_mm.x() * kPointsPerMm,
                                                      sheets[0].size_mm.y() * kPointsPerMm);
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_owner(
      surface, &cairo_surface_destroy);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    std::remove(temporary.c_str());
    ThrowError("{}: cannot be written ({}; does the folder exist?)",
               path,
               cairo_status_to_string(cairo_surface_status(surface)));
  }
  cairo_t* cr = cairo_create(surface);
  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr_owner(cr, &cairo_destroy);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  for (const VectorSheet& sheet : sheets) {
    cairo_pdf_surface_set_size(
        surface, sheet.size_mm.x() * kPointsPerMm, sheet.size_mm.y() * kPointsPerMm);
    cairo_save(cr);
    cairo_scale(cr, kPointsPerMm, kPointsPerMm);
    for (const VectorSheet::Shape& shape : sheet.shapes) DrawShape(cr, shape);
    for (const VectorSheet::Text& text : sheet.texts) DrawText(cr, text);
    cairo_restore(cr);
    cairo_show_page(cr);
  }
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    std::remove(temporary.c_str());
    ThrowError("{}: writing the PDF failed ({})", path, cairo_status_to_string(status));
  }
  CommitTemporary(temporary, path);
}

}  // namespace stereotrack::viz
