#include "body_database.h"

#include "code_trainer.h"
#include "entry_batch.h"

#include "chromocap/code_features.h"
#include "chromocap/config.h"
#include "chromocap/pose_math.h"
#include "prng.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

namespace chromocap::dbbuild {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

using Rng = prng::Xoshiro256StarStar;


std::string bodyDescription(const BodyModel& model) {
  return std::string(kBodyDescriptionPrefix) + "arm_mm " + std::to_string(model.shape().armLengthMm) +
         " shoulders_mm " + std::to_string(model.shape().shoulderWidthMm);
}

// Facing the camera (pi about X), then turned by yaw, pitch and roll in the body frame.
Eigen::Quaternionf orientation(const BodyBuildOptions& o, std::uint64_t stream) {
  Rng rng(stream, prng::Seeding::kChainedSplitMix);
  const float yaw = rng.uniform(-o.maxYawDeg, o.maxYawDeg) * kDeg;
  const float pitch = rng.uniform(-o.maxPitchDeg, o.maxPitchDeg) * kDeg;
  const float roll = rng.uniform(-o.maxRollDeg, o.maxRollDeg) * kDeg;
  return Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float>, Vec3f::UnitX())) *
         Eigen::Quaternionf(Eigen::AngleAxisf(yaw, Vec3f::UnitY())) *
         Eigen::Quaternionf(Eigen::AngleAxisf(pitch, Vec3f::UnitX())) *
         Eigen::Quaternionf(Eigen::AngleAxisf(roll, Vec3f::UnitZ()));
}

}  // namespace

Status BodyBuildOptions::validate() const {
  if (entries < 2 || entries > 1'000'000) return Status::error("entries: must be 2..1,000,000");
  if (orientationsPerArticulation < 1) return Status::error("orientations_per_articulation: must be at least 1");
  if (candidatesPerArticulation < 1) return Status::error("candidates_per_articulation: must be at least 1");
  if (!(referenceDepthMm >= 1000.0f && referenceDepthMm <= 8000.0f))
    return Status::error("reference_depth_mm: must be within 1000..8000");
  if (!(maxYawDeg >= 0.0f && maxYawDeg <= 180.0f)) return Status::error("max_yaw_deg: must be 0..180");
  if (codeBits < 0 || codeBits > static_cast<int>(kMaxCodeBits))
    return Status::error("code_bits: must be 0.." + std::to_string(kMaxCodeBits));
  if (threads < 0) return Status::error("threads: must not be negative");
  return Status::ok();
}

std::vector<BodyPose> naturalBodyPoses(std::size_t count, std::uint64_t seed) {
  Rng rng(prng::mixSeed(seed, 0xB0D9), prng::Seeding::kChainedSplitMix);
  std::vector<BodyPose> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    BodyPose q = BodyPose::Zero();
    q[body_dof::kSpineFlex] = rng.uniform(-8.0f, 30.0f) * kDeg;
    q[body_dof::kSpineLateral] = rng.uniform(-15.0f, 15.0f) * kDeg;
    q[body_dof::kSpineTwist] = rng.uniform(-30.0f, 30.0f) * kDeg;
    q[body_dof::kNeckFlex] = rng.uniform(-15.0f, 25.0f) * kDeg;
    q[body_dof::kNeckTurn] = rng.uniform(-45.0f, 45.0f) * kDeg;
    for (int a = 0; a < 2; ++a) {
      // Half the arms raise mostly forward, half mostly sideways (a jumping jack, a reach).
      const bool sideways = rng.uniform() < 0.5;
      const float flex = sideways ? rng.uniform(-20.0f, 60.0f) : rng.uniform(-30.0f, 160.0f);
      const float abd = sideways ? rng.uniform(-5.0f, 172.0f) : rng.uniform(-15.0f, 60.0f);
      q[body_dof::arm(a, body_dof::kShoulderFlex)] = flex * kDeg;
      q[body_dof::arm(a, body_dof::kShoulderAbduction)] = abd * kDeg;
      q[body_dof::arm(a, body_dof::kShoulderTwist)] = rng.uniform(-40.0f, 78.0f) * kDeg;
      q[body_dof::arm(a, body_dof::kElbow)] = rng.uniform(0.0f, 130.0f) * kDeg;
    }
    out.push_back(q);
  }
  return out;
}

