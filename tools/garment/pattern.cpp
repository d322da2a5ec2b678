#include "pattern.h"

#include "hue_chart.h"
#include "patch_unfold.h"

#include "chromocap/patch_layout.h"
#include "chromocap/platform/atomic_file.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace chromocap::garment {
namespace {

constexpr double kPointsPerMm = 72.0 / 25.4;
constexpr double kA4Width = 210.0, kA4Height = 297.0, kA3Width = 297.0;
constexpr double kMargin = 15.0;

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// The one code path: `draw` works in millimetres on whichever surface the path asks for.
Status render(const std::string& path, double widthMm, double heightMm,
              const std::function<void(cairo_t*)>& draw) {
  Result<PatternFormat> format = patternFormatOf(path);
  if (!format) return format.status();
  std::string bytes;
  const double w = widthMm * kPointsPerMm, h = heightMm * kPointsPerMm;
  cairo_surface_t* surface = *format == PatternFormat::kPdf
                                 ? cairo_pdf_surface_create_for_stream(appendBytes, &bytes, w, h)
                                 : cairo_svg_surface_create_for_stream(appendBytes, &bytes, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, kPointsPerMm, kPointsPerMm);
  draw(cr);
  cairo_show_page(cr);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finished = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (drawn != CAIRO_STATUS_SUCCESS || finished != CAIRO_STATUS_SUCCESS)
    return Status::error(path + ": cairo failed: " +
                         cairo_status_to_string(drawn != CAIRO_STATUS_SUCCESS ? drawn : finished));
  return platform::writeFileAtomically(path, std::span<const std::byte>(reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()));
}

void setRgb(cairo_t* cr, const RgbSample& c) {
  cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
}

void text(cairo_t* cr, double x, double y, double sizeMm, const std::string& s, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, sizeMm);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

// A solid black bar kScaleBarMm long with 10 mm ticks below it, and its label.
void scaleBar(cairo_t* cr, const ScaleBarPlacement& at) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, at.x, at.y, kScaleBarMm, at.thickness);
  cairo_fill(cr);
  cairo_set_line_width(cr, 0.3);
  for (int i = 0; i <= 10; ++i) {
    const double x = at.x + i * kScaleBarMm / 10 + (i == 0 ? 0.15 : i == 10 ? -0.15 : 0);
    cairo_move_to(cr, x, at.y + at.thickness);
    cairo_line_to(cr, x, at.y + at.thickness + (i % 5 == 0 ? 3.0 : 1.5));
  }
  cairo_stroke(cr);
  text(cr, at.x + kScaleBarMm + 4, at.y + at.thickness + 1.0, 3.5, "100 mm - print at actual size (100%)");
}

double luminance(const RgbSample& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

}  // namespace

Result<PatternFormat> patternFormatOf(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "pdf") return PatternFormat::kPdf;
  if (ext == "svg") return PatternFormat::kSvg;
  return Result<PatternFormat>::error(path + ": the pattern's format comes from its extension: .pdf or .svg");
}

Status writeChartPattern(const std::string& path, const ChartPatternOptions& o) {
  if (o.hueCount < 2 || o.hueCount > 64) return Status::error(path + ": a chart has 2..64 hues");
  if (!(o.sizeMm >= 50 && o.sizeMm <= kA4Width - 2 * 5.0))
    return Status::error(path + ": the chart's size must be 50.." + std::to_string(int(kA4Width - 10)) + " mm to fit A4");
  const int grid = static_cast<int>(std::ceil(std::sqrt(double(o.hueCount))));
  const double cell = o.sizeMm / grid;
  const double x0 = (kA4Width - o.sizeMm) / 2, y0 = 30.0;
  return render(path, kA4Width, kA4Height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, kMargin, 15, 6, "chromocap hue chart", true);
    text(cr, kMargin, 22, 3.5, std::to_string(o.hueCount) + " hues, " + std::to_string(360 / o.hueCount) +
                                   " degrees apart, HSV S = V = 1 (Wang 2011, 3.1). Photograph under your lights.");
    for (int h = 0; h < o.hueCount; ++h) {
      const RgbSample c = chartHueSrgb(h, o.hueCount);
      const double x = x0 + (h % grid) * cell, y = y0 + (h / grid) * cell;
      setRgb(cr, c);
      cairo_rectangle(cr, x, y, cell, cell);
      cairo_fill(cr);
      if (luminance(c) > 140) cairo_set_source_rgb(cr, 0, 0, 0);
      else cairo_set_source_rgb(cr, 1, 1, 1);
      text(cr, x + 1.5, y + cell - 1.5, 3.0, std::to_string(std::lround(chartHueDegrees(h, o.hueCount))));
    }
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 0.2);
    cairo_rectangle(cr, x0, y0, o.sizeMm, o.sizeMm);
    cairo_stroke(cr);
    ScaleBarPlacement bar;
    bar.y = y0 + o.sizeMm + 15;
    scaleBar(cr, bar);
  });
}

