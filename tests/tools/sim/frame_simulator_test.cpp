#include "sim/frame_simulator.h"

#include "chromocap/platform/png_file.h"
#include "sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace chromocap::sim {
namespace {

const HandModel& model() {
  static const HandModel m = HandModel::create();
  return m;
}

// No noise, for tests that compare exact colours.
SimulationConfig quietConfig() {
  SimulationConfig c;
  c.noiseSigma = 0.0f;
  c.shotNoise = 0.0f;
  return c;
}

const std::uint8_t* pixelOf(const RgbImage& image, int x, int y) { return image.view().pixel(x, y); }

bool sameBytes(const RgbImage& a, const RgbImage& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.width()) * a.height() * 3) == 0;
}

bool sameIds(const Image<std::uint8_t>& a, const Image<std::uint8_t>& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.width()) * a.height()) == 0;
}

int countHand(const Image<std::uint8_t>& ids) {
  int n = 0;
  for (int y = 0; y < ids.height(); ++y)
    for (int x = 0; x < ids.width(); ++x) n += ids.at(x, y) != kBackground;
  return n;
}

HandPose shifted(float dxMm) {
  HandPose q = HandModel::neutralPose();
  q[dof::kTx] += dxMm;
  return q;
}

TEST(FrameSimulator, SameSeedAndFrameGiveIdenticalBytes) {
  SimulationConfig c;
  c.background = SimulationConfig::Background::Colourful;
  c.distractors = true;
  c.occluders = 1;
  const std::vector<HandPose> blur{shifted(-4), shifted(0), shifted(4)};
  FrameSimulator a(model(), defaultGlove(), c), b(model(), defaultGlove(), c);
  const SimulatedFrame fa = a.renderExposure(blur, shifted(0), 7, 0.25);
  const SimulatedFrame fb = b.renderExposure(blur, shifted(0), 7, 0.25);
  EXPECT_TRUE(sameBytes(fa.image, fb.image));
  EXPECT_TRUE(sameIds(fa.truth.patchIds, fb.truth.patchIds));
  EXPECT_TRUE(sameIds(fa.truth.colourIds, fb.truth.colourIds));
  // Rendering other frames in between does not change a frame.
  (void)a.renderPose(shifted(30), 3);
  EXPECT_TRUE(sameBytes(a.renderExposure(blur, shifted(0), 7, 0.25).image, fa.image));
  // Another frame index draws other noise; another seed another scene.
  EXPECT_FALSE(sameBytes(b.renderExposure(blur, shifted(0), 8, 0.25).image, fa.image));
  c.seed = 2;
  FrameSimulator other(model(), defaultGlove(), c);
  EXPECT_FALSE(sameBytes(other.renderExposure(blur, shifted(0), 7, 0.25).image, fa.image));
}

TEST(FrameSimulator, GroundTruthJointsProjectThroughTheCamera) {
  SimulationConfig c = quietConfig();
  c.camera.distortion = {-0.2, 0.08, 0.001, -0.001, 0.0};
  FrameSimulator sim(model(), defaultGlove(), c);
  const HandPose q = shifted(25);
  const SimulatedFrame f = sim.renderPose(q, 0);
  Joints3 expected;
  model().forwardKinematics(q, expected);
  EXPECT_EQ(f.truth.pose, q);
  for (int j = 0; j < kJointCount; ++j) {
    const auto i = static_cast<std::size_t>(j);
    EXPECT_NEAR((f.truth.joints3[i] - expected[i]).norm(), 0.0f, 1e-4f) << j;
    const Vec2d p = c.camera.project(expected[i].cast<double>());
    EXPECT_NEAR((f.truth.joints2[i].cast<double>() - p).norm(), 0.0, 1e-3) << j;
  }
  // The hand is in view: the id maps are not empty and agree with the garment.
  ASSERT_GT(countHand(f.truth.patchIds), 2000);
  for (int y = 0; y < c.camera.height; ++y) {
    for (int x = 0; x < c.camera.width; ++x) {
      const std::uint8_t p = f.truth.patchIds.at(x, y);
      const std::uint8_t expectedColour = p == kBackground ? kBackground : defaultGlove().patchColour[p - 1u];
      ASSERT_EQ(f.truth.colourIds.at(x, y), expectedColour) << x << "," << y;
    }
  }
}

