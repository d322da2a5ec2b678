// Locating the glove before colour classification: histogram-based search for the most
// colourful region of the frame (§5.1, Figures 5-2 and 5-3).
//
// The glove is distinctive in being colourful. Each pixel's chrominance (r, g, b) / (r + g + b)
// is a point (r', g') of the unit triangle, binned into a 10 x 10 grid (the thesis' 100 bins;
// only the 64 bins with r' + g' <= 1 can hold pixels, so only those are stored). For a square
// window of side s centred at (x, y), h(x, y, s) is the normalised histogram of its pixels and
// its uniformity is
//
//     u(h) = sum_i min(h_i, T),  T = peakCap (0.1 in the thesis),
//
// near T for a single-colour (peaky) region and near 1 for a uniform one. Windows are placed
// every cellSize (6) pixels over a discrete set of scales (six), and the result is the §5.1
// weighted average over all of them,
//
//     (x', y', s') = sum w (x, y, s) / sum w,  w = exp(-((u - u_max) / sigma_u)^2),
//
// rather than the arg-max window, which the thesis found unreliable. One departure: the sum runs
// only over the windows centred near the weight's mode (the 4 x 4-cell block whose
// neighbourhood, about the smallest window wide, holds the most weight), because with two
// colourful objects (the glove and a Rubik's cube) the frame-wide average lands between them.
//
// sigma_u. The thesis' text is garbled here ("u_sigma = e u_max"); we read it as
// sigma_u = epsilon * u_max with a small epsilon (sigmaFraction): the width of the weight is a
// fixed fraction of the best uniformity, so the average takes the windows within a few percent
// of the best whatever the lighting does to the absolute level of u. Reading "e" as Euler's
// number (sigma_u = 2.72 u_max) makes no sense: every window would get a weight near 1 and the
// average would be the frame centre.
//
// Dark and blown-out pixels. Below minIntensitySum (r + g + b) the 8-bit quantisation and sensor
// noise dominate the ratio (a pixel (3, 1, 2) +- 2 lands anywhere in the triangle), so noise
// in shadows would look like a uniform, i.e. colourful, histogram; pixels with every channel at
// or above clipLevel have lost their colour to clipping. Both are counted as non-colourful: they
// are in the window's pixel count N but in no bin, so they lower u like any grey background.
// Pixels outside a given foreground mask are treated the same way.
//
// Implementation. Windows are unions of cells (cellSize x cellSize pixel blocks of a grid fixed
// to the frame origin, partial cells at the right and bottom edges dropped); every sampleStride-th
// pixel of a cell in x and y is read. A table over RGB quantised to 5 bits per channel
// (32 KiB) gives each pixel's bin. An integral histogram over the cells of the search region
// (uint16 counts, 64 bins a cell corner; modular arithmetic is exact because no window holds
// 65536 samples, which create() checks) gives any window's histogram in 4 x 64 reads. For
// 640 x 480 at cell 6 that is 107 x 81 corners x 64 bins x 2 bytes = 1.06 MiB.
// u is evaluated as sum_i min(c_i, round(T N)) / N in integers and the weights come from a
// compile-time table in Q16, so the result is bit-identical on x86, aarch64 and armhf.
//
// No allocation after create(); no exceptions.
#pragma once

#include "chromocap/image.h"
#include "chromocap/status.h"

#include <cstdint>
#include <span>
#include <vector>

namespace chromocap {

inline constexpr int kChromaBinsPerAxis = 10;  // §5.1: 100 bins
inline constexpr int kChromaBins = 64;         // stored: the bins (i, j) with i + j <= 10

struct HistogramLocatorConfig {
  // Window sides as fractions of the frame height, increasing; each is rounded to whole cells.
  // §5.1 searches six discrete scales. The default spans a hand from about 1.2 m away (small)
  // to close to the camera.
  std::vector<float> scales{0.20f, 0.27f, 0.35f, 0.45f, 0.57f, 0.72f};
  int cellSize = 6;       // §5.1: windows every sixth pixel; the integral histogram's cell
  int sampleStride = 2;   // read every 2nd pixel of a cell in x and y (9 of 36)
  float peakCap = 0.1f;   // T of u(h) = sum min(h_i, T)
  float sigmaFraction = 0.05f;  // epsilon of sigma_u = epsilon * u_max
  int minIntensitySum = 60;     // r + g + b below this: dark, non-colourful
  int clipLevel = 250;          // every channel >= this: clipped, non-colourful (256: never)
  // u_max below minUniformity: no glove (result.found false). Confidence rises linearly from 0
  // at minUniformity to 1 at fullUniformity. Measured on the simulator (tests/tools/locate):
  // frames with the glove 0.69..0.87; without it 0.10 (plain), 0.29..0.40 (desk, clutter,
  // colourful clutter), but 0.58..0.75 with the Rubik's-cube-like distractor, which is as
  // colourful as the glove at its own scale (the thesis: "only a Rubik's cube comes close").
  // So "found" rejects plain scenes, not a cube: the tracker's later stages must.
  float minUniformity = 0.5f;
  float fullUniformity = 0.75f;
};

// Checks the settings for frames of the given size; the message names the field, e.g.
// "HistogramLocatorConfig.scales[2] must be greater than scales[1] (got 0.3 after 0.35)".
Status validateHistogramLocatorConfig(const HistogramLocatorConfig& config, int width, int height);

struct LocatorResult {
  bool found = false;       // uMax >= minUniformity
  float centreX = 0.0f;     // (x', y'), pixels; pixel (x, y) covers [x - 0.5, x + 0.5]
  float centreY = 0.0f;
  float side = 0.0f;        // s', pixels
  float uMax = 0.0f;        // the best window's uniformity, [0, 1]
  float confidence = 0.0f;  // [0, 1], from uMax (see HistogramLocatorConfig)
  // RMS distance of the weighted window centres from (x', y'), in units of s': small when the
  // weight sits on one object, large when two far-apart colourful objects share it (the
  // average then falls between them).
  float spread = 0.0f;
  // The share of the total weight that lies near the mode and went into the average: near 1
  // with one colourful object, lower when another one is almost as colourful.
  float modeShare = 0.0f;
  // The union of the windows near the mode whose uniformity is within sigma_u of u_max: the
  // colourful region's extent (the glove without the thinnest parts of the fingers).
  ImageRegion extent;
  int windows = 0;          // windows evaluated
};

class HistogramLocator {
 public:
  // Sizes every buffer for width x height frames. Refuses a config that fails
  // validateHistogramLocatorConfig.
  static Result<HistogramLocator> create(const HistogramLocatorConfig& config, int width, int height);

