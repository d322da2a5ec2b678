#include "chart_model_text.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace chromocap::garment {
namespace {

std::string at(std::string_view source, int line) {
  return std::string(source) + ":" + std::to_string(line) + ": ";
}

}  // namespace

Result<ChartModel> parseChartModel(std::string_view text, std::string_view sourceName) {
  std::istringstream in{std::string(text)};
  std::string line;
  int number = 0;
  bool sawMagic = false;
  ChartModel model;
  std::map<int, ChromaGaussian> hues;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) continue;
    if (!sawMagic) {
      int version = 0;
      if (keyword != "chromocap-chart-model" || !(words >> version))
        return Result<ChartModel>::error(at(sourceName, number) + "expected 'chromocap-chart-model 1'");
      if (version != 1)
        return Result<ChartModel>::error(at(sourceName, number) + "unsupported version " + std::to_string(version));
      sawMagic = true;
      continue;
    }
    if (keyword == "source") {
      std::getline(words >> std::ws, model.source);
      continue;
    }
    if (keyword != "hue")
      return Result<ChartModel>::error(at(sourceName, number) + "unknown statement '" + keyword + "'");
    int index = -1;
    std::string meanWord, covWord;
    double r, g, rr, rg, gg;
    if (!(words >> index >> meanWord >> r >> g >> covWord >> rr >> rg >> gg) || meanWord != "mean" ||
        covWord != "covariance")
      return Result<ChartModel>::error(at(sourceName, number) +
                                       "expected 'hue <index> mean <r> <g> covariance <rr> <rg> <gg>'");
    std::string extra;
    if (words >> extra) return Result<ChartModel>::error(at(sourceName, number) + "unexpected '" + extra + "'");
    if (index < 0 || index >= 64)
      return Result<ChartModel>::error(at(sourceName, number) + "hue index " + std::to_string(index) + " outside 0..63");
    if (hues.count(index))
      return Result<ChartModel>::error(at(sourceName, number) + "hue " + std::to_string(index) + " defined twice");
    ChromaGaussian c;
    c.mean = Eigen::Vector2d(r, g);
    c.covariance << rr, rg, rg, gg;
    const bool finite = std::isfinite(r) && std::isfinite(g) && std::isfinite(rr) && std::isfinite(rg) && std::isfinite(gg);
    if (!finite || !(rr > 0) || !(rr * gg - rg * rg > 0))
      return Result<ChartModel>::error(at(sourceName, number) + "hue " + std::to_string(index) +
                                       ": covariance is not positive definite");
    hues[index] = c;
  }
  if (!sawMagic) return Result<ChartModel>::error(std::string(sourceName) + ": empty (no 'chromocap-chart-model 1' line)");
  if (hues.size() < 2) return Result<ChartModel>::error(std::string(sourceName) + ": needs at least two hues");
  for (int i = 0; i < static_cast<int>(hues.size()); ++i)
    if (!hues.count(i))
      return Result<ChartModel>::error(std::string(sourceName) + ": hue " + std::to_string(i) + " missing (" +
                                       std::to_string(hues.size()) + " hues must be 0.." +
                                       std::to_string(hues.size() - 1) + ")");
  for (auto& [i, h] : hues) model.hues.push_back(h);
  return model;
}

std::string formatChartModel(const ChartModel& model) {
  std::string out = "chromocap-chart-model 1\n";
  if (!model.source.empty()) out += "source " + model.source + "\n";
  char buf[256];
  for (std::size_t i = 0; i < model.hues.size(); ++i) {
    const ChromaGaussian& h = model.hues[i];
    std::snprintf(buf, sizeof buf, "hue %zu mean %.17g %.17g covariance %.17g %.17g %.17g\n", i, h.mean.x(),
                  h.mean.y(), h.covariance(0, 0), h.covariance(0, 1), h.covariance(1, 1));
    out += buf;
  }
  return out;
}

}  // namespace chromocap::garment