// Under ambient light only every hand pixel shows exactly its patch's albedo times the ambient
// level, so the colour id map and the RGB frame must agree pixel for pixel.
TEST(FrameSimulator, ColourIdMapPixelsShowTheGarmentColours) {
  SimulationConfig c = quietConfig();
  c.lights.clear();
  c.ambient = Vec3f::Constant(0.8f);
  c.background = SimulationConfig::Background::Plain;
  FrameSimulator sim(model(), defaultGlove(), c);
  const SimulatedFrame f = sim.renderPose(HandModel::neutralPose(), 0);
  int checked = 0;
  for (int y = 0; y < c.camera.height; ++y) {
    for (int x = 0; x < c.camera.width; ++x) {
      const std::uint8_t id = f.truth.colourIds.at(x, y);
      const Vec3f lin = id == kBackground ? sim.backgroundReflectance().at(x, y) * 0.8f
                                          : srgb8ToLinear(defaultGlove().albedo[id - 1u]) * 0.8f;
      for (int ch = 0; ch < 3; ++ch) {
        const float expected = 255.0f * linearToSrgb(lin[ch]);
        ASSERT_NEAR(pixelOf(f.image, x, y)[ch], expected, 1.01f) << x << "," << y << " id " << int(id);
      }
      checked += id != kBackground;
    }
  }
  EXPECT_GT(checked, 2000);
}

// Under a white key light the shading changes brightness, not hue: per colour id, the mean
// linear colour divided by the albedo is nearly the same in all three channels.
TEST(FrameSimulator, WhiteLightPreservesEachPatchColour) {
  SimulationConfig c = quietConfig();
  FrameSimulator sim(model(), defaultGlove(), c);
  const SimulatedFrame f = sim.renderPose(HandModel::neutralPose(), 0);
  std::array<Eigen::Vector3d, kColourCount + 1> sum{};
  std::array<int, kColourCount + 1> n{};
  for (auto& s : sum) s.setZero();
  for (int y = 0; y < c.camera.height; ++y) {
    for (int x = 0; x < c.camera.width; ++x) {
      const std::uint8_t id = f.truth.colourIds.at(x, y);
      if (id == kBackground) continue;
      const std::uint8_t* px = pixelOf(f.image, x, y);
      for (int ch = 0; ch < 3; ++ch) sum[id][ch] += srgbToLinear(px[ch] / 255.0f);
      ++n[id];
    }
  }
  int visible = 0;
  for (int id = 1; id <= kColourCount; ++id) {
    if (n[static_cast<std::size_t>(id)] < 30) continue;
    ++visible;
    const Vec3f albedo = srgb8ToLinear(defaultGlove().albedo[static_cast<std::size_t>(id - 1)]);
    const Eigen::Vector3d mean = sum[static_cast<std::size_t>(id)] / n[static_cast<std::size_t>(id)];
    // Channels without albedo stay dark; the others scale by one common factor r0.
    int strongest = 0;
    for (int ch = 1; ch < 3; ++ch) strongest = albedo[ch] > albedo[strongest] ? ch : strongest;
    const double r0 = mean[strongest] / albedo[strongest];
    for (int ch = 0; ch < 3; ++ch) {
      if (albedo[ch] < 0.02f) {
        EXPECT_LT(mean[ch], 0.002) << "colour " << id << " channel " << ch;
      } else {
        EXPECT_NEAR(mean[ch] / albedo[ch] / r0, 1.0, 0.05) << "colour " << id << " channel " << ch;
      }
    }
    EXPECT_GT(r0, c.ambient.x() * 0.9) << "colour " << id;
    EXPECT_LT(r0, 1.05) << "colour " << id;
  }
  EXPECT_GE(visible, 6);
}

