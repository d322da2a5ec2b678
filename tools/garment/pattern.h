// Printable patterns at true scale (millimetres on the page, with a 100 mm scale bar): the
// §3.1 hue chart (a square grid of the chart's hues, 8 in in the thesis) and the glove's
// patches unfolded (patch_unfold.h) in their garment colours, with a colour legend. PDF and
// SVG come from one drawing code path on cairo's PDF and SVG surfaces; files are written
// atomically. Print at 100% ("actual size") and check the scale bar with a ruler.
#pragma once

#include "chromocap/config.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/status.h"

#include <string>

namespace chromocap::garment {

enum class PatternFormat { kPdf, kSvg };

// "pdf" or "svg" from a file name's extension.
Result<PatternFormat> patternFormatOf(const std::string& path);

inline constexpr double kScaleBarMm = 100.0;

struct ChartPatternOptions {
  int hueCount = 36;        // laid out on a ceil(sqrt(n)) grid
  double sizeMm = 180.0;    // side of the grid (the thesis: 8 in = 203.2 mm; 180 fits A4)
};
// A4 portrait.
Status writeChartPattern(const std::string& path, const ChartPatternOptions& options);

// A page 297 mm wide (A3 width), as tall as the patches need.
Status writeGlovePattern(const std::string& path, const HandModel& model, const Garment& garment);

// Where the scale bar is drawn (mm from the page's top-left corner), for checks.
struct ScaleBarPlacement {
  double x = 15.0, y = 0.0;  // left end, top edge
  double thickness = 2.0;
};

}  // namespace chromocap::garment
