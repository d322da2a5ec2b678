// The image formation of frame_simulator.h, once for every simulator of gloved hands
// (FrameSimulator: one hand; TwoHandSimulator: two meshes z-buffered as one): the lit scene
// (background, distractors), the shaded mesh pixels accumulated over sub-frames and jitters,
// the occluders and the noisy sRGB encoding. The simulators keep the geometry (posing,
// rasterising) and the ground truth.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/mesh.h"
#include "sim/colour_space.h"
#include "sim/scene_2d.h"
#include "sim/simulation_config.h"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace chromocap::sim {

// Sub-pixel offset j of `count` from the R2 low-discrepancy sequence (Roberts 2018), centred on
// zero; (0, 0) for a single render.
Vec2f jitterOffset(int j, int count);

// The bounding box of the pixels of `ids` that are not background (empty if none).
PixelRect idBounds(const Image<std::uint8_t>& ids);

// Posed vertices projected through `camera` (distortion included); NaN behind the near plane.
void projectVertices(std::span<const Vec3f> vertices, const CameraIntrinsics& camera,
                     std::span<Vec2f> out);

// The garment's colours in linear light, in its order.
std::vector<Vec3f> linearPalette(const Garment& garment);

// Patch albedo in linear light from a garment's sRGB colours: entries offset+1..offset+kPatchCount
// of `albedo` (patch p at offset + p), mid grey for a patch without a valid colour; the patch's
// colour id goes to colourOfPatch[p].
void garmentAlbedo(const Garment& garment, std::span<Vec3f> albedo, std::size_t offset,
                   std::span<std::uint8_t, kPatchCount + 1> colourOfPatch);

class ImageFormation {
 public:
  // `config` is sanitised here; `palette` (linear) colours the distractors, if configured.
  ImageFormation(const SimulationConfig& config, std::span<const Vec3f> palette);

  // Irradiance on a surface with camera-frame normal n under the configured lights.
  Vec3f irradiance(const Vec3f& normal) const;

  // Starts an exposure: the lit scene, distractors kept clear of `hands`, is the radiance.
  void beginExposure(const PixelRect& hands);
  // Whether a distractor of the current exposure covers a pixel within `reach` pixels (in x and
  // y) of a non-background pixel of `ids` (the ground truth's "touching" frames).
  bool distractorWithin(const Image<std::uint8_t>& ids, int reach) const;
  // Adds weight * (shaded mesh - scene) at every pixel `triangles` covers, the normal
  // interpolated over the triangle; starting from beginExposure(), N calls with weight 1/N
  // leave the mean of N sub-frames. `albedo` is indexed by the mesh's patch ids (out of range: 0).
  void addShadedMesh(const Mesh& mesh, const PosedMesh& posed, std::span<const Vec2f> projected,
                     const Image<std::int32_t>& triangles, std::span<const Vec3f> albedo, float weight);
  // Paints the occluders in front of `hands` (occluded() marks them) and encodes the radiance,
  // with the noise of frame `frameIndex`, into `out` (the camera's size).
  void finishExposure(const PixelRect& hands, int frameIndex, RgbImage& out);

  const SimulationConfig& config() const { return config_; }
  const LinearImage& backgroundReflectance() const { return background_; }
  const Image<std::uint8_t>& occluded() const { return occluded_; }

 private:
  void encode(int frameIndex, RgbImage& out) const;

  SimulationConfig config_;
  LinearImage background_;
  LinearImage scene_;      // per frame: background + distractors, lit (reused buffer)
  LinearImage radiance_;   // per frame: the exposure's mean radiance (reused buffer)
  Image<std::uint8_t> occluded_;
  std::optional<Distractors> distractors_;
  Image<std::uint8_t> distractorMask_;  // per exposure: the distractors' pixels
  Vec3f backgroundIrradiance_ = Vec3f::Ones();
  SrgbEncoder encoder_;
};

}  // namespace chromocap::sim
