// Line plots as RGB images, for the regenerated thesis figures (chromocap figure ...): axes,
// grid, tick labels, a legend and one polyline with markers per series, in the 5x7 font of
// overlay.h (digits, capitals and . - : / only; other characters print as blanks).
#pragma once

#include "overlay.h"

#include "chromocap/image.h"

#include <span>
#include <string>
#include <vector>

namespace chromocap::eval {

struct PlotSeries {
  std::string name;       // legend text
  Rgb colour{0, 0, 0};
  std::vector<double> x;  // same length as y; points with a non-finite value are skipped
  std::vector<double> y;
  float lineWidth = 3.0f;  // a wider series drawn first stays visible under one that equals it
  float markerRadius = 4.5f;
};

struct PlotSpec {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  bool logX = false;  // log10 axes need positive values; non-positive points are skipped
  bool logY = false;
  // Tick positions on x; empty: the union of the series' x values (at most 12 are labelled).
  std::vector<double> xTicks;
  // y range; when yMin >= yMax it is chosen from the data (linear: from 0 to a round number
  // above the largest value; log: whole decades around the data).
  double yMin = 0.0;
  double yMax = 0.0;
  int width = 900;
  int height = 560;
};

// Draws the series over white, in order (later ones on top). Series with fewer than one drawable point are left out of the
// plot but kept in the legend.
RgbImage plotLines(const PlotSpec& spec, std::span<const PlotSeries> series);

}  // namespace chromocap::eval
