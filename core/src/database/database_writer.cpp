#include "chromocap/database_writer.h"

#include "chromocap/checksum.h"
#include "database/byte_io.h"
#include "database/entry_codec.h"
#include "database/metadata_codec.h"
#include "database/tiny_runs.h"

#include <array>
#include <cassert>
#include <string>

namespace chromocap {

namespace fmt = dbformat;
using namespace detail;

DatabaseWriter::DatabaseWriter(DatabaseMetadata metadata) {
  // Metadata errors (an over-long string) surface from serialise(); keep the message here.
  metadataStatus_ = encodeMetadata(metadata, metadata_);
}

void DatabaseWriter::reserve(std::size_t entries) {
  poses_.reserve(entries * fmt::pose::kRecordSize);
  tiny_.reserve(entries * 256);  // a hand's record is ~210 bytes
  tinyIndex_.reserve(entries * fmt::tiny::kIndexRecordSize);
  centroids_.reserve(entries * fmt::centroid::kRecordSize);
}

Status DatabaseWriter::add(const DatabaseEntry& entry) {
  const std::string which = "entry " + std::to_string(entryCount_) + ": ";
  if (entryCount_ >= fmt::kMaxEntries) return Status::error(which + "the database is full");
  if (!codes_.empty()) return Status::error(which + "entries cannot be added after setCodes()");
  std::array<std::byte, fmt::pose::kRecordSize> pose{};
  std::array<std::byte, fmt::centroid::kRecordSize> centroids{};
  if (Status s = encodePose(entry.pose, entry.geometry, pose.data()); !s) return Status::error(which + s.message());
  for (int i = 0; i < kTinyPixels; ++i)
    if (const std::uint8_t id = entry.tiny.ids[static_cast<std::size_t>(i)]; id > kColourCount)
      return Status::error(which + "tiny image pixel " + std::to_string(i) + " has colour id " +
                           std::to_string(id) + " (max " + std::to_string(kColourCount) + ")");
  // The index holds u32 offsets; refuse the entry that would overflow them.
  if (std::uint64_t{tiny_.size()} + fmt::tiny::kMaxRecordSize > 0xFFFFFFFFull)
    return Status::error(which + "the tiny section would exceed 4 GiB");
  if (Status s = encodeCentroids(entry.centroids, centroids.data()); !s)
    return Status::error(which + s.message());
  poses_.insert(poses_.end(), pose.begin(), pose.end());
  appendTinyRuns(entry.tiny, tiny_);
  putU32(grow(tinyIndex_, fmt::tiny::kIndexRecordSize), static_cast<std::uint32_t>(tiny_.size()));
  centroids_.insert(centroids_.end(), centroids.begin(), centroids.end());
  ++entryCount_;
  return Status::ok();
}

Status DatabaseWriter::setCodes(std::span<const CodeStump> stumps, std::size_t stride,
                                std::span<const std::byte> rows) {
  const std::size_t bits = stumps.size();
  if (bits == 0) return Status::error("codes: at least one stump is needed");
  if (stride == 0 || stride % fmt::codes::kStrideMultiple != 0 || stride * 8 < bits)
    return Status::error("codes: a row stride of " + std::to_string(stride) + " bytes cannot hold " +
                         std::to_string(bits) + " bits in whole 8-byte words");
  if (rows.size() != entryCount_ * stride)
    return Status::error("codes: " + std::to_string(rows.size()) + " bytes given, " +
                         std::to_string(entryCount_) + " rows of " + std::to_string(stride) + " need " +
                         std::to_string(entryCount_ * stride));
  for (std::size_t n = 0; n < bits; ++n)
    if (stumps[n].feature >= fmt::codes::kFeatureCount)
      return Status::error("codes: stump " + std::to_string(n) + " uses feature " +
                           std::to_string(stumps[n].feature) + " of " + std::to_string(fmt::codes::kFeatureCount));
  stumps_.assign(bits * fmt::codes::kStumpRecordSize, std::byte{0});
  for (std::size_t n = 0; n < bits; ++n) {
    putU16(stumps_.data() + n * fmt::codes::kStumpRecordSize, stumps[n].feature);
    putS32(stumps_.data() + n * fmt::codes::kStumpRecordSize + 4, stumps[n].threshold);
  }
  codes_.assign(rows.begin(), rows.end());
  // Bits past the code length are defined as zero so the Hamming kernels may count whole words.
  for (std::size_t i = 0; i < entryCount_; ++i)
    for (std::size_t b = bits; b < stride * 8; ++b)
      codes_[i * stride + b / 8] &= static_cast<std::byte>(~(1u << (b % 8)));
  codeStride_ = stride;
  return Status::ok();
}

std::vector<DatabaseWriter::Section> DatabaseWriter::sections() const {
  std::vector<Section> s = {{fmt::SectionId::kMetadata, 1, &metadata_},
                            {fmt::SectionId::kPoses, fmt::pose::kRecordSize, &poses_},
                            {fmt::SectionId::kTinyIndex, fmt::tiny::kIndexRecordSize, &tinyIndex_},
                            {fmt::SectionId::kTiny, 1, &tiny_},
                            {fmt::SectionId::kCentroids, fmt::centroid::kRecordSize, &centroids_}};
  if (!codes_.empty()) {
    s.push_back({fmt::SectionId::kCodes, static_cast<std::uint32_t>(codeStride_), &codes_});
    s.push_back({fmt::SectionId::kStumps, fmt::codes::kStumpRecordSize, &stumps_});
  }
  return s;
}

std::vector<std::byte> DatabaseWriter::header(const std::vector<Section>& sections) const {
  const std::size_t headerSize = fmt::kHeaderFixedSize + fmt::kDirectoryEntrySize * sections.size();
  std::vector<std::byte> h(headerSize, std::byte{0});
  for (std::size_t k = 0; k < 8; ++k) h[k] = static_cast<std::byte>(fmt::kMagic[k]);
  putU32(h.data() + fmt::header::kVersion, fmt::kFormatVersion);
  putU32(h.data() + fmt::header::kHeaderSize, static_cast<std::uint32_t>(headerSize));
  putU64(h.data() + fmt::header::kEntryCount, entryCount_);
  putU32(h.data() + fmt::header::kSectionCount, static_cast<std::uint32_t>(sections.size()));
  std::uint64_t offset = roundUp(headerSize, fmt::kSectionAlignment);
  for (std::size_t k = 0; k < sections.size(); ++k) {
    std::byte* d = h.data() + fmt::kHeaderFixedSize + fmt::kDirectoryEntrySize * k;
    const Section& s = sections[k];
    putU32(d + fmt::dir::kId, static_cast<std::uint32_t>(s.id));
    putU32(d + fmt::dir::kElementSize, s.elementSize);
    putU64(d + fmt::dir::kOffset, offset);
    putU64(d + fmt::dir::kSize, s.bytes->size());
    putU32(d + fmt::dir::kChecksum, crc32c(*s.bytes));
    offset = roundUp(offset + s.bytes->size(), fmt::kSectionAlignment);
  }
  putU32(h.data() + fmt::header::kChecksum, crc32c(h));
  return h;
}

Status DatabaseWriter::serialise(const ByteSink& sink) const {
  if (!metadataStatus_) return metadataStatus_;
  static constexpr std::array<std::byte, fmt::kSectionAlignment> kZeros{};
  const std::vector<Section> list = sections();
  const std::vector<std::byte> h = header(list);
  if (Status s = sink(h); !s) return s;
  std::uint64_t at = h.size();
  for (const Section& section : list) {
    const std::uint64_t pad = roundUp(at, fmt::kSectionAlignment) - at;
    if (pad > 0)
      if (Status s = sink(std::span<const std::byte>(kZeros).first(pad)); !s) return s;
    if (!section.bytes->empty())
      if (Status s = sink(*section.bytes); !s) return s;
    at += pad + section.bytes->size();
  }
  return Status::ok();
}

std::size_t DatabaseWriter::serialisedSize() const {
  std::uint64_t at = fmt::kHeaderFixedSize + fmt::kDirectoryEntrySize * sections().size();
  for (const Section& section : sections()) at = roundUp(at, fmt::kSectionAlignment) + section.bytes->size();
  return at;
}

Result<std::vector<std::byte>> DatabaseWriter::serialise() const {
  std::vector<std::byte> out;
  out.reserve(serialisedSize());
  Status s = serialise([&out](std::span<const std::byte> piece) {
    out.insert(out.end(), piece.begin(), piece.end());
    return Status::ok();
  });
  if (!s) return s;
  return out;
}

std::uint64_t garmentTableHash(std::span<const std::uint8_t> patchColour) {
  return fnv1a64(std::as_bytes(patchColour));
}

std::string_view dbformat::sectionName(SectionId id) {
  switch (id) {
    case SectionId::kMetadata: return "metadata";
    case SectionId::kPoses: return "poses";
    case SectionId::kTiny: return "tiny";
    case SectionId::kCentroids: return "centroids";
    case SectionId::kCodes: return "codes";
    case SectionId::kStumps: return "stumps";
    case SectionId::kTinyIndex: return "tiny_index";
  }
  return "unknown";
}

}  // namespace chromocap
