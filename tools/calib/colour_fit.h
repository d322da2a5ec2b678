// `chromocap colours fit`: the Gaussian colour model of the user's own glove from photographs
// (§5.2), and the white balance set-up.
//
// (a) From label images: a PNG beside each photograph whose pixel values are colour ids (0 =
//     unlabelled, 1..10 a glove colour; a person's scribbles, as the thesis labels five images).
// (b) Semi-automatically from a box around the open hand: §5.2's chrominance peaks
//     (chroma_histogram.h) aligned with the garment's nominal colours (peak_alignment.h); the
//     pixels of each matched peak seed one Gaussian per colour, which then re-labels the box by
//     the §5.3.1 Mahalanobis rule and is refitted on what it labels (`refinements` times).
//     The box is taken as given; `--box auto` finds it with uniformity_locator.h (core's §5.1
//     HistogramLocator).
#pragma once

#include "chroma_histogram.h"
#include "peak_alignment.h"

#include "chromocap/colour_model.h"
#include "chromocap/image.h"
#include "chromocap/status.h"
#include "chromocap/types.h"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace chromocap::calib {

// (a) Adds the labelled pixels of one photograph to samples[id - 1]. Labels must have the
// photo's size; pixels with ids above kColourCount are an error (naming `labelName`).
Status addLabelledPixels(const RgbImageView& photo, ConstIdImageView labels, const std::string& labelName,
                         std::vector<std::vector<RgbSample>>& samples);
// Fits the model; a colour with too few labelled pixels is named in the error.
Result<ColourModel> fitFromSamples(std::span<const std::vector<RgbSample>> samples);

struct BoxFitOptions {
  int minSum = 90;            // r + g + b below this is too dark to trust its chrominance
  float assignRadius = 0.02f; // chrominance distance from a matched peak that seeds its colour
  int refinements = 2;        // classify-and-refit passes after the peak seeding
  // Alignment rounds: the first aligns raw chrominance with a wide inlier radius (a tinted light
  // moves the peaks non-affinely: saturated colours stay on the chrominance triangle's edges);
  // its matches give a W (solveWhiteBalance), and the next round aligns white-balanced peaks.
  int balanceRounds = 3;
  float firstInlierRadius = 0.06f;
  float threshold = 4.0f;     // Mahalanobis T of the refinement pass (§5.3.1 uses 3 to classify;
                              // 3 here truncates the shaded tails and each refit shrinks)
  AlignmentOptions alignment;
};

struct BoxFit {
  ColourModel model;
  std::vector<ChromaPeak> peaks;     // image peaks, highest first
  PeakAlignment alignment;           // peakOfColour indexes `peaks`
  Mat3f whiteBalance = Mat3f::Identity();  // camera RGB -> nominal colours (§5.2 automatic initialisation)
  std::array<int, kColourCount> samples{};  // pixels behind each Gaussian
  Image<std::uint8_t> labels;        // colour ids the final model gives the box (full frame size)
};

// (b) `nominal` holds the ten nominal colours (RGB: the garment's albedo or a reference model's
// means); only their chrominance is used. Fails naming the colours it could not find.
Result<BoxFit> fitFromBox(const RgbImageView& photo, const ImageRegion& box, std::span<const Vec3f> nominal,
                          const BoxFitOptions& options = {});

// Per colour, the nearest other colour and the distance of their means in the pair's pooled
// covariance, sqrt(dmu^T ((S_i + S_j) / 2)^-1 dmu): how many sigma apart the classifier sees them.
struct Separation {
  std::array<int, kColourCount> nearest{};  // colour id 1..10
  std::array<float, kColourCount> sigma{};
};
Separation colourSeparation(const ColourModel& model);

// White balance (§5.2). From a grey card: the diagonal W that makes the patch's mean neutral at
// its mean brightness (von Kries). From matched colours: the 3x3 least-squares W of
// solveWhiteBalance (core), weighted by pixel counts; needs three colours spanning RGB.
Result<Mat3f> whiteBalanceFromGreyPatch(const RgbImageView& photo, const ImageRegion& patch);
Result<Mat3f> whiteBalanceFromColours(const ColourModel& observed, std::span<const int> sampleCounts,
                                      const ColourModel& reference);

// A picture of what was learned: pixels with a colour id painted in that colour's `display`
// colour, the rest of the frame dimmed to grey, the box outlined.
RgbImage classifiedOverlay(const RgbImageView& photo, ConstIdImageView ids, std::span<const Vec3f> display,
                           const ImageRegion& box);

}  // namespace chromocap::calib
