// chromocap-sim-preview: writes one simulated frame per background kind (plus its colour id map)
// as PNG files, and prints the time per frame. For looking at the simulator, not for tracking.
//   chromocap-sim-preview <output-dir> [sequence-name] [frame]
#include "chromocap/platform/png_file.h"
#include "sequence.h"
#include "sim/frame_simulator.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using namespace chromocap;

// Colour id map as an image: each id in its garment colour, background black.
RgbImage idPicture(const Image<std::uint8_t>& ids, const Garment& g) {
  RgbImage out(ids.width(), ids.height());
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      const std::uint8_t id = ids.at(x, y);
      std::uint8_t* px = out.pixel(x, y);
      for (int ch = 0; ch < 3; ++ch) px[ch] = id == 0 ? 0 : g.albedo[id - 1u][static_cast<std::size_t>(ch)];
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <output-dir> [sequence-name] [frame]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const std::string name = argc > 2 ? argv[2] : "medley";
  const int frame = argc > 3 ? std::atoi(argv[3]) : 45;
  std::filesystem::create_directories(dir);
  const auto seq = poses::Sequence::make(name, std::max(frame + 1, 2), 1);
  if (!seq) {
    std::fprintf(stderr, "%s\n", seq.message().c_str());
    return 1;
  }
  const HandModel model = HandModel::create();
  const char* kinds[] = {"plain", "desk", "clutter", "colourful"};
  for (int k = 0; k < 4; ++k) {
    sim::SimulationConfig config;
    config.background = static_cast<sim::BackgroundKind>(k);
    config.distractors = k >= 1;
    config.occluders = k == 3 ? 1 : 0;
    config.motionBlurSamples = 4;
    config.antialiasing = 2;
    sim::FrameSimulator simulator(model, defaultGlove(), config);
    const auto start = std::chrono::steady_clock::now();
    const sim::SimulatedFrame f = simulator.render(*seq, frame);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::string base = (dir / kinds[k]).string();
    const Status a = platform::writePng(base + ".png", f.image.view());
    const Status b = platform::writePng(base + "_ids.png", idPicture(f.truth.colourIds, defaultGlove()).view());
    if (!a || !b) {
      std::fprintf(stderr, "%s\n", (!a ? a : b).message().c_str());
      return 1;
    }
    std::printf("%s: %s.png (%.1f ms, %d blur samples)\n", kinds[k], base.c_str(), ms, config.motionBlurSamples);
  }
  return 0;
}
