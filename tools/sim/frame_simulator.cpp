#include "sim/frame_simulator.h"

#include "sim/random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace chromocap::sim {

namespace {

constexpr int kMaxBlurSamples = 64;
constexpr double kPoseFps = 30.0;  // frame clock of renderPose()

SimulationConfig sanitised(SimulationConfig c) {
  c.motionBlurSamples = std::clamp(c.motionBlurSamples, 1, kMaxBlurSamples);
  c.antialiasing = std::clamp(c.antialiasing, 1, kMaxBlurSamples);
  c.exposureFraction = std::clamp(c.exposureFraction, 0.0f, 1.0f);
  c.noiseSigma = std::max(c.noiseSigma, 0.0f);
  c.shotNoise = std::max(c.shotNoise, 0.0f);
  c.occluders = std::max(c.occluders, 0);
  for (Light& l : c.lights) {
    l.direction = l.direction.norm() > 0.0f ? l.direction.normalized() : Vec3f(0, 0, -1);
  }
  return c;
}

// Sub-pixel offsets from the R2 low-discrepancy sequence (Roberts 2018), centred on zero.
Vec2f jitterOffset(int j, int count) {
  if (count <= 1) return Vec2f::Zero();
  constexpr double kA1 = 0.7548776662466927, kA2 = 0.5698402909980532;
  const double u = std::fmod(0.5 + kA1 * j, 1.0), v = std::fmod(0.5 + kA2 * j, 1.0);
  return {static_cast<float>(u - 0.5), static_cast<float>(v - 0.5)};
}

// Whether any pixel of `mask` lies within `reach` pixels (in x and y) of a glove pixel of `ids`.
bool touches(const Image<std::uint8_t>& ids, const Image<std::uint8_t>& mask, int reach) {
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      if (ids.at(x, y) == kBackground) continue;
      for (int v = std::max(y - reach, 0); v <= std::min(y + reach, ids.height() - 1); ++v)
        for (int u = std::max(x - reach, 0); u <= std::min(x + reach, ids.width() - 1); ++u)
          if (mask.at(u, v)) return true;
    }
  }
  return false;
}

}  // namespace

Status validate(const SimulationConfig& c) {
  const auto fail = [](const std::string& field, const std::string& rule, const std::string& got) {
    return Status::error("SimulationConfig." + field + " must be " + rule + " (got " + got + ")");
  };
  if (c.camera.width <= 0 || c.camera.height <= 0) {
    return fail("camera", "at least 1x1 pixels",
                std::to_string(c.camera.width) + "x" + std::to_string(c.camera.height));
  }
  if (!(c.camera.fx > 0.0) || !(c.camera.fy > 0.0)) return fail("camera.fx/fy", "positive", std::to_string(c.camera.fx));
  if (c.motionBlurSamples < 1 || c.motionBlurSamples > kMaxBlurSamples) {
    return fail("motionBlurSamples", "1..64", std::to_string(c.motionBlurSamples));
  }
  if (c.antialiasing < 1 || c.antialiasing > kMaxBlurSamples) {
    return fail("antialiasing", "1..64", std::to_string(c.antialiasing));
  }
  if (!(c.exposureFraction >= 0.0f && c.exposureFraction <= 1.0f)) {
    return fail("exposureFraction", "in [0, 1]", std::to_string(c.exposureFraction));
  }
  if (!(c.noiseSigma >= 0.0f)) return fail("noiseSigma", ">= 0", std::to_string(c.noiseSigma));
  if (!(c.shotNoise >= 0.0f)) return fail("shotNoise", ">= 0", std::to_string(c.shotNoise));
  if (c.occluders < 0) return fail("occluders", ">= 0", std::to_string(c.occluders));
  for (std::size_t i = 0; i < c.lights.size(); ++i) {
    const Light& l = c.lights[i];
    if (!(l.direction.norm() > 0.0f)) return fail("lights[" + std::to_string(i) + "].direction", "non-zero", "zero");
    if (!(l.intensity >= 0.0f)) return fail("lights[" + std::to_string(i) + "].intensity", ">= 0", std::to_string(l.intensity));
  }
  return Status::ok();
}

