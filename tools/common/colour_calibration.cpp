#include "colour_calibration.h"

#include "sequence.h"
#include "sim/frame_simulator.h"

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

Result<ColourModel> fitColourModelFromSimulation(const HandModel& model, const Garment& garment,
                                                 int frames, std::uint64_t seed) {
  sim::SimulationConfig config;
  config.seed = seed;
  Result<poses::Sequence> sequence = poses::Sequence::make("medley", 240, seed);
  if (!sequence) return sequence.status();
  sim::FrameSimulator simulator(model, garment, config);
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  for (int i = 0; i < frames; ++i) {
    const int index = i * (sequence->frameCount() / frames);
    const sim::SimulatedFrame frame = simulator.render(*sequence, index);
    collectLabelledPixels(frame.image.view(), frame.truth.colourIds.view(), samples);
  }
  return fitColourModel(samples);
}

}  // namespace chromocap::eval
