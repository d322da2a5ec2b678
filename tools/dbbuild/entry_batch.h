// What building a pose database does whatever the garment (§4.1, §4.2): render every entry on
// worker threads, each with a renderer of its own, then write the entries and learn the Hamming
// codes on them. The glove (database_builder.cpp) and the shirt (body_database.cpp) differ only
// in the poses and the renderer.
#pragma once

#include "parallel_for.h"

#include "chromocap/database.h"
#include "chromocap/database_writer.h"
#include "chromocap/status.h"

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace chromocap::dbbuild {

// Entry e is makeRenderer().render(poseOf(e)) (a renderer is made once per worker thread).
// The first failure names its entry.
template <class MakeRenderer, class PoseOf>
Result<std::vector<DatabaseEntry>> renderEntries(std::size_t count, int threads, const char* stage,
                                                 const Progress& progress, MakeRenderer makeRenderer,
                                                 PoseOf poseOf) {
  using Renderer = decltype(makeRenderer());
  std::vector<std::optional<Renderer>> renderers(static_cast<std::size_t>(threads));
  std::vector<std::optional<DatabaseEntry>> entries(count);
  std::mutex errorMutex;
  std::string firstError;
  parallelFor(count, threads, stage, progress, [&](int w, std::size_t e) {
    std::optional<Renderer>& renderer = renderers[static_cast<std::size_t>(w)];
    if (!renderer) renderer.emplace(makeRenderer());
    Result<DatabaseEntry> entry = renderer->render(poseOf(e));
    if (entry) {
      entries[e] = std::move(entry.value());
      return;
    }
    std::lock_guard lock(errorMutex);
    if (firstError.empty()) firstError = "entry " + std::to_string(e) + ": " + entry.message();
  });
  if (!firstError.empty()) return Status::error(firstError);
  std::vector<DatabaseEntry> out;
  out.reserve(count);
  for (std::optional<DatabaseEntry>& e : entries) out.push_back(std::move(*e));
  return out;
}

// The entries under `meta`, with codeBits-bit codes learned on them (none when codeBits is 0;
// a one-entry database has no neighbour pairs to learn from and is searched exhaustively).
Result<DatabaseWriter> writeDatabase(const DatabaseMetadata& meta, const std::vector<DatabaseEntry>& entries,
                                     int codeBits, std::uint64_t seed, int threads, const Progress& progress);

}  // namespace chromocap::dbbuild
