// §5.2 colour model "built ahead of time by manually labelling white-balanced images": here the
// labels come from the simulator's ground-truth colour map instead of a person's scribbles.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/status.h"

#include <cstdint>
#include <vector>

namespace chromocap::eval {

// Adds the pixels of `image` whose 3x3 neighbourhood in `labels` is one colour (the interior of
// a patch, as a scribble would be) to samples[colour - 1].
void collectLabelledPixels(const RgbImageView& image, ConstIdImageView labels,
                           std::vector<std::vector<RgbSample>>& samples);

// Fits the model on `frames` simulated frames of the "medley" sequence under the simulator's
// default (white) light, with a seed distinct from any evaluation sequence.
Result<ColourModel> fitColourModelFromSimulation(const HandModel& model, const Garment& garment,
                                                 int frames = 6, std::uint64_t seed = 7001);

}  // namespace chromocap::eval