std::vector<std::size_t> lowDispersionBodySample(const BodyModel& model, const std::vector<BodyPose>& poses,
                                                 std::size_t count) {
  count = std::min(count, poses.size());
  std::vector<BodyJoints3> joints(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) model.forwardKinematics(poses[i], joints[i]);
  std::vector<float> nearest(poses.size(), std::numeric_limits<float>::infinity());
  std::vector<std::size_t> chosen;
  chosen.reserve(count);
  std::size_t next = 0;  // the first candidate seeds the set
  while (chosen.size() < count) {
    chosen.push_back(next);
    const BodyJoints3& c = joints[next];
    std::size_t far = 0;
    float farDistance = -1.0f;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      float sum = 0.0f;
      for (int j = 0; j < kBodyJointCount; ++j)
        sum += (joints[i][static_cast<std::size_t>(j)] - c[static_cast<std::size_t>(j)]).squaredNorm();
      nearest[i] = std::min(nearest[i], sum);
      if (nearest[i] > farDistance) farDistance = nearest[i], far = i;
    }
    next = far;
  }
  return chosen;
}

Result<DatabaseWriter> buildBodyDatabase(const BodyModel& model, const Garment& garment,
                                         const BodyBuildOptions& options, const Progress& progress) {
  if (Status s = options.validate(); !s) return s;
  if (garment.kind != GarmentKind::kBody)
    return Status::error("garment '" + garment.name + "' is a " + toString(garment.kind) +
                         " garment; a body database needs 'kind body'");
  const int threads = resolveThreads(options.threads);
  const auto per = static_cast<std::size_t>(options.orientationsPerArticulation);
  const std::size_t articulations = (options.entries + per - 1) / per;
  if (progress) progress("collecting natural body poses", 0, 1);
  const std::vector<BodyPose> pool = naturalBodyPoses(articulations * options.candidatesPerArticulation, options.seed);
  const std::vector<std::size_t> chosen = lowDispersionBodySample(model, pool, articulations);

  Result<std::vector<DatabaseEntry>> entries = renderEntries(
      options.entries, threads, "rendering body entries", progress,
      [&] { return BodyEntryRenderer(model, garment, options.camera, options.referenceDepthMm); },
      [&](std::size_t e) {
        BodyPose q = pool[chosen[(e / per) % chosen.size()]];
        setPoseRotation(q, orientation(options, prng::mixSeed(options.seed, 1000003u + e)));
        return q;
      });
  if (!entries) return entries.status();
  DatabaseMetadata meta;
  // The model-size field (the hand length for a glove) holds the shoulder width: a body
  // database's scale (docs/DATABASE_FORMAT.md); the description names both parameters.
  meta.handLengthMm = model.shape().shoulderWidthMm;
  meta.garmentName = garment.name;
  meta.garmentTableHash = garmentTableHash(garment.patchColour);
  meta.renderCamera = options.camera;
  meta.referenceDepthMm = options.referenceDepthMm;
  meta.builderVersion = std::string("chromocap ") + CHROMOCAP_VERSION;
  meta.builderSeed = options.seed;
  meta.description = bodyDescription(model);
  return writeDatabase(meta, *entries, options.codeBits, options.seed, threads, progress);
}

Status checkBodyDatabase(const DatabaseView& db, const Garment& garment) {
  const DatabaseMetadata& m = db.metadata();
  if (m.description.rfind(kBodyDescriptionPrefix, 0) != 0)
    return Status::error(db.sourceName() + ": not a body database (built for the hand? rebuild with "
                         "'chromocap body db build --garment shirt20.garment')");
  if (m.garmentTableHash != garmentTableHash(garment.patchColour))
    return Status::error(db.sourceName() + ": built for garment '" + m.garmentName +
                         "', whose colouring differs from '" + garment.name + "'");
  return Status::ok();
}

Result<BodyShape> bodyShapeOf(const DatabaseView& db) {
  const std::string& d = db.metadata().description;
  std::istringstream in(d.rfind(kBodyDescriptionPrefix, 0) == 0 ? d.substr(std::string(kBodyDescriptionPrefix).size()) : "");
  std::string armKey, shoulderKey;
  BodyShape shape;
  if (!(in >> armKey >> shape.armLengthMm >> shoulderKey >> shape.shoulderWidthMm) || armKey != "arm_mm" ||
      shoulderKey != "shoulders_mm")
    return Status::error(db.sourceName() + ": the description '" + d +
                         "' does not give the body's shape ('body arm_mm A shoulders_mm S')");
  if (Status s = shape.validate(); !s) return Status::error(db.sourceName() + ": " + s.message());
  return shape;
}

}  // namespace chromocap::dbbuild
