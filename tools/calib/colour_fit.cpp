#include "colour_fit.h"

#include "chromocap/colour_classifier.h"
#include "chromocap/white_balance.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace chromocap::calib {

Status addLabelledPixels(const RgbImageView& photo, ConstIdImageView labels, const std::string& labelName,
                         std::vector<std::vector<RgbSample>>& samples) {
  samples.resize(kColourCount);
  if (labels.width != photo.width || labels.height != photo.height) {
    return Status::error(labelName + ": labels are " + std::to_string(labels.width) + "x" +
                         std::to_string(labels.height) + " but the photograph is " + std::to_string(photo.width) +
                         "x" + std::to_string(photo.height));
  }
  for (int y = 0; y < labels.height; ++y) {
    for (int x = 0; x < labels.width; ++x) {
      const std::uint8_t id = labels.at(x, y);
      if (id == kBackground) continue;
      if (id > kColourCount) {
        return Status::error(labelName + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") has label " +
                             std::to_string(id) + " (0 = unlabelled, 1.." + std::to_string(kColourCount) + " = colours)");
      }
      const std::uint8_t* p = photo.pixel(x, y);
      samples[id - 1u].push_back({p[0], p[1], p[2]});
    }
  }
  return Status::ok();
}

Result<ColourModel> fitFromSamples(std::span<const std::vector<RgbSample>> samples) {
  std::string missing;
  for (std::size_t c = 0; c < samples.size(); ++c) {
    if (static_cast<int>(samples[c].size()) < kMinColourSamples) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(c + 1) + " (" + std::to_string(samples[c].size()) + " px)";
    }
  }
  if (!missing.empty()) {
    return Result<ColourModel>::error("colours: too few pixels (< " + std::to_string(kMinColourSamples) +
                                      ") for colour id " + missing);
  }
  return fitColourModel(samples);
}

namespace {

// The seeds: pixels within assignRadius of the image peak matched to each colour.
std::vector<std::vector<RgbSample>> seedSamples(const RgbImageView& photo, const ImageRegion& box,
                                                const std::vector<ChromaPeak>& peaks, const PeakAlignment& alignment,
                                                const BoxFitOptions& o, const Mat3f& w) {
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  const float r2 = o.assignRadius * o.assignRadius;
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const std::uint8_t* p = photo.pixel(x, y);
      if (p[0] + p[1] + p[2] < o.minSum) continue;
      const Vec2f c = chromaOf((w * Vec3f(p[0], p[1], p[2])).cwiseMax(0.0f));
      for (int k = 0; k < kColourCount; ++k) {
        const int i = alignment.peakOfColour[static_cast<std::size_t>(k)];
        if (i >= 0 && (peaks[static_cast<std::size_t>(i)].chroma - c).squaredNorm() < r2) {
          samples[static_cast<std::size_t>(k)].push_back({p[0], p[1], p[2]});
          break;
        }
      }
    }
  }
  return samples;
}

// Labels the box with the model (§5.3.1) and collects each colour's pixels.
std::vector<std::vector<RgbSample>> classifyBox(const RgbImageView& photo, const ImageRegion& box,
                                                const ColourModel& model, float threshold, Image<std::uint8_t>& labels) {
  ColourClassifier classifier(model);
  classifier.setThreshold(threshold);
  labels = Image<std::uint8_t>(photo.width, photo.height, kBackground);
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const std::uint8_t* p = photo.pixel(x, y);
      const std::uint8_t id = classifier.classifyPixel(p[0], p[1], p[2]);
      labels.at(x, y) = id;
      if (id != kBackground) samples[id - 1u].push_back({p[0], p[1], p[2]});
    }
  }
  return samples;
}

}  // namespace

Result<BoxFit> fitFromBox(const RgbImageView& photo, const ImageRegion& boxIn, std::span<const Vec3f> nominal,
                          const BoxFitOptions& o) {
  const ImageRegion box = boxIn.clippedTo(photo.width, photo.height);
  if (box.empty()) return Result<BoxFit>::error("colours: the box lies outside the image");
  if (nominal.size() != kColourCount) return Result<BoxFit>::error("colours: need the ten nominal colours");
  BoxFit fit;
  std::vector<Vec2f> modelPeaks;
  for (const Vec3f& n : nominal) modelPeaks.push_back(chromaOf(n));
  std::vector<std::vector<RgbSample>> samples;
  Mat3f w = Mat3f::Identity();
  for (int round = 0; round < o.balanceRounds; ++round) {
    const ChromaHistogram histogram(photo, box, o.minSum, 1.0f, w);
    fit.peaks = histogram.peaks();
    std::vector<Vec2f> imagePeaks;
    for (const ChromaPeak& p : fit.peaks) imagePeaks.push_back(p.chroma);
    AlignmentOptions alignmentOptions = o.alignment;
    if (round == 0) alignmentOptions.inlierRadius = o.firstInlierRadius;
    Result<PeakAlignment> alignment = alignPeaks(imagePeaks, modelPeaks, alignmentOptions);
    if (!alignment) return Result<BoxFit>::error(alignment.message() + ": is the open hand inside the box?");
    fit.alignment = *alignment;
    samples = seedSamples(photo, box, fit.peaks, fit.alignment, o, w);
    if (round + 1 == o.balanceRounds) break;
    // The matched colours give this light's W (§5.2); the next round aligns white-balanced peaks.
    std::vector<Vec3f> observed, target;
    std::vector<float> weights;
    for (int k = 0; k < kColourCount; ++k) {
      const std::vector<RgbSample>& px = samples[static_cast<std::size_t>(k)];
      if (static_cast<int>(px.size()) < kMinColourSamples) continue;
      Vec3f mean = Vec3f::Zero();
      for (const RgbSample& p : px) mean += Vec3f(p[0], p[1], p[2]);
      observed.push_back(mean / static_cast<float>(px.size()));
      target.push_back(nominal[static_cast<std::size_t>(k)]);
      weights.push_back(1.0f);
    }
    if (!solveWhiteBalance(observed, target, weights, w)) break;
  }
  fit.whiteBalance = w;
  Result<ColourModel> model = fitFromSamples(samples);
  if (!model) {
    return Result<BoxFit>::error(model.message() + " after aligning " + std::to_string(fit.alignment.matched) +
                                 " of 10 chrominance peaks: is the whole open hand inside the box?");
  }
  for (int pass = 0; pass < o.refinements; ++pass) {
    std::vector<std::vector<RgbSample>> labelled = classifyBox(photo, box, *model, o.threshold, fit.labels);
    Result<ColourModel> refined = fitFromSamples(labelled);
    if (!refined) break;  // keep the last model that had every colour
    model = refined;
    samples = std::move(labelled);
  }
  fit.model = *model;
  classifyBox(photo, box, fit.model, o.threshold, fit.labels);
  for (int c = 0; c < kColourCount; ++c) fit.samples[static_cast<std::size_t>(c)] = static_cast<int>(samples[static_cast<std::size_t>(c)].size());
  return fit;
}

