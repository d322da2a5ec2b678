#include "database_builder.h"

#include "code_trainer.h"
#include "entry_batch.h"
#include "entry_renderer.h"

#include "chromocap/pose_math.h"
#include "chromocap/code_features.h"
#include "chromocap/config.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace chromocap::dbbuild {

Status BuildOptions::validate() const {
  if (entries == 0) return Status::error("entries: must be at least 1");
  if (entries > 2'000'000) return Status::error("entries: at most 2,000,000");
  if (orientationsPerArticulation < 1)
    return Status::error("orientations_per_articulation: must be at least 1");
  if (candidatesPerArticulation < 1)
    return Status::error("candidates_per_articulation: must be at least 1");
  if (!(referenceDepthMm > 100.0f && referenceDepthMm < 5000.0f))
    return Status::error("reference_depth_mm: must be within 100..5000");
  if (camera.width < 64 || camera.height < 64)
    return Status::error("camera: render size must be at least 64x64");
  if (threads < 0) return Status::error("threads: must not be negative");
  if (codeBits < 0 || codeBits > static_cast<int>(kMaxCodeBits))
    return Status::error("code_bits: " + std::to_string(codeBits) + " is outside 0.." +
                         std::to_string(kMaxCodeBits));
  return orientations.validate();
}

namespace {


DatabaseMetadata makeMetadata(const HandModel& model, const Garment& garment,
                              const BuildOptions& options) {
  DatabaseMetadata m;
  m.handLengthMm = model.handLengthMm();
  m.handSide = model.side();
  m.garmentName = garment.name;
  m.garmentTableHash = garmentTableHash(garment.patchColour);
  m.renderCamera = options.camera;
  m.referenceDepthMm = options.referenceDepthMm;
  m.builderVersion = std::string("chromocap ") + CHROMOCAP_VERSION;
  m.builderSeed = options.seed;
  m.description = options.description;
  return m;
}

// §4.2: learns the codes on the finished entries (read back through a view of the serialised
// file, so training sees exactly what the tracker will) and stores stumps and rows.

}  // namespace

Result<DatabaseWriter> buildDatabase(const HandModel& model, const Garment& garment,
                                     const BuildOptions& options, const Progress& progress) {
  if (Status s = options.validate(); !s) return s;
  const int threads = resolveThreads(options.threads);
  const std::size_t perArticulation = static_cast<std::size_t>(options.orientationsPerArticulation);
  const std::size_t articulations = (options.entries + perArticulation - 1) / perArticulation;

  if (progress) progress("collecting natural poses", 0, 1);
  const std::vector<HandPose> collection = naturalPoseCollection(
      model, std::max(articulations * options.candidatesPerArticulation, articulations), options.seed);
  const std::vector<std::size_t> chosen =
      lowDispersionSample(model, collection, articulations, libraryPoseCount(), threads, progress);

  // Entry e renders articulation e / perArticulation at orientation e of the sequence.
  Result<std::vector<DatabaseEntry>> entries = renderEntries(
      options.entries, threads, "rendering entries", progress,
      [&] { return EntryRenderer(model, garment, options.camera, options.referenceDepthMm); },
      [&](std::size_t e) {
        HandPose q = collection[chosen[(e / perArticulation) % chosen.size()]];
        setPoseRotation(q, sampleOrientation(options.orientations, options.seed * 1000003u + e));
        return q;
      });
  if (!entries) return entries.status();
  return writeDatabase(makeMetadata(model, garment, options), *entries, options.codeBits, options.seed, threads,
                       progress);
}

}  // namespace chromocap::dbbuild