TEST(FrameSimulator, NoiseHasTheConfiguredSigmaOnAFlatBackground) {
  SimulationConfig c = quietConfig();
  c.background = SimulationConfig::Background::Plain;
  HandPose away = HandModel::neutralPose();
  away[dof::kTz] = -600.0f;  // behind the camera: nothing of the hand is drawn
  FrameSimulator clean(model(), defaultGlove(), c);
  const SimulatedFrame reference = clean.renderPose(away, 0);
  ASSERT_EQ(countHand(reference.truth.patchIds), 0);
  c.noiseSigma = 3.0f;
  c.shotNoise = 0.02f;
  FrameSimulator noisy(model(), defaultGlove(), c);
  const SimulatedFrame f = noisy.renderPose(away, 0);
  // The noiseless value before rounding: the flat background's reflectance under the lights.
  const Vec3f radiance = noisy.backgroundReflectance().at(0, 0).cwiseProduct(noisy.irradiance(Vec3f(0, 0, -1)));
  for (int ch = 0; ch < 3; ++ch) {
    const double noiseless = 255.0 * linearToSrgb(radiance[ch]);
    ASSERT_NEAR(pixelOf(reference.image, 5, 5)[ch], noiseless, 0.51) << ch;
    double sum = 0, sum2 = 0;
    const int n = c.camera.width * c.camera.height;
    for (int y = 0; y < c.camera.height; ++y) {
      for (int x = 0; x < c.camera.width; ++x) {
        const double d = pixelOf(f.image, x, y)[ch] - noiseless;
        sum += d, sum2 += d * d;
      }
    }
    const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
    const double expected = std::sqrt(9.0 + 0.02 * noiseless + 1.0 / 12.0);  // read + shot + rounding
    EXPECT_NEAR(mean, 0.0, 0.05) << ch;
    EXPECT_NEAR(sigma, expected, 0.05 * expected) << ch;
  }
}

TEST(FrameSimulator, ExposureTimesAreCentredOnTheFrameAndSpanTheExposure) {
  std::array<double, 4> t{};
  exposureTimes(10, 30.0, 0.5f, t);
  const double centre = 10.0 / 30.0, exposure = 0.5 / 30.0;
  EXPECT_NEAR((t[0] + t[3]) / 2, centre, 1e-12);
  EXPECT_NEAR(t[3] - t[0], exposure * 3.0 / 4.0, 1e-12);
  EXPECT_NEAR(t[1] - t[0], exposure / 4.0, 1e-12);
}

// Blurring over sub-frame poses changes the frame only around the moving hand, and not the
// ground truth, which belongs to the sharp pose.
TEST(FrameSimulator, MotionBlurChangesPixelsOnlyNearTheMovingHand) {
  SimulationConfig c = quietConfig();
  c.background = SimulationConfig::Background::Clutter;
  FrameSimulator sim(model(), defaultGlove(), c);
  const std::vector<HandPose> sweep{shifted(-12), shifted(-6), shifted(0), shifted(6), shifted(12)};
  const SimulatedFrame blurred = sim.renderExposure(sweep, shifted(0), 0, 0.0);
  const SimulatedFrame sharp = sim.renderPose(shifted(0), 0);
  EXPECT_TRUE(sameIds(blurred.truth.patchIds, sharp.truth.patchIds));
  // Where any sub-frame pose covers a pixel (grown by 2 px for safety).
  Image<std::uint8_t> near(c.camera.width, c.camera.height, 0);
  for (const HandPose& q : {shifted(-12), shifted(12), shifted(0)}) {
    const SimulatedFrame f = sim.renderPose(q, 0);
    for (int y = 0; y < c.camera.height; ++y)
      for (int x = 0; x < c.camera.width; ++x) {
        if (f.truth.patchIds.at(x, y) == kBackground) continue;
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -14; dx <= 14; ++dx) {  // the sweep's in-between poses lie along x
            const int u = x + dx, v = y + dy;
            if (u >= 0 && v >= 0 && u < c.camera.width && v < c.camera.height) near.at(u, v) = 1;
          }
      }
  }
  int changed = 0, changedFar = 0;
  for (int y = 0; y < c.camera.height; ++y) {
    for (int x = 0; x < c.camera.width; ++x) {
      bool differs = false;
      for (int ch = 0; ch < 3; ++ch) differs |= pixelOf(blurred.image, x, y)[ch] != pixelOf(sharp.image, x, y)[ch];
      changed += differs;
      changedFar += differs && !near.at(x, y);
    }
  }
  EXPECT_GT(changed, 500);
  EXPECT_EQ(changedFar, 0);
}

