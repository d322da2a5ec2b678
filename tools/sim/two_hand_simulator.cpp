#include "sim/two_hand_simulator.h"

#include "sim/random.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace chromocap::sim {
namespace {

// The same R2 jitter as FrameSimulator (frame_simulator.cpp).
Vec2f jitterOffset(int j, int count) {
  if (count <= 1) return Vec2f::Zero();
  constexpr double kA1 = 0.7548776662466927, kA2 = 0.5698402909980532;
  const double u = std::fmod(0.5 + kA1 * j, 1.0), v = std::fmod(0.5 + kA2 * j, 1.0);
  return {static_cast<float>(u - 0.5), static_cast<float>(v - 0.5)};
}

Mesh combine(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  m.normals.insert(m.normals.end(), b.normals.begin(), b.normals.end());
  m.vertexBone.insert(m.vertexBone.end(), b.vertexBone.begin(), b.vertexBone.end());
  for (const auto& t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  for (std::uint8_t p : b.trianglePatch) m.trianglePatch.push_back(static_cast<std::uint8_t>(p + kPatchCount));
  return m;
}

PixelRect boundsOf(const Image<std::uint8_t>& ids) {
  PixelRect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int y = 0; y < ids.height(); ++y)
    for (int x = 0; x < ids.width(); ++x) {
      if (ids.at(x, y) == kBackground) continue;
      r.x0 = std::min(r.x0, static_cast<float>(x)), r.x1 = std::max(r.x1, static_cast<float>(x));
      r.y0 = std::min(r.y0, static_cast<float>(y)), r.y1 = std::max(r.y1, static_cast<float>(y));
    }
  return r.empty() ? PixelRect{} : r;
}

}  // namespace

TwoHandSimulator::TwoHandSimulator(std::array<SimulatedHand, 2> hands, SimulationConfig config)
    : hands_(std::move(hands)),
      config_(std::move(config)),
      mesh_(combine(hands_[0].model->mesh(), hands_[1].model->mesh())),
      split_(hands_[0].model->mesh().vertices.size()),
      projected_(mesh_.vertices.size()),
      rasterizer_(config_.camera.width, config_.camera.height, static_cast<int>(mesh_.vertices.size())),
      patchIds_(config_.camera.width, config_.camera.height),
      triangles_(config_.camera.width, config_.camera.height),
      background_(makeBackground(config_.background, config_.camera.width, config_.camera.height, config_.seed)),
      occluded_(config_.camera.width, config_.camera.height) {
  config_.motionBlurSamples = std::clamp(config_.motionBlurSamples, 1, 64);
  config_.antialiasing = std::clamp(config_.antialiasing, 1, 64);
  for (Light& l : config_.lights) l.direction = l.direction.norm() > 0.0f ? l.direction.normalized() : Vec3f(0, 0, -1);
  posed_.vertices.resize(mesh_.vertices.size());
  posed_.normals.resize(mesh_.normals.size());
  std::vector<Vec3f> palette;
  for (const auto& rgb : hands_[0].garment.albedo) palette.push_back(srgb8ToLinear(rgb));
  for (int h = 0; h < 2; ++h) {
    const Garment& g = hands_[static_cast<std::size_t>(h)].garment;
    for (int p = 1; p <= kPatchCount; ++p) {
      const std::uint8_t colour = g.patchColour[static_cast<std::size_t>(p - 1)];
      colourOfPatch_[static_cast<std::size_t>(h)][static_cast<std::size_t>(p)] = colour;
      albedo_[static_cast<std::size_t>(p + h * kPatchCount)] =
          colour >= 1 && colour <= kColourCount ? srgb8ToLinear(g.albedo[colour - 1u]) : Vec3f::Constant(0.5f);
    }
  }
  if (config_.distractors) distractors_.emplace(config_.camera.width, config_.camera.height, config_.seed, palette);
  Vec3f e = config_.ambient;
  for (const Light& l : config_.lights) e += l.colour * (l.intensity * std::max(0.0f, -l.direction.z()));
  backgroundIrradiance_ = e;
}

void TwoHandSimulator::rasterize(const std::array<HandPose, 2>& poses, const Vec2f& pixelOffset) {
  for (int h = 0; h < 2; ++h) {
    const auto k = static_cast<std::size_t>(h);
    hands_[k].model->pose(poses[k], posedHand_[k]);
    std::copy(posedHand_[k].vertices.begin(), posedHand_[k].vertices.end(), posed_.vertices.begin() + static_cast<std::ptrdiff_t>(h ? split_ : 0));
    std::copy(posedHand_[k].normals.begin(), posedHand_[k].normals.end(), posed_.normals.begin() + static_cast<std::ptrdiff_t>(h ? split_ : 0));
  }
  CameraIntrinsics cam = config_.camera;
  cam.cx += pixelOffset.x();
  cam.cy += pixelOffset.y();
  for (std::size_t i = 0; i < posed_.vertices.size(); ++i) {
    const Vec3f& v = posed_.vertices[i];
    projected_[i] = v.z() >= kNearPlaneMm ? Vec2f(cam.project(v.cast<double>()).cast<float>())
                                          : Vec2f::Constant(std::numeric_limits<float>::quiet_NaN());
  }
  rasterizer_.render(mesh_, posed_, cam, {patchIds_.view(), triangles_.view(), {}});
}