Separation colourSeparation(const ColourModel& model) {
  Separation s;
  for (int i = 0; i < kColourCount; ++i) {
    s.sigma[static_cast<std::size_t>(i)] = std::numeric_limits<float>::max();
    for (int j = 0; j < kColourCount; ++j) {
      if (j == i) continue;
      const ColourGaussian& a = model.colours[static_cast<std::size_t>(i)];
      const ColourGaussian& b = model.colours[static_cast<std::size_t>(j)];
      const Eigen::Matrix3d pooled = (0.5 * (a.covariance + b.covariance)).cast<double>();
      const Eigen::Vector3d d = (a.mean - b.mean).cast<double>();
      const float sigma = static_cast<float>(std::sqrt(d.dot(pooled.ldlt().solve(d))));
      if (sigma < s.sigma[static_cast<std::size_t>(i)]) {
        s.sigma[static_cast<std::size_t>(i)] = sigma;
        s.nearest[static_cast<std::size_t>(i)] = j + 1;
      }
    }
  }
  return s;
}

Result<Mat3f> whiteBalanceFromGreyPatch(const RgbImageView& photo, const ImageRegion& patchIn) {
  const ImageRegion patch = patchIn.clippedTo(photo.width, photo.height);
  if (patch.width() < 2 || patch.height() < 2) return Result<Mat3f>::error("--white-patch: the patch lies outside the image");
  Vec3f sum = Vec3f::Zero();
  int n = 0;
  for (int y = patch.y0; y < patch.y1; ++y) {
    for (int x = patch.x0; x < patch.x1; ++x) {
      const std::uint8_t* p = photo.pixel(x, y);
      if (p[0] >= 250 || p[1] >= 250 || p[2] >= 250) continue;  // clipped: its colour is lost
      sum += Vec3f(p[0], p[1], p[2]);
      ++n;
    }
  }
  if (n < patch.width() * patch.height() / 2) return Result<Mat3f>::error("--white-patch: more than half the patch is overexposed");
  const Vec3f mean = sum / static_cast<float>(n);
  if (mean.minCoeff() < 20.0f) return Result<Mat3f>::error("--white-patch: the patch is too dark or not grey (a channel mean below 20)");
  const float grey = mean.mean();
  Mat3f w = Mat3f::Zero();
  for (int c = 0; c < 3; ++c) w(c, c) = grey / mean[c];
  return w;
}

Result<Mat3f> whiteBalanceFromColours(const ColourModel& observed, std::span<const int> counts, const ColourModel& reference) {
  std::array<Vec3f, kColourCount> p, mu;
  std::array<float, kColourCount> weights{};
  for (std::size_t k = 0; k < static_cast<std::size_t>(kColourCount); ++k) {
    p[k] = observed.colours[k].mean;
    mu[k] = reference.colours[k].mean;
    weights[k] = k < counts.size() ? static_cast<float>(counts[k]) : 1.0f;
  }
  Mat3f w = Mat3f::Identity();
  if (!solveWhiteBalance(p, mu, weights, w)) {
    return Result<Mat3f>::error("white balance: the matched colours do not span RGB");
  }
  return w;
}

RgbImage classifiedOverlay(const RgbImageView& photo, ConstIdImageView ids, std::span<const Vec3f> display,
                           const ImageRegion& box) {
  RgbImage out(photo.width, photo.height);
  for (int y = 0; y < photo.height; ++y) {
    for (int x = 0; x < photo.width; ++x) {
      const std::uint8_t* p = photo.pixel(x, y);
      std::uint8_t* o = out.pixel(x, y);
      const std::uint8_t id = ids.at(x, y);
      if (id != kBackground && id <= display.size()) {
        for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>(std::clamp(display[id - 1u][c], 0.0f, 255.0f));
      } else {
        const auto grey = static_cast<std::uint8_t>((p[0] + p[1] + p[2]) / 6 + 20);
        o[0] = o[1] = o[2] = grey;
      }
      const bool edge = !box.empty() && (((x == box.x0 || x == box.x1 - 1) && y >= box.y0 && y < box.y1) ||
                                         ((y == box.y0 || y == box.y1 - 1) && x >= box.x0 && x < box.x1));
      if (edge) {
        o[0] = 255;
        o[1] = 255;
        o[2] = 255;
      }
    }
  }
  return out;
}

}  // namespace chromocap::calib