void exposureTimes(int frameIndex, double fps, float exposureFraction, std::span<double> times) {
  const double centre = frameIndex / fps;
  const double exposure = static_cast<double>(exposureFraction) / fps;
  const auto n = static_cast<double>(times.size());
  for (std::size_t s = 0; s < times.size(); ++s) {
    times[s] = centre + exposure * ((static_cast<double>(s) + 0.5) / n - 0.5);
  }
}

FrameSimulator::FrameSimulator(const HandModel& model, const Garment& garment, SimulationConfig config)
    : model_(model),
      garment_(garment),
      config_(sanitised(std::move(config))),
      rasterizer_(config_.camera.width, config_.camera.height,
                  static_cast<int>(model.mesh().vertices.size())),
      projected_(model.mesh().vertices.size()),
      patchIds_(config_.camera.width, config_.camera.height),
      triangles_(config_.camera.width, config_.camera.height),
      background_(makeBackground(config_.background, config_.camera.width, config_.camera.height, config_.seed)),
      occluded_(config_.camera.width, config_.camera.height) {
  model_.pose(HandModel::neutralPose(), posed_);  // sizes the posed buffers once
  std::vector<Vec3f> palette;
  for (const auto& rgb : garment_.albedo) palette.push_back(srgb8ToLinear(rgb));
  for (int p = 1; p <= kPatchCount; ++p) {
    const std::uint8_t colour = garment_.patchColour[static_cast<std::size_t>(p - 1)];
    colourOfPatch_[static_cast<std::size_t>(p)] = colour;
    albedo_[static_cast<std::size_t>(p)] =
        colour >= 1 && colour <= kColourCount ? palette[colour - 1u] : Vec3f::Constant(0.5f);
  }
  if (config_.distractors) {
    distractors_.emplace(config_.camera.width, config_.camera.height, config_.seed, palette,
                         config_.distractorPlacement);
    distractorMask_ = Image<std::uint8_t>(config_.camera.width, config_.camera.height);
  }
  backgroundIrradiance_ = irradiance(Vec3f(0, 0, -1));
}

Vec3f FrameSimulator::irradiance(const Vec3f& normal) const {
  Vec3f e = config_.ambient;
  for (const Light& l : config_.lights) {
    e += l.colour * (l.intensity * std::max(0.0f, normal.dot(l.direction)));
  }
  return e;
}

SimulatedFrame FrameSimulator::renderPose(const HandPose& pose, int frameIndex) {
  return renderExposure(std::span<const HandPose>(&pose, 1), pose, frameIndex, frameIndex / kPoseFps);
}

void FrameSimulator::rasterize(const HandPose& pose, const Vec2f& pixelOffset) {
  model_.pose(pose, posed_);
  CameraIntrinsics cam = config_.camera;
  cam.cx += pixelOffset.x();
  cam.cy += pixelOffset.y();
  for (std::size_t i = 0; i < posed_.vertices.size(); ++i) {
    const Vec3f& v = posed_.vertices[i];
    projected_[i] = v.z() >= kNearPlaneMm
                        ? Vec2f(cam.project(v.cast<double>()).cast<float>())
                        : Vec2f::Constant(std::numeric_limits<float>::quiet_NaN());
  }
  rasterizer_.render(model_.mesh(), posed_, cam, {patchIds_.view(), triangles_.view(), {}});
}

PixelRect FrameSimulator::visibleHandBounds() const {
  PixelRect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int y = 0; y < patchIds_.height(); ++y) {
    for (int x = 0; x < patchIds_.width(); ++x) {
      if (patchIds_.at(x, y) == kBackground) continue;
      r.x0 = std::min(r.x0, static_cast<float>(x)), r.x1 = std::max(r.x1, static_cast<float>(x));
      r.y0 = std::min(r.y0, static_cast<float>(y)), r.y1 = std::max(r.y1, static_cast<float>(y));
    }
  }
  return r.empty() ? PixelRect{} : r;
}

