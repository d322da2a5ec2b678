#include "database_builder.h"

#include "code_trainer.h"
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

int resolveThreads(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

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
Status addCodes(DatabaseWriter& writer, const BuildOptions& options, int threads,
                const Progress& progress) {
  Result<std::vector<std::byte>> bytes = writer.serialise();
  if (!bytes) return bytes.status();
  Result<DatabaseView> view = DatabaseView::open(*bytes, "database being built", Verify::HeaderOnly);
  if (!view) return view.status();
  CodeTrainingOptions training;
  training.bits = options.codeBits;
  training.seed = options.seed;
  training.threads = threads;
  Result<TrainedCodes> codes = trainCodes(*view, training, progress);
  if (!codes) return codes.status();
  return writer.setCodes(codes->stumps, codes->stride, codes->rows);
}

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
  std::vector<std::optional<DatabaseEntry>> entries(options.entries);
  std::atomic<std::size_t> nextEntry{0}, finished{0};
  std::mutex errorMutex;
  std::string firstError;
  auto worker = [&] {
    EntryRenderer renderer(model, garment, options.camera, options.referenceDepthMm);
    for (std::size_t e = nextEntry++; e < options.entries; e = nextEntry++) {
      HandPose q = collection[chosen[(e / perArticulation) % chosen.size()]];
      setPoseRotation(q, sampleOrientation(options.orientations, options.seed * 1000003u + e));
      Result<DatabaseEntry> entry = renderer.render(q);
      if (entry) {
        entries[e] = std::move(entry.value());
      } else {
        std::lock_guard lock(errorMutex);
        if (firstError.empty()) firstError = "entry " + std::to_string(e) + ": " + entry.message();
      }
      ++finished;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  while (progress && finished.load() < options.entries) {
    progress("rendering entries", finished.load(), options.entries);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  for (auto& t : pool) t.join();
  if (progress) progress("rendering entries", options.entries, options.entries);
  if (!firstError.empty()) return Status::error(firstError);

  DatabaseWriter writer(makeMetadata(model, garment, options));
  writer.reserve(options.entries);
  for (std::size_t e = 0; e < entries.size(); ++e)
    if (Status s = writer.add(*entries[e]); !s)
      return Status::error("entry " + std::to_string(e) + ": " + s.message());
  // A one-entry database has no neighbour pairs to learn from; it is searched exhaustively.
  if (options.codeBits > 0 && options.entries >= 2)
    if (Status s = addCodes(writer, options, threads, progress); !s) return s;
  return writer;
}

}  // namespace chromocap::dbbuild
