// Builds a pose database file (database_format.h) in memory and serialises it. Entries are
// encoded to fixed point as they are added, so the writer holds about 350 bytes per entry.
// Output is deterministic: the same metadata and entries give the same bytes.
#pragma once

#include "chromocap/database.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace chromocap {

// Receives the file in order, piece by piece. A non-ok Status aborts the serialisation.
using ByteSink = std::function<Status(std::span<const std::byte>)>;

// One learned §4.2 weak classifier: code bit = feature[feature] > threshold.
struct CodeStump {
  std::uint16_t feature = 0;  // (colour - 1) * 1600 + y * 40 + x
  std::int32_t threshold = 0;
};

class DatabaseWriter {
 public:
  explicit DatabaseWriter(DatabaseMetadata metadata);

  void reserve(std::size_t entries);
  // Refuses (and does not add) an entry whose values do not fit the fixed-point ranges of
  // database_format.h, or whose tiny ids exceed kColourCount; the message names the field.
  Status add(const DatabaseEntry& entry);
  std::size_t size() const { return entryCount_; }

  // §4.2: one row of `stride` bytes per entry (stride a multiple of 8, >= ceil(bits / 8)),
  // bits = stumps.size(). Call after the last add(); rows.size() must be size() * stride.
  Status setCodes(std::span<const CodeStump> stumps, std::size_t stride,
                  std::span<const std::byte> rows);

  // Fails only if the metadata could not be encoded (a string over 64 KiB) or the sink fails.
  Result<std::vector<std::byte>> serialise() const;
  Status serialise(const ByteSink& sink) const;
  std::size_t serialisedSize() const;

 private:
  struct Section {
    dbformat::SectionId id;
    std::uint32_t elementSize;
    const std::vector<std::byte>* bytes;
  };
  std::vector<Section> sections() const;
  std::vector<std::byte> header(const std::vector<Section>& sections) const;

  std::vector<std::byte> metadata_, poses_, tinyIndex_, tiny_, centroids_, codes_, stumps_;
  std::size_t entryCount_ = 0;
  std::size_t codeStride_ = 0;
  Status metadataStatus_ = Status::ok();
};

}  // namespace chromocap
