#include "sim/body_simulator.h"

#include "sim/random.h"
#include "sim/scene_2d.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chromocap::sim {

StereoRig standardStereoRig() {
  StereoRig rig;
  const float angle = std::atan2(1000.0f, 3000.0f);
  for (int v = 0; v < kBodyViews; ++v) {
    const float side = v == 0 ? -1.0f : 1.0f;  // view 0 on the left
    Eigen::Isometry3f cameraToStage = Eigen::Isometry3f::Identity();
    cameraToStage.translation() = Vec3f(side * 1000.0f, 0.0f, 0.0f);
    cameraToStage.linear() = Eigen::AngleAxisf(-side * angle, Vec3f::UnitY()).toRotationMatrix();
    rig.stageToCamera[static_cast<std::size_t>(v)] = cameraToStage.inverse();
  }
  return rig;
}

BodySimulator::BodySimulator(const BodyModel& model, const Garment& garment, BodySimulationConfig config)
    : model_(model),
      config_(std::move(config)),
      rasterizer_(config_.rig.cameras[0].width, config_.rig.cameras[0].height,
                  static_cast<int>(model.mesh().vertices.size())) {
  config_.view1DelaySeconds = std::clamp(config_.view1DelaySeconds, 0.0, 0.05);
  albedo_[0] = Vec3f(0.55f, 0.36f, 0.27f);  // skin
  for (int p = 1; p <= kPatchCount; ++p) {
    const std::uint8_t c = garment.patchColour[static_cast<std::size_t>(p - 1)];
    colourOfPatch_[static_cast<std::size_t>(p)] = c;
    albedo_[static_cast<std::size_t>(p)] = srgb8ToLinear(garment.albedo[c - 1u]);
  }
  for (int v = 0; v < kBodyViews; ++v) {
    const CameraIntrinsics& cam = config_.rig.cameras[static_cast<std::size_t>(v)];
    background_[static_cast<std::size_t>(v)] =
        makeBackground(config_.background, cam.width, cam.height, mixSeed(config_.seed, 17u + static_cast<std::uint64_t>(v)));
  }
}

Vec3f BodySimulator::irradiance(const Vec3f& n, double seconds) const {
  Vec3f e = config_.ambient + config_.key.colour * config_.key.intensity *
                                  std::max(0.0f, n.dot(config_.key.direction));
  if (config_.lamp) {
    const double phase = 2.0 * std::numbers::pi * seconds / config_.lampPeriodSeconds;
    const float level = config_.lampIntensity * static_cast<float>(0.5 - 0.5 * std::cos(phase));
    const Vec3f dir = Vec3f(0.6f, -0.3f, -1.0f).normalized();
    e += config_.lampColour * level * (0.5f + 0.5f * std::max(0.0f, n.dot(dir)));
  }
  return e;
}

BodyFrame BodySimulator::renderPoses(const std::array<BodyPose, kBodyViews>& poses, int index,
                                     double seconds) {
  BodyFrame frame;
  frame.index = index;
  frame.timeSeconds = seconds;
  frame.pose = poses[0];
  model_.forwardKinematics(poses[0], frame.joints3);
  for (int v = 0; v < kBodyViews; ++v) {
    const auto k = static_cast<std::size_t>(v);
    renderView(v, poses[k], seconds, frame.images[k], frame.views[k], index);
    for (int j = 0; j < kBodyJointCount; ++j) {
      const auto jk = static_cast<std::size_t>(j);
      const Vec3f c = config_.rig.stageToCamera[k] * frame.joints3[jk];
      frame.views[k].joints2[jk] = config_.rig.cameras[k].project(c.cast<double>()).cast<float>();
    }
  }
  return frame;
}

void BodySimulator::renderView(int view, const BodyPose& stagePose, double seconds, RgbImage& out,
                               BodyViewTruth& truth, int index) {
  const auto k = static_cast<std::size_t>(view);
  const CameraIntrinsics& cam = config_.rig.cameras[k];
  model_.pose(transformBodyPose(stagePose, config_.rig.stageToCamera[k]), posed_);
  if (patchIds_.width() != cam.width || patchIds_.height() != cam.height) {
    patchIds_ = Image<std::uint8_t>(cam.width, cam.height);
    triangles_ = Image<std::int32_t>(cam.width, cam.height);
  }
  rasterizer_.render(model_.mesh(), posed_, cam, {patchIds_.view(), triangles_.view(), {}});
  truth.patchIds = patchIds_;
  truth.colourIds = Image<std::uint8_t>(cam.width, cam.height);
  out = RgbImage(cam.width, cam.height);

  const Mesh& mesh = model_.mesh();
  const Vec3f backgroundLight = irradiance(Vec3f(0, 0, -1), seconds);
  Rng rng(mixSeed(config_.seed, static_cast<std::uint64_t>(index) * 4 + k + 1));
  const float read2 = config_.noiseSigma * config_.noiseSigma;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const std::uint8_t patch = patchIds_.at(x, y);
      truth.colourIds.at(x, y) = colourOfPatch_[patch];
      const std::int32_t t = triangles_.at(x, y);
      Vec3f radiance;
      if (t == kNoTriangle) {
        radiance = background_[k].at(x, y).cwiseProduct(backgroundLight);
      } else {
        const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
        // Flat shading by the triangle's mean vertex normal (the tubes are finely divided).
        const Vec3f n = (posed_.normals[tri[0]] + posed_.normals[tri[1]] + posed_.normals[tri[2]]).normalized();
        radiance = albedo_[mesh.trianglePatch[static_cast<std::size_t>(t)]].cwiseProduct(irradiance(n, seconds));
      }
      std::uint8_t* px = out.pixel(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        float value = encoder_.encode255(radiance[ch]);
        value += std::sqrt(read2 + config_.shotNoise * value) * rng.gaussian();
        px[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
      }
    }
  }
}

}  // namespace chromocap::sim