  // Searches the windows that lie inside `region` (clipped to the frame and widened to whole
  // cells; the whole frame gives the full search, the tracker passes a region around the
  // previous crop and the whole frame again on loss). `foreground`, when not empty, must have
  // the frame's size; pixels where it is 0 count as non-colourful (background subtraction,
  // BackgroundModel). Returns 0, or kErrInvalid (-22) when the frame does not have the size
  // given to create() (then `out` is untouched). A region with no window of any scale gives
  // found = false. Allocation-free.
  int locate(const RgbImageView& frame, const ImageRegion& region, LocatorResult& out,
             ConstIdImageView foreground = {});
  // The first out.size() modes of the frame's colourfulness, for a tracker that checks which
  // colourful object is the hand (the thesis notes only a Rubik's cube comes close to the
  // glove; a striped mousepad in glove colours can score above a small, half-visible glove).
  // out[0] is locate()'s answer; out[m] is the same search over the windows that do not
  // overlap the window of any earlier mode (centre, side), with its own u_max. Stops at the
  // first mode that is not found. Returns the number of found modes, or kErrInvalid (-22) as
  // locate(). Allocation-free.
  int locateModes(const RgbImageView& frame, const ImageRegion& region, std::span<LocatorResult> out,
                  ConstIdImageView foreground = {});

  // Window sides in cells, in the order of config().scales (duplicates removed).
  std::span<const int> scaleCells() const { return scaleCells_; }
  const HistogramLocatorConfig& config() const { return config_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // The 64 bin counts of the n x n-cell window whose top-left cell is (cellX, cellY), from the
  // integral histogram of the last locate() (the window must lie in that call's cell region).
  // For tests and diagnostics.
  void windowCounts(int cellX, int cellY, int n, std::span<std::uint16_t, kChromaBins> counts) const;
  // The bin of a pixel, or kChromaBins when it is non-colourful (dark or clipped).
  int binOf(std::uint8_t r, std::uint8_t g, std::uint8_t b) const;

 private:
  HistogramLocator() = default;
  void buildIntegral(const RgbImageView& frame, ConstIdImageView foreground);
  void scoreWindows();
  bool score(const RgbImageView& frame, const ImageRegion& region, ConstIdImageView foreground);
  void averageWindows(LocatorResult& out, std::span<const LocatorResult> before);
  bool excluded(int cx, int cy, int n, std::span<const LocatorResult> before) const;
  struct ModeBox {
    int x0, y0, x1, y1;  // window centres, in doubled cell coordinates, inclusive
  };
  ModeBox findMode();
  template <typename F>
  void forEachWindow(F&& f) const;
  static constexpr int kModeBin = 4;  // cells a side of a mode block

  HistogramLocatorConfig config_;
  int width_ = 0, height_ = 0;
  int gridW_ = 0, gridH_ = 0;         // whole cells in the frame
  int rx0_ = 0, ry0_ = 0, rw_ = 0, rh_ = 0;  // the last search's cell region
  std::vector<int> scaleCells_;
  std::vector<std::uint16_t> peakCount_;     // round(T N) per scale
  std::vector<std::uint32_t> samplesPerWindow_;  // N per scale
  std::vector<std::uint8_t> binTable_;       // 32^3 quantised RGB -> bin or kChromaBins
  std::vector<std::uint16_t> integral_;      // (rw + 1) x (rh + 1) corners x kChromaBins
  std::vector<std::uint8_t> rowCells_;       // one cell row's histograms, kChromaBins + 1 each
  std::vector<std::uint32_t> uniformity_;    // Q16, per window of the last search
  int modeW_ = 0, modeH_ = 0, modeRadius_ = 1;
  std::vector<std::uint32_t> weight_;        // Q16, per window of the last search
  std::vector<std::uint64_t> modeMass_;      // weight per mode block (scratch)
};

// What the colour classifier and mean-shift need next: the square of side margin * s' centred
// at (x', y'), clipped to the frame; mean-shift then runs inside the region only. The windows
// of highest uniformity lie inside the glove's most colourful part (palm, back, knuckles), so
// s' is about the smallest scale and the fingers reach well past the window: on the
// simulator's sequences the whole hand (every joint) lies inside a region of margin 2 in ~75%
// of frames, of 2.5 in ~90%, of 3 in all (tests/tools/locate). Empty when `located.found` is
// false.
inline constexpr float kDefaultRegionMargin = 3.0f;
ImageRegion classificationRegion(const LocatorResult& located, float margin, int width, int height);

// Where to search in the next frame: the square of side `factor` times the larger side of the
// previous crop (a region in pixels), centred on it, clipped to the frame. On a loss (found
// false) the tracker searches ImageRegion::whole() instead.
ImageRegion searchRegionAround(const ImageRegion& previous, float factor, int width, int height);

}  // namespace chromocap