TEST(FrameSimulator, AntialiasingBlendsOnlyTheHandsEdges) {
  SimulationConfig c = quietConfig();
  c.background = SimulationConfig::Background::Plain;
  FrameSimulator sharp(model(), defaultGlove(), c);
  c.antialiasing = 4;
  FrameSimulator smooth(model(), defaultGlove(), c);
  const SimulatedFrame a = sharp.renderPose(HandModel::neutralPose(), 0);
  const SimulatedFrame b = smooth.renderPose(HandModel::neutralPose(), 0);
  EXPECT_TRUE(sameIds(a.truth.patchIds, b.truth.patchIds));
  // Inside the hand the jitter may move shading by a unit; outside, only the edge may change.
  int changed = 0, changedFarOutside = 0;
  const auto id = [&](int x, int y) {
    return a.truth.patchIds.at(std::clamp(x, 0, c.camera.width - 1), std::clamp(y, 0, c.camera.height - 1));
  };
  for (int y = 0; y < c.camera.height; ++y) {
    for (int x = 0; x < c.camera.width; ++x) {
      if (std::memcmp(pixelOf(a.image, x, y), pixelOf(b.image, x, y), 3) == 0) continue;
      ++changed;
      bool anyHand = false;  // in the 3x3 neighbourhood
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) anyHand |= id(x + dx, y + dy) != kBackground;
      changedFarOutside += !anyHand;
    }
  }
  EXPECT_GT(changed, 300);
  EXPECT_EQ(changedFarOutside, 0);
}

// Saturated, bright pixels that are not the glove: what a colour classifier could mistake.
int saturatedNonHandPixels(const SimulatedFrame& f, int* insideHandBox) {
  int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1;
  for (int y = 0; y < f.image.height(); ++y)
    for (int x = 0; x < f.image.width(); ++x)
      if (f.truth.patchIds.at(x, y) != kBackground) {
        minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
      }
  int n = 0;
  *insideHandBox = 0;
  for (int y = 0; y < f.image.height(); ++y) {
    for (int x = 0; x < f.image.width(); ++x) {
      if (f.truth.patchIds.at(x, y) != kBackground) continue;
      const std::uint8_t* p = pixelOf(f.image, x, y);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if (hi < 60 || (hi - lo) < 0.55 * hi) continue;
      ++n;
      if (x >= minX - 4 && x <= maxX + 4 && y >= minY - 4 && y <= maxY + 4) ++*insideHandBox;
    }
  }
  return n;
}

TEST(FrameSimulator, DistractorsAppearOnlyWhenAskedAndAwayFromTheHand) {
  SimulationConfig c = quietConfig();
  c.background = SimulationConfig::Background::Desk;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    c.seed = seed;
    c.distractors = false;
    FrameSimulator plain(model(), defaultGlove(), c);
    int inside = 0;
    EXPECT_EQ(saturatedNonHandPixels(plain.renderPose(HandModel::neutralPose(), 0), &inside), 0) << seed;
    c.distractors = true;
    FrameSimulator busy(model(), defaultGlove(), c);
    EXPECT_GT(saturatedNonHandPixels(busy.renderPose(HandModel::neutralPose(), 0), &inside), 3000) << seed;
    EXPECT_EQ(inside, 0) << seed;
  }
}