// Adds weight * (hand radiance - scene radiance) at the hand's pixels of the last rasterize():
// starting from the scene, N calls with weight 1/N leave the mean of N sub-frames.
void FrameSimulator::addShadedHand(LinearImage& accumulator, const LinearImage& scene, float weight) {
  const Mesh& mesh = model_.mesh();
  for (int y = 0; y < triangles_.height(); ++y) {
    for (int x = 0; x < triangles_.width(); ++x) {
      const std::int32_t t = triangles_.at(x, y);
      if (t == kNoTriangle) continue;
      const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
      const Vec2f& a = projected_[tri[0]];
      const Vec2f& b = projected_[tri[1]];
      const Vec2f& c = projected_[tri[2]];
      const Vec2f p(static_cast<float>(x), static_cast<float>(y));
      // Screen-space barycentrics: the triangles are small, perspective error is negligible.
      const float area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      Vec3f n = posed_.normals[tri[0]];
      if (std::abs(area) > 1e-6f) {
        const float wb = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
        const float wc = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        const float wa = 1.0f - wb - wc;
        const Vec3f blended = wa * posed_.normals[tri[0]] + wb * posed_.normals[tri[1]] + wc * posed_.normals[tri[2]];
        if (blended.norm() > 1e-6f) n = blended.normalized();
      }
      const std::uint8_t patch = mesh.trianglePatch[static_cast<std::size_t>(t)];
      const Vec3f radiance = albedo_[patch <= kPatchCount ? patch : 0].cwiseProduct(irradiance(n));
      accumulator.at(x, y) += weight * (radiance - scene.at(x, y));
    }
  }
}

void FrameSimulator::encode(const LinearImage& radiance, int frameIndex, RgbImage& out) const {
  Rng rng(mixSeed(config_.seed, static_cast<std::uint64_t>(frameIndex) * 2 + 1));
  const float read2 = config_.noiseSigma * config_.noiseSigma;
  const bool noisy = read2 > 0.0f || config_.shotNoise > 0.0f;
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) {
      const Vec3f& l = radiance.at(x, y);
      std::uint8_t* px = out.pixel(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        float v = encoder_.encode255(l[ch]);
        if (noisy) v += std::sqrt(read2 + config_.shotNoise * v) * rng.gaussian();
        px[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
}

SimulatedFrame FrameSimulator::renderExposure(std::span<const HandPose> samples, const HandPose& sharp,
                                              int frameIndex, double timeSeconds) {
  const CameraIntrinsics& cam = config_.camera;
  SimulatedFrame frame;
  frame.index = frameIndex;
  frame.timeSeconds = timeSeconds;
  GroundTruth& truth = frame.truth;
  truth.pose = sharp;
  model_.forwardKinematics(sharp, truth.joints3);
  for (int j = 0; j < kJointCount; ++j) {
    const Vec3f& p = truth.joints3[static_cast<std::size_t>(j)];
    truth.joints2[static_cast<std::size_t>(j)] = cam.project(p.cast<double>()).cast<float>();
  }

  // The sharp pose decides the ground truth and where distractors and occluders go.
  rasterize(sharp, Vec2f::Zero());
  truth.patchIds = patchIds_;
  const PixelRect hand = visibleHandBounds();
  scene_ = background_;
  if (distractors_) {
    distractorMask_.fill(0);
    distractors_->paint(scene_, hand, &distractorMask_);
    truth.distractorContact = touches(truth.patchIds, distractorMask_, kContactPixels);
  }
  for (Vec3f& px : scene_.pixels) px = px.cwiseProduct(backgroundIrradiance_);

  // Sub-frames x sub-pixel jitters: the scene plus, at each sample's hand pixels,
  // (hand - scene) / samples. Jittering the image by sub-pixel offsets anti-aliases the edges.
  const std::span<const HandPose> poses = samples.empty() ? std::span<const HandPose>(&sharp, 1) : samples;
  const int jitters = config_.antialiasing;
  const float weight = 1.0f / static_cast<float>(poses.size() * static_cast<std::size_t>(jitters));
  radiance_ = scene_;
  for (const HandPose& q : poses) {
    for (int j = 0; j < jitters; ++j) {
      rasterize(q, jitterOffset(j, jitters));
      addShadedHand(radiance_, scene_, weight);
    }
  }

  occluded_.fill(0);
  paintOccluders(radiance_, occluded_, config_.occluders, hand, config_.seed, backgroundIrradiance_);
  truth.colourIds = Image<std::uint8_t>(cam.width, cam.height);
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      std::uint8_t& id = truth.patchIds.at(x, y);
      if (occluded_.at(x, y)) id = kBackground;
      truth.colourIds.at(x, y) = id <= kPatchCount ? colourOfPatch_[id] : kBackground;
    }
  }
  frame.image = RgbImage(cam.width, cam.height);
  encode(radiance_, frameIndex, frame.image);
  return frame;
}

}  // namespace chromocap::sim