Status writeGlovePattern(const std::string& path, const HandModel& model, const Garment& garment) {
  const std::array<FlatPatch, kPatchCount> patches = unfoldPatches(model);
  // Shelf packing left to right, top to bottom, below the legend.
  constexpr double kGap = 8.0, kLabel = 8.0, kLegendTop = 28.0, kLegendRow = 14.0;
  const double legendBottom = kLegendTop + 2 * kLegendRow + 6;
  std::array<Vec2d, kPatchCount> origin;  // page position of each patch's min corner (y down)
  double x = kMargin, y = legendBottom, shelf = 0;
  for (int p = 0; p < kPatchCount; ++p) {
    const Vec2d size = patches[static_cast<std::size_t>(p)].max - patches[static_cast<std::size_t>(p)].min;
    if (x + size.x() > kA3Width - kMargin && x > kMargin) {
      x = kMargin;
      y += shelf + kLabel + kGap;
      shelf = 0;
    }
    origin[static_cast<std::size_t>(p)] = Vec2d(x, y);
    x += std::max(size.x(), 62.0) + kGap;  // room for the label
    shelf = std::max(shelf, size.y());
  }
  const double height = y + shelf + kLabel + kGap + 25;
  return render(path, kA3Width, height, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, kMargin, 15, 6, "chromocap glove pattern: " + garment.name + " (left hand, " +
                                 std::to_string(std::lround(model.handLengthMm())) + " mm)", true);
    text(cr, kMargin, 22, 3.5, "Each patch unfolded at true scale (fingers unrolled about their axis, cut along "
                               "the palm-side midline; palm patches seen from outside). Add seam allowance.");
    for (int c = 0; c < kColourCount; ++c) {
      const double lx = kMargin + (c % 5) * 54.0, ly = kLegendTop + (c / 5) * kLegendRow;
      setRgb(cr, garment.albedo[static_cast<std::size_t>(c)]);
      cairo_rectangle(cr, lx, ly, 10, 10);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      const auto& a = garment.albedo[static_cast<std::size_t>(c)];
      text(cr, lx + 12, ly + 4.5, 3.2, std::to_string(c + 1) + " " + garment.colourNames[static_cast<std::size_t>(c)]);
      text(cr, lx + 12, ly + 9, 2.6, "sRGB " + std::to_string(a[0]) + " " + std::to_string(a[1]) + " " + std::to_string(a[2]));
    }
    for (int p = 0; p < kPatchCount; ++p) {
      const FlatPatch& fp = patches[static_cast<std::size_t>(p)];
      const int colour = garment.patchColour[static_cast<std::size_t>(p)];
      // Patch coordinates have y up; the page has y down.
      auto page = [&](const Vec2d& v) {
        return Vec2d(origin[static_cast<std::size_t>(p)].x() + v.x() - fp.min.x(),
                     origin[static_cast<std::size_t>(p)].y() + fp.max.y() - v.y());
      };
      setRgb(cr, garment.albedo[static_cast<std::size_t>(colour - 1)]);
      cairo_set_line_width(cr, 0.05);  // hairline of the fill colour hides the seams between triangles
      for (const auto& tri : fp.triangles) {
        for (int k = 0; k < 3; ++k) {
          const Vec2d v = page(tri[static_cast<std::size_t>(k)]);
          if (k == 0) cairo_move_to(cr, v.x(), v.y());
          else cairo_line_to(cr, v.x(), v.y());
        }
        cairo_close_path(cr);
        cairo_fill_preserve(cr);
        cairo_stroke(cr);
      }
      cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
      cairo_set_line_width(cr, 0.25);
      for (const auto& e : fp.outline) {
        const Vec2d a = page(e[0]), b = page(e[1]);
        cairo_move_to(cr, a.x(), a.y());
        cairo_line_to(cr, b.x(), b.y());
      }
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      const double ty = origin[static_cast<std::size_t>(p)].y() + (fp.max.y() - fp.min.y()) + 4.0;
      text(cr, origin[static_cast<std::size_t>(p)].x(), ty, 2.8,
           std::to_string(p + 1) + " " + std::string(kPatchNames[static_cast<std::size_t>(p)]) + ": colour " +
               std::to_string(colour) + " " + garment.colourNames[static_cast<std::size_t>(colour - 1)]);
    }
    ScaleBarPlacement bar;
    bar.y = height - 20;
    scaleBar(cr, bar);
  });
}

}  // namespace chromocap::garment
