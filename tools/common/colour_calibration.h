// §5.2 colour model "built ahead of time by manually labelling white-balanced images": here the
// labels come from the simulator's ground-truth colour map instead of a person's scribbles.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/status.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace chromocap::eval {

// Adds the pixels of `image` whose 3x3 neighbourhood in `labels` is one colour (the interior of
// a patch, as a scribble would be) to samples[colour - 1].
void collectLabelledPixels(const RgbImageView& image, ConstIdImageView labels,
                           std::vector<std::vector<RgbSample>>& samples);

// One view of a simulated frame (the image and its ground truth's colour ids) handed on to be
// sampled.
using LabelledViewSink = std::function<void(const RgbImageView& image, ConstIdImageView colourIds)>;

// The Gaussians fitted on the interior pixels of `frames` simulated frames of any garment,
// evenly spread over a sequence of `sequenceFrames`: render(index, add) renders frame `index`
// and passes each of its views to `add`.
Result<ColourModel> fitColourModelOnSimulatedFrames(int frames, int sequenceFrames,
                                                    const std::function<void(int index, const LabelledViewSink& add)>& render);

// The glove's: `frames` frames of the "medley" sequence under the simulator's default (white)
// light, with a seed distinct from any evaluation sequence.
Result<ColourModel> fitColourModelFromSimulation(const HandModel& model, const Garment& garment,
                                                 int frames = 6, std::uint64_t seed = 7001);

// The shirt's: both views of `frames` frames of the body sequence "reach" under the plain key
// light (no lamp), with a seed distinct from any evaluation sequence.
Result<ColourModel> fitColourModelFromSimulation(const BodyModel& model, const Garment& garment,
                                                 int frames = 6, std::uint64_t seed = 7001);

}  // namespace chromocap::eval
