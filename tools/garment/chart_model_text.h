// The chart model file (text, version 1; '#' starts a comment, blank lines ignored):
//   chromocap-chart-model 1
//   source <free text to the end of the line>      optional
//   hue <index 0..n-1> mean <r> <g> covariance <rr> <rg> <gg>
// Every index from 0 to n - 1 appears exactly once (n >= 2 hues, 360/n degrees apart); the
// covariance (normalised-RGB units) must be symmetric positive definite. Errors read
// "<source>:<line>: <what>".
#pragma once

#include "hue_chart.h"

#include <string>
#include <string_view>

namespace chromocap::garment {

Result<ChartModel> parseChartModel(std::string_view text, std::string_view sourceName);
std::string formatChartModel(const ChartModel& model);  // parse(format(m)) reproduces m

}  // namespace chromocap::garment
