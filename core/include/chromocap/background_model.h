// Optional background subtraction for a static camera (§5.1, last paragraph): the histogram
// search does not need it, but restricting the search (and the colour classification) to a
// roughly segmented foreground removes static colourful clutter and makes both cheaper.
//
// Model: per pixel, a running mean of the RGB value (Q8, uint16 per channel) and a running
// variance of the colour distance D = sum_c (x_c - mean_c)^2 (px^2, Q4 in a uint16, so at most
// 4095), both exponential averages with rate 2^-learningShift, in integers (bit-identical on
// every architecture). A pixel is foreground when D > threshold^2 * max(variance, minVariance).
// 9 bytes a pixel: 2.6 MiB at 640 x 480.
//
// Freeze under the glove: update() leaves the model of the pixels inside `freeze` (the tracker
// passes the located glove region, grown) as it was, so a hand that holds still is not learnt
// into the background; everywhere else the scene keeps adapting (lighting, moved objects).
//
// Seen without the hand: each pixel is unknown until it has been learnt in learnUpdates
// updates in a row that agreed with its mean (not foreground); an unknown pixel is foreground.
// A pixel that disagrees while still being learnt starts again from its new value, so what
// moves (a hand the tracker's freeze missed) is never learnt, and a pixel under the freeze
// from the first frame on (the hand in the first frame) stays unknown, i.e. foreground, until
// it has been seen without the hand. learnUpdates 1: a pixel is known after its first update.
//
// Subsampled updates: update() may learn only every rowStride-th row from firstRow, so a
// caller can spread the cost over frames (the tracker rotates firstRow; each pixel then learns
// every rowStride-th frame, which lengthens the time constant by that factor).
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
  int learnUpdates = 1;         // agreeing updates in a row before a pixel can be background (1..255)
};

// Names the field: "BackgroundModelConfig.learningShift must be in 0..15 (got 16)".
Status validateBackgroundModelConfig(const BackgroundModelConfig& config);

class BackgroundModel {
 public:
  static Result<BackgroundModel> create(const BackgroundModelConfig& config, int width, int height);

  // Learns the frame in the rows firstRow, firstRow + rowStride, ... everywhere except in
  // `freeze` (clipped to the frame; empty: nowhere frozen). A pixel's first update copies it
  // into the mean. Returns 0, or kErrInvalid when the frame has another size than create() was
  // given or rowStride < 1.
  int update(const RgbImageView& frame, const ImageRegion& freeze = {}, int firstRow = 0, int rowStride = 1);

  // Writes 1 (foreground) or 0 (background) into `mask` for the pixels of `region` (clipped to
  // the frame) and leaves the rest of `mask` as it was. A pixel not yet known (above) is
  // foreground. `mask` must have the frame's size. Returns 0 or kErrInvalid.
  int foreground(const RgbImageView& frame, const ImageRegion& region, IdImageView mask) const;

  // Back to nothing learnt (every pixel unknown). Allocation-free.
  void forget();

  // Some pixel has been updated since create() or forget().
  bool initialised() const { return initialised_; }
  // The pixel has been learnt (learnUpdates agreeing updates in a row).
  bool known(int x, int y) const {
    return age_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] >=
           config_.learnUpdates;
  }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  BackgroundModel() = default;
  bool isForeground(const std::uint8_t* rgb, std::size_t at) const;
  void learn(const std::uint8_t* rgb, std::size_t at);

  BackgroundModelConfig config_;
  int width_ = 0, height_ = 0;
  bool initialised_ = false;
  std::uint64_t thresholdSquaredQ8_ = 0;   // threshold^2 in Q8
  std::vector<std::uint16_t> mean_;        // Q8, 3 a pixel
  std::vector<std::uint16_t> variance_;    // Q4 px^2
  std::vector<std::uint8_t> age_;          // agreeing updates in a row, saturated at learnUpdates; 0: unseen
};

}  // namespace chromocap