// FrameSimulator::addShadedHand over the combined mesh (frame_simulator.h's image formation).
void TwoHandSimulator::addShadedHands(LinearImage& accumulator, const LinearImage& scene, float weight) {
  for (int y = 0; y < triangles_.height(); ++y) {
    for (int x = 0; x < triangles_.width(); ++x) {
      const std::int32_t t = triangles_.at(x, y);
      if (t == kNoTriangle) continue;
      const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
      const Vec2f& a = projected_[tri[0]];
      const Vec2f& b = projected_[tri[1]];
      const Vec2f& c = projected_[tri[2]];
      const Vec2f p(static_cast<float>(x), static_cast<float>(y));
      const float area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      Vec3f n = posed_.normals[tri[0]];
      if (std::abs(area) > 1e-6f) {
        const float wb = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
        const float wc = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        const Vec3f blended = (1.0f - wb - wc) * posed_.normals[tri[0]] + wb * posed_.normals[tri[1]] +
                              wc * posed_.normals[tri[2]];
        if (blended.norm() > 1e-6f) n = blended.normalized();
      }
      Vec3f e = config_.ambient;
      for (const Light& l : config_.lights) e += l.colour * (l.intensity * std::max(0.0f, n.dot(l.direction)));
      const std::uint8_t patch = mesh_.trianglePatch[static_cast<std::size_t>(t)];
      const Vec3f radiance = albedo_[patch <= 2 * kPatchCount ? patch : 0].cwiseProduct(e);
      accumulator.at(x, y) += weight * (radiance - scene.at(x, y));
    }
  }
}

void TwoHandSimulator::encode(const LinearImage& radiance, int frameIndex, RgbImage& out) const {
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

TwoHandFrame TwoHandSimulator::renderExposure(std::span<const std::array<HandPose, 2>> samples,
                                              const std::array<HandPose, 2>& sharp, int frameIndex,
                                              double timeSeconds) {
  const CameraIntrinsics& cam = config_.camera;
  TwoHandFrame frame;
  frame.index = frameIndex;
  frame.timeSeconds = timeSeconds;
  for (int h = 0; h < 2; ++h) {
    GroundTruth& truth = frame.truth[static_cast<std::size_t>(h)];
    truth.pose = sharp[static_cast<std::size_t>(h)];
    hands_[static_cast<std::size_t>(h)].model->forwardKinematics(truth.pose, truth.joints3);
    for (int j = 0; j < kJointCount; ++j)
      truth.joints2[static_cast<std::size_t>(j)] =
          cam.project(truth.joints3[static_cast<std::size_t>(j)].cast<double>()).cast<float>();
  }

  rasterize(sharp, Vec2f::Zero());
  const Image<std::uint8_t> sharpIds = patchIds_;
  const PixelRect hands = boundsOf(sharpIds);
  scene_ = background_;
  if (distractors_) distractors_->paint(scene_, hands);
  for (Vec3f& px : scene_.pixels) px = px.cwiseProduct(backgroundIrradiance_);

  const std::span<const std::array<HandPose, 2>> poses =
      samples.empty() ? std::span<const std::array<HandPose, 2>>(&sharp, 1) : samples;
  const int jitters = config_.antialiasing;
  const float weight = 1.0f / static_cast<float>(poses.size() * static_cast<std::size_t>(jitters));
  radiance_ = scene_;
  for (const auto& q : poses)
    for (int j = 0; j < jitters; ++j) {
      rasterize(q, jitterOffset(j, jitters));
      addShadedHands(radiance_, scene_, weight);
    }

  occluded_.fill(0);
  paintOccluders(radiance_, occluded_, config_.occluders, hands, config_.seed, backgroundIrradiance_);
  for (int h = 0; h < 2; ++h) {
    GroundTruth& truth = frame.truth[static_cast<std::size_t>(h)];
    truth.patchIds = Image<std::uint8_t>(cam.width, cam.height);
    truth.colourIds = Image<std::uint8_t>(cam.width, cam.height);
    const int lo = h * kPatchCount;
    for (int y = 0; y < cam.height; ++y)
      for (int x = 0; x < cam.width; ++x) {
        const int id = sharpIds.at(x, y);
        const bool mine = id > lo && id <= lo + kPatchCount && !occluded_.at(x, y);
        const auto patch = static_cast<std::uint8_t>(mine ? id - lo : 0);
        truth.patchIds.at(x, y) = patch;
        truth.colourIds.at(x, y) = colourOfPatch_[static_cast<std::size_t>(h)][patch];
      }
  }
  frame.image = RgbImage(cam.width, cam.height);
  encode(radiance_, frameIndex, frame.image);
  return frame;
}

}  // namespace chromocap::sim