TEST(FrameSimulator, OccludersHideHandPixelsInTheImageAndTheTruth) {
  SimulationConfig c = quietConfig();
  FrameSimulator open(model(), defaultGlove(), c);
  c.occluders = 2;
  FrameSimulator blocked(model(), defaultGlove(), c);
  const SimulatedFrame a = open.renderPose(HandModel::neutralPose(), 0);
  const SimulatedFrame b = blocked.renderPose(HandModel::neutralPose(), 0);
  const int visible = countHand(a.truth.patchIds), remaining = countHand(b.truth.patchIds);
  EXPECT_LT(remaining, visible - 300);
  EXPECT_GT(remaining, visible / 4);
  int hiddenButDifferent = 0, hidden = 0;
  for (int y = 0; y < c.camera.height; ++y)
    for (int x = 0; x < c.camera.width; ++x) {
      if (a.truth.patchIds.at(x, y) == kBackground || b.truth.patchIds.at(x, y) != kBackground) continue;
      ++hidden;
      hiddenButDifferent += std::memcmp(pixelOf(a.image, x, y), pixelOf(b.image, x, y), 3) != 0;
    }
  EXPECT_GT(hidden, 300);
  EXPECT_GT(hiddenButDifferent, hidden * 9 / 10);
}

struct FakeSequence {
  double fps() const { return 25.0; }
  HandPose at(double seconds) const { return shifted(static_cast<float>(seconds * 100.0)); }
};

TEST(FrameSimulator, RendersASequenceFrameAtItsTime) {
  SimulationConfig c = quietConfig();
  c.motionBlurSamples = 3;
  FrameSimulator sim(model(), defaultGlove(), c);
  const SimulatedFrame f = sim.render(FakeSequence{}, 5);
  EXPECT_DOUBLE_EQ(f.timeSeconds, 0.2);
  EXPECT_EQ(f.index, 5);
  EXPECT_EQ(f.truth.pose, shifted(20.0f));
}

TEST(FrameSimulator, RendersTheLibrarySequencesWithTheHandInView) {
  const Result<poses::Sequence> seq = poses::Sequence::make("medley", 40, 3);
  ASSERT_TRUE(seq) << seq.message();
  SimulationConfig c = quietConfig();
  c.motionBlurSamples = 2;
  FrameSimulator sim(model(), defaultGlove(), c);
  for (int i : {0, 17, 39}) {
    const SimulatedFrame f = sim.render(*seq, i);
    EXPECT_EQ(f.truth.pose, seq->frame(i)) << i;
    EXPECT_GT(countHand(f.truth.patchIds), 1000) << i;
  }
}

TEST(FrameSimulator, AFrameRoundTripsThroughPng) {
  FrameSimulator sim(model(), defaultGlove(), SimulationConfig{});
  const SimulatedFrame f = sim.renderPose(HandModel::neutralPose(), 0);
  const auto dir = std::filesystem::temp_directory_path() / ("chromocap_sim_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "frame.png").string();
  ASSERT_TRUE(platform::writePng(path, f.image.view())) << path;
  const Result<RgbImage> back = platform::readPng(path);
  ASSERT_TRUE(back) << back.message();
  EXPECT_TRUE(sameBytes(*back, f.image));
  std::filesystem::remove_all(dir);
}

TEST(SimulationConfig, ValidationNamesTheBadField) {
  SimulationConfig c;
  EXPECT_TRUE(validate(c));
  c.motionBlurSamples = 0;
  const Status s = validate(c);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("motionBlurSamples"), std::string::npos) << s.message();
  c = SimulationConfig{};
  c.lights.push_back({Vec3f::Zero(), {1, 1, 1}, 1.0f});
  EXPECT_NE(validate(c).message().find("lights[1].direction"), std::string::npos);
}

}  // namespace
}  // namespace chromocap::sim
