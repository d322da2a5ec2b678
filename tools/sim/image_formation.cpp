// frame_simulator.h's image formation, shared by the one- and two-hand simulators.
#include "sim/image_formation.h"

#include "chromocap/rasterizer.h"
#include "sim/random.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace chromocap::sim {

Vec2f jitterOffset(int j, int count) {
  if (count <= 1) return Vec2f::Zero();
  constexpr double kA1 = 0.7548776662466927, kA2 = 0.5698402909980532;
  const double u = std::fmod(0.5 + kA1 * j, 1.0), v = std::fmod(0.5 + kA2 * j, 1.0);
  return {static_cast<float>(u - 0.5), static_cast<float>(v - 0.5)};
}

PixelRect idBounds(const Image<std::uint8_t>& ids) {
  PixelRect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      if (ids.at(x, y) == kBackground) continue;
      r.x0 = std::min(r.x0, static_cast<float>(x)), r.x1 = std::max(r.x1, static_cast<float>(x));
      r.y0 = std::min(r.y0, static_cast<float>(y)), r.y1 = std::max(r.y1, static_cast<float>(y));
    }
  }
  return r.empty() ? PixelRect{} : r;
}

void projectVertices(std::span<const Vec3f> vertices, const CameraIntrinsics& camera,
                     std::span<Vec2f> out) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec3f& v = vertices[i];
    out[i] = v.z() >= kNearPlaneMm ? Vec2f(camera.project(v.cast<double>()).cast<float>())
                                   : Vec2f::Constant(std::numeric_limits<float>::quiet_NaN());
  }
}

std::vector<Vec3f> linearPalette(const Garment& garment) {
  std::vector<Vec3f> palette;
  for (const auto& rgb : garment.albedo) palette.push_back(srgb8ToLinear(rgb));
  return palette;
}

void garmentAlbedo(const Garment& garment, std::span<Vec3f> albedo, std::size_t offset,
                   std::span<std::uint8_t, kPatchCount + 1> colourOfPatch) {
  for (int p = 1; p <= kPatchCount; ++p) {
    const std::uint8_t colour = garment.patchColour[static_cast<std::size_t>(p - 1)];
    colourOfPatch[static_cast<std::size_t>(p)] = colour;
    albedo[offset + static_cast<std::size_t>(p)] =
        colour >= 1 && colour <= kColourCount ? srgb8ToLinear(garment.albedo[colour - 1u])
                                              : Vec3f::Constant(0.5f);
  }
}

ImageFormation::ImageFormation(const SimulationConfig& config, std::span<const Vec3f> palette)
    : config_(sanitised(config)),
      background_(makeBackground(config_.background, config_.camera.width, config_.camera.height,
                                 config_.seed)),
      occluded_(config_.camera.width, config_.camera.height) {
  if (config_.distractors) {
    distractors_.emplace(config_.camera.width, config_.camera.height, config_.seed, palette,
                         config_.distractorPlacement);
    distractorMask_ = Image<std::uint8_t>(config_.camera.width, config_.camera.height);
  }
  backgroundIrradiance_ = irradiance(Vec3f(0, 0, -1));
}

Vec3f ImageFormation::irradiance(const Vec3f& normal) const {
  Vec3f e = config_.ambient;
  for (const Light& l : config_.lights) {
    e += l.colour * (l.intensity * std::max(0.0f, normal.dot(l.direction)));
  }
  return e;
}

void ImageFormation::beginExposure(const PixelRect& hands) {
  scene_ = background_;
  if (distractors_) {
    distractorMask_.fill(0);
    distractors_->paint(scene_, hands, &distractorMask_);
  }
  for (Vec3f& px : scene_.pixels) px = px.cwiseProduct(backgroundIrradiance_);
  radiance_ = scene_;
}

bool ImageFormation::distractorWithin(const Image<std::uint8_t>& ids, int reach) const {
  if (!distractors_) return false;
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      if (ids.at(x, y) == kBackground) continue;
      for (int v = std::max(y - reach, 0); v <= std::min(y + reach, ids.height() - 1); ++v)
        for (int u = std::max(x - reach, 0); u <= std::min(x + reach, ids.width() - 1); ++u)
          if (distractorMask_.at(u, v)) return true;
    }
  }
  return false;
}

void ImageFormation::addShadedMesh(const Mesh& mesh, const PosedMesh& posed,
                                   std::span<const Vec2f> projected,
                                   const Image<std::int32_t>& triangles,
                                   std::span<const Vec3f> albedo, float weight) {
  for (int y = 0; y < triangles.height(); ++y) {
    for (int x = 0; x < triangles.width(); ++x) {
      const std::int32_t t = triangles.at(x, y);
      if (t == kNoTriangle) continue;
      const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
      const Vec2f& a = projected[tri[0]];
      const Vec2f& b = projected[tri[1]];
      const Vec2f& c = projected[tri[2]];
      const Vec2f p(static_cast<float>(x), static_cast<float>(y));
      // Screen-space barycentrics: the triangles are small, perspective error is negligible.
      const float area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      Vec3f n = posed.normals[tri[0]];
      if (std::abs(area) > 1e-6f) {
        const float wb = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
        const float wc = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        const float wa = 1.0f - wb - wc;
        const Vec3f blended = wa * posed.normals[tri[0]] + wb * posed.normals[tri[1]] + wc * posed.normals[tri[2]];
        if (blended.norm() > 1e-6f) n = blended.normalized();
      }
      const std::uint8_t patch = mesh.trianglePatch[static_cast<std::size_t>(t)];
      const Vec3f radiance = albedo[patch < albedo.size() ? patch : 0].cwiseProduct(irradiance(n));
      radiance_.at(x, y) += weight * (radiance - scene_.at(x, y));
    }
  }
}

void ImageFormation::finishExposure(const PixelRect& hands, int frameIndex, RgbImage& out) {
  occluded_.fill(0);
  paintOccluders(radiance_, occluded_, config_.occluders, hands, config_.seed, backgroundIrradiance_);
  out = RgbImage(config_.camera.width, config_.camera.height);
  encode(frameIndex, out);
}

void ImageFormation::encode(int frameIndex, RgbImage& out) const {
  Rng rng(mixSeed(config_.seed, static_cast<std::uint64_t>(frameIndex) * 2 + 1));
  const float read2 = config_.noiseSigma * config_.noiseSigma;
  const bool noisy = read2 > 0.0f || config_.shotNoise > 0.0f;
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) {
      const Vec3f& l = radiance_.at(x, y);
      std::uint8_t* px = out.pixel(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        float v = encoder_.encode255(l[ch]);
        if (noisy) v += std::sqrt(read2 + config_.shotNoise * v) * rng.gaussian();
        px[ch] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
}

}  // namespace chromocap::sim
