#include "entry_batch.h"

#include "code_trainer.h"

namespace chromocap::dbbuild {

Result<DatabaseWriter> writeDatabase(const DatabaseMetadata& meta, const std::vector<DatabaseEntry>& entries,
                                     int codeBits, std::uint64_t seed, int threads, const Progress& progress) {
  DatabaseWriter writer(meta);
  writer.reserve(entries.size());
  for (std::size_t e = 0; e < entries.size(); ++e)
    if (Status s = writer.add(entries[e]); !s) return Status::error("entry " + std::to_string(e) + ": " + s.message());
  if (codeBits <= 0 || entries.size() < 2) return writer;
  Result<std::vector<std::byte>> bytes = writer.serialise();
  if (!bytes) return bytes.status();
  Result<DatabaseView> view = DatabaseView::open(*bytes, "database being built", Verify::HeaderOnly);
  if (!view) return view.status();
  CodeTrainingOptions training;
  training.bits = codeBits;
  training.seed = seed;
  training.threads = threads;
  Result<TrainedCodes> codes = trainCodes(*view, training, progress);
  if (!codes) return codes.status();
  if (Status s = writer.setCodes(codes->stumps, codes->stride, codes->rows); !s) return s;
  return writer;
}

}  // namespace chromocap::dbbuild
