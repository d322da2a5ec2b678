#include "colour_calibration.h"

#include "sequence.h"
#include "sim/body_sequences.h"
#include "sim/body_simulator.h"
#include "sim/frame_simulator.h"

#include <string>

namespace chromocap::eval {

void collectLabelledPixels(const RgbImageView& image, ConstIdImageView labels,
                           std::vector<std::vector<RgbSample>>& samples) {
  samples.resize(kColourCount);
  for (int y = 1; y + 1 < labels.height; ++y) {
    for (int x = 1; x + 1 < labels.width; ++x) {
      const std::uint8_t id = labels.at(x, y);
      if (id == kBackground || id > kColourCount) continue;
      bool interior = true;
      for (int dy = -1; dy <= 1 && interior; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && labels.at(x + dx, y + dy) == id;
      if (!interior) continue;
      const std::uint8_t* p = image.pixel(x, y);
      samples[id - 1u].push_back({p[0], p[1], p[2]});
    }
  }
}

Result<ColourModel> fitColourModelOnSimulatedFrames(int frames, int sequenceFrames,
                                                    const std::function<void(int index, const LabelledViewSink& add)>& render) {
  if (frames <= 0) return Status::error("colour fit: frames must be > 0 (got " + std::to_string(frames) + ")");
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  const LabelledViewSink add = [&samples](const RgbImageView& image, ConstIdImageView colourIds) {
    collectLabelledPixels(image, colourIds, samples);
  };
  for (int i = 0; i < frames; ++i) render(i * (sequenceFrames / frames), add);
  return fitColourModel(samples);
}

Result<ColourModel> fitColourModelFromSimulation(const HandModel& model, const Garment& garment,
                                                 int frames, std::uint64_t seed) {
  sim::SimulationConfig config;
  config.seed = seed;
  Result<poses::Sequence> sequence = poses::Sequence::make("medley", 240, seed);
  if (!sequence) return sequence.status();
  sim::FrameSimulator simulator(model, garment, config);
  return fitColourModelOnSimulatedFrames(frames, sequence->frameCount(), [&](int index, const LabelledViewSink& add) {
    const sim::SimulatedFrame frame = simulator.render(*sequence, index);
    add(frame.image.view(), frame.truth.colourIds.view());
  });
}

Result<ColourModel> fitColourModelFromSimulation(const BodyModel& model, const Garment& garment,
                                                 int frames, std::uint64_t seed) {
  sim::BodySimulationConfig config;
  config.lamp = false;
  config.seed = seed;
  Result<sim::BodySequence> sequence = sim::BodySequence::make("reach", 0, seed);
  if (!sequence) return sequence.status();
  sim::BodySimulator simulator(model, garment, config);
  return fitColourModelOnSimulatedFrames(frames, sequence->frameCount(), [&](int index, const LabelledViewSink& add) {
    const sim::BodyFrame frame = simulator.render(*sequence, index);
    for (int v = 0; v < kBodyViews; ++v)
      add(frame.images[static_cast<std::size_t>(v)].view(), frame.views[static_cast<std::size_t>(v)].colourIds.view());
  });
}

}  // namespace chromocap::eval
