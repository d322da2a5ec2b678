#include "chart_sources.h"

#include "chart_model_text.h"

#include "chromocap/platform/png_file.h"

#include <fstream>
#include <sstream>

namespace chromocap::garment {
namespace {

Result<std::string> readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<std::string>::error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

Result<ChartDistances> loadChartDistances(const ChartSource& source) {
  ChartDistances out;
  if (!source.chartFiles.empty()) {
    for (const std::string& path : source.chartFiles) {
      Result<std::string> text = readText(path);
      if (!text) return text.status();
      Result<ChartModel> m = parseChartModel(*text, path);
      if (!m) return m.status();
      out.description += (out.description.empty() ? "" : " + ") + path;
      out.models.push_back(std::move(*m));
    }
  } else {
    for (const ChartIlluminant& light : chartIlluminants()) {
      if (source.illuminant != "all" && source.illuminant != light.name) continue;
      Result<ChartModel> m = simulateChartModel(light, source.simulation);
      if (!m) return m.status();
      out.description += (out.description.empty() ? "simulated " : " + ") + light.name;
      out.models.push_back(std::move(*m));
    }
    if (out.models.empty())
      return Result<ChartDistances>::error("--illuminant '" + source.illuminant + "': not one of all, daylight, tungsten, led");
  }
  std::vector<DistanceMatrix> matrices;
  for (const ChartModel& m : out.models) matrices.push_back(chartDistances(m));
  Result<DistanceMatrix> combined = worstCase(matrices);
  if (!combined) return Result<ChartDistances>::error(out.description + ": " + combined.message());
  out.matrix = std::move(*combined);
  if (out.models.size() > 1) out.description += " (worst case)";
  return out;
}

Result<ChartModel> fitChartFromPhotos(const std::vector<std::string>& photos,
                                      const std::vector<std::string>& labels, int hueCount) {
  if (photos.size() != labels.size())
    return Result<ChartModel>::error("each --photo needs one --labels image (got " + std::to_string(photos.size()) +
                                     " photos, " + std::to_string(labels.size()) + " label images)");
  if (hueCount < 2 || hueCount > 64) return Result<ChartModel>::error("a chart has 2..64 hues");
  std::vector<std::vector<RgbSample>> perHue(static_cast<std::size_t>(hueCount));
  for (std::size_t i = 0; i < photos.size(); ++i) {
    Result<RgbImage> photo = platform::readPng(photos[i]);
    if (!photo) return photo.status();
    Result<RgbImage> label = platform::readPng(labels[i]);
    if (!label) return label.status();
    if (photo->width() != label->width() || photo->height() != label->height())
      return Result<ChartModel>::error(labels[i] + ": " + std::to_string(label->width()) + "x" +
                                       std::to_string(label->height()) + " labels for a " +
                                       std::to_string(photo->width()) + "x" + std::to_string(photo->height()) +
                                       " photo (" + photos[i] + ")");
    int marked = 0;
    for (int y = 0; y < photo->height(); ++y)
      for (int x = 0; x < photo->width(); ++x) {
        const int k = label->view().pixel(x, y)[0];
        if (k == 0) continue;
        if (k > hueCount)
          return Result<ChartModel>::error(labels[i] + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                           ") labels hue " + std::to_string(k) + " of a " +
                                           std::to_string(hueCount) + "-hue chart");
        const std::uint8_t* p = photo->view().pixel(x, y);
        perHue[static_cast<std::size_t>(k - 1)].push_back({p[0], p[1], p[2]});
        ++marked;
      }
    if (marked == 0) return Result<ChartModel>::error(labels[i] + ": no marked patches (every label is 0)");
  }
  std::string source = "photographs";
  for (const std::string& p : photos) source += " " + p;
  return fitChartModel(perHue, source);
}

}  // namespace chromocap::garment
