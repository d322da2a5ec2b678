// Optional background subtraction for a static camera (§5.1, last paragraph): the histogram
// search does not need it, but restricting the search (and the colour classification) to a
// roughly segmented foreground removes static colourful clutter and makes both cheaper.
//
// Model: per pixel, a running mean of the RGB value (Q8, uint16 per channel) and a running
// variance of the colour distance D = sum_c (x_c - mean_c)^2 (px^2, Q4 in a uint16, so at most
// 4095), both exponential averages with rate 2^-learningShift, in integers (bit-identical on
// every architecture). A pixel is foreground when D > threshold^2 * max(variance, minVariance).
// 8 bytes a pixel: 2.4 MiB at 640 x 480.
//
// Freeze under the glove: update() leaves the model of the pixels inside `freeze` (the tracker
// passes the located glove region, grown) as it was, so a hand that holds still is not learnt
// into the background; everywhere else the scene keeps adapting (lighting, moved objects).
//
// No allocation after create(); no exceptions.
#pragma once

#include "chromocap/image.h"
#include "chromocap/status.h"

#include <cstdint>
#include <vector>

namespace chromocap {

struct BackgroundModelConfig {
  int learningShift = 5;        // learning rate 2^-5 = 1/32 a frame (about one second at 30 fps)
  float threshold = 3.0f;       // in standard deviations of the colour distance
  int minVariance = 64;         // px^2 (of D, summed over channels): the sensor-noise floor
  int initialVariance = 256;    // px^2, the variance the first frame starts with
};

// Names the field: "BackgroundModelConfig.learningShift must be in 0..15 (got 16)".
Status validateBackgroundModelConfig(const BackgroundModelConfig& config);

class BackgroundModel {
 public:
  static Result<BackgroundModel> create(const BackgroundModelConfig& config, int width, int height);

  // The first call copies the frame into the mean; later calls learn it everywhere except in
  // `freeze` (clipped to the frame; empty: nowhere frozen). Returns 0, or kErrInvalid when the
  // frame has another size than create() was given.
  int update(const RgbImageView& frame, const ImageRegion& freeze = {});

  // Writes 1 (foreground) or 0 (background) into `mask` for the pixels of `region` (clipped to
  // the frame) and leaves the rest of `mask` as it was. Every pixel is foreground before the
  // first update(). `mask` must have the frame's size. Returns 0 or kErrInvalid.
  int foreground(const RgbImageView& frame, const ImageRegion& region, IdImageView mask) const;

  bool initialised() const { return initialised_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  BackgroundModel() = default;
  bool isForeground(const std::uint8_t* rgb, std::size_t at) const;

  BackgroundModelConfig config_;
  int width_ = 0, height_ = 0;
  bool initialised_ = false;
  std::uint64_t thresholdSquaredQ8_ = 0;   // threshold^2 in Q8
  std::vector<std::uint16_t> mean_;        // Q8, 3 a pixel
  std::vector<std::uint16_t> variance_;    // Q4 px^2
};

}  // namespace chromocap
