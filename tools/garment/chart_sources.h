// Where a chart model comes from, for the commands: chart model files (measured from
// photographs, or saved simulations) or a fresh simulated measurement under one illuminant or
// all of them; several models combine by their worst case (the pairwise minimum), so a
// selection holds under every illuminant measured.
#pragma once

#include "colour_selection.h"
#include "hue_chart.h"

#include <string>
#include <vector>

namespace chromocap::garment {

struct ChartSource {
  std::vector<std::string> chartFiles;  // chart model files; empty: simulate
  std::string illuminant = "all";       // simulate under this one, or "all" of chartIlluminants()
  ChartSimulation simulation;
};

struct ChartDistances {
  DistanceMatrix matrix;
  std::string description;  // e.g. "simulated daylight + tungsten + led (worst case)"
  std::vector<ChartModel> models;
};

Result<ChartDistances> loadChartDistances(const ChartSource& source);

// §3.1's scribbles: the pixels of each photo whose label (the red channel of the same-size
// label PNG) is k in 1..hueCount are samples of hue k - 1. Errors name the file.
Result<ChartModel> fitChartFromPhotos(const std::vector<std::string>& photos,
                                      const std::vector<std::string>& labels, int hueCount);

}  // namespace chromocap::garment
