// The body database (§4.1 adapted to the shirt of ch. 6): natural upper-body articulations ->
// greedy farthest-point (low-dispersion) selection under RMS joint distance (§4.1.1) ->
// orientations around facing a camera -> rendered by the core rasterizer, cropped by
// meanShiftCrop and normalised by normaliseToTiny exactly as the tracker's queries -> the §4.2
// codes learned by the same trainer as the hand's. The file is the hand's format
// (database_format.h): the body pose rides in the same record (body_model.h's layout), the
// pelvis plays the wrist's part in the entry geometry, the garment hash names the shirt.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/camera.h"
#include "chromocap/database.h"
#include "chromocap/database_writer.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/rasterizer.h"
#include "chromocap/status.h"
#include "entry_renderer.h"
#include "natural_poses.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace chromocap::dbbuild {

inline constexpr const char* kBodyDescriptionPrefix = "body ";

struct BodyBuildOptions {
  std::size_t entries = 5000;
  int orientationsPerArticulation = 8;
  std::size_t candidatesPerArticulation = 6;
  float referenceDepthMm = 3000.0f;  // §6.1.2: the subject about 3 m from the cameras
  float maxYawDeg = 65.0f;           // turned away from the camera, either way
  float maxPitchDeg = 12.0f, maxRollDeg = 8.0f;
  CameraIntrinsics camera;           // 640x480
  std::uint64_t seed = 1;
  int threads = 0;
  int codeBits = 192;
  Status validate() const;  // names the field
};

// Natural upper-body articulations (root zero): arms anywhere in a comfortable envelope
// (forward and sideways raises up to overhead, elbows 0..130 degrees, moderate twist), a
// little spine bend and twist, head turns. Deterministic from the seed.
std::vector<BodyPose> naturalBodyPoses(std::size_t count, std::uint64_t seed);

// §4.1.1: greedy farthest-point selection of `count` of `poses` under the RMS distance of the
// body-frame joints. Returns indices into poses.
std::vector<std::size_t> lowDispersionBodySample(const BodyModel& model, const std::vector<BodyPose>& poses,
                                                 std::size_t count);

// One body entry: the body placed with its mean vertex on the optical axis at the reference
// depth, then the hand entry's recipe (entry_renderer.h: tiny image, patch centroids, geometry
// with the pelvis for the wrist).
using BodyEntryRenderer = ModelEntryRenderer<BodyModel>;

Result<DatabaseWriter> buildBodyDatabase(const BodyModel& model, const Garment& garment,
                                         const BodyBuildOptions& options, const Progress& progress = {});

// A database made by buildBodyDatabase for this garment, or an error naming what differs.
Status checkBodyDatabase(const DatabaseView& db, const Garment& garment);
// The arm length and shoulder width the database was rendered with (its description, written
// by the builder); the error names the file when the description does not carry a valid shape.
Result<BodyShape> bodyShapeOf(const DatabaseView& db);

}  // namespace chromocap::dbbuild
