// Shared by the database tests: deterministic synthetic entries, an aligned byte buffer, and
// helpers that edit a serialised file and re-seal its checksums (so a test reaches the check
// behind the checksum it means to exercise).
#pragma once

#include "chromocap/checksum.h"
#include "chromocap/database_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <random>
#include <span>
#include <vector>

namespace chromocap::testing {

// Bytes at a 64-byte aligned address, as an mmap would give (std::vector only promises 8 on
// 32-bit ARM).
class AlignedBytes {
 public:
  explicit AlignedBytes(std::span<const std::byte> bytes, std::size_t shift = 0)
      : storage_(new std::byte[bytes.size() + 64 + shift]), size_(bytes.size()) {
    const auto base = reinterpret_cast<std::uintptr_t>(storage_.get());
    data_ = storage_.get() + ((64 - base % 64) % 64) + shift;
    if (!bytes.empty()) std::memcpy(data_, bytes.data(), bytes.size());
  }
  std::span<const std::byte> span() const { return {data_, size_}; }

 private:
  std::unique_ptr<std::byte[]> storage_;
  std::byte* data_;
  std::size_t size_;
};

inline DatabaseMetadata testMetadata() {
  DatabaseMetadata m;
  m.handLengthMm = 190.5f;
  m.garmentName = "wang2009";
  const std::array<std::uint8_t, kPatchCount> table = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10,
                                                       10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  m.garmentTableHash = garmentTableHash(table);
  m.renderCamera.width = 320;
  m.renderCamera.height = 240;
  m.renderCamera.fx = 301.25;
  m.renderCamera.fy = 299.75;
  m.renderCamera.cx = 159.5;
  m.renderCamera.cy = 119.5;
  m.referenceDepthMm = 500.f;
  m.builderVersion = "test 1.0";
  m.builderSeed = 0x1234'5678'9ABC'DEF0ull;
  m.description = "synthetic entries for the database tests";
  return m;
}

// Entry i of a reproducible synthetic set: blobs of colour in the tiny image, angles and
// rotation spread over their ranges, some patches invisible.
inline DatabaseEntry syntheticEntry(std::uint32_t i) {
  std::mt19937 rng(1000u + i);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  DatabaseEntry e;
  for (int k = dof::kFirstFinger; k < kDofCount; ++k) e.pose[k] = 1.5f * unit(rng);
  e.pose.segment<3>(dof::kRx) = Vec3f(unit(rng), unit(rng), unit(rng)) * 1.7f;
  e.geometry.wristTiny = Vec2f(20.f + 30.f * unit(rng), 20.f + 30.f * unit(rng));
  e.geometry.cropHalfSize = 60.f + 40.f * unit(rng);
  e.geometry.wristDepthOffsetMm = 25.f * unit(rng);
  for (int blob = 0; blob < 6; ++blob) {
    const int cx = static_cast<int>(rng() % kTinySize), cy = static_cast<int>(rng() % kTinySize);
    const int r = 2 + static_cast<int>(rng() % 7);
    const auto colour = static_cast<std::uint8_t>(1 + rng() % kColourCount);
    for (int y = 0; y < kTinySize; ++y)
      for (int x = 0; x < kTinySize; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) e.tiny.at(x, y) = colour;
  }
  for (std::size_t p = 0; p < kPatchCount; ++p) {
    if (rng() % 4 == 0) continue;  // not visible
    e.centroids.position[p] = Vec2f(20.f + 19.9f * unit(rng), 20.f + 19.9f * unit(rng));
    e.centroids.pixelCount[p] = static_cast<std::uint16_t>(1 + rng() % 400);
  }
  return e;
}

inline DatabaseWriter syntheticWriter(std::uint32_t entries) {
  DatabaseWriter w(testMetadata());
  for (std::uint32_t i = 0; i < entries; ++i) EXPECT_TRUE(w.add(syntheticEntry(i)).isOk());
  return w;
}

inline std::vector<std::byte> serialised(const DatabaseWriter& w) {
  auto bytes = w.serialise();
  EXPECT_TRUE(bytes.isOk()) << bytes.message();
  return bytes.isOk() ? std::move(bytes).value() : std::vector<std::byte>{};
}

inline std::uint32_t readU32(const std::vector<std::byte>& b, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v |= std::to_integer<std::uint32_t>(b[at + k]) << (8 * k);
  return v;
}
inline std::uint64_t readU64(const std::vector<std::byte>& b, std::size_t at) {
  return readU32(b, at) | std::uint64_t{readU32(b, at + 4)} << 32;
}
inline void writeU32(std::vector<std::byte>& b, std::size_t at, std::uint32_t v) {
  for (std::size_t k = 0; k < 4; ++k) b[at + k] = static_cast<std::byte>(v >> (8 * k));
}
inline void writeU64(std::vector<std::byte>& b, std::size_t at, std::uint64_t v) {
  writeU32(b, at, static_cast<std::uint32_t>(v));
  writeU32(b, at + 4, static_cast<std::uint32_t>(v >> 32));
}

inline std::uint32_t sectionCount(const std::vector<std::byte>& b) { return readU32(b, 24); }

// Byte offset of the directory entry of section `id`.
inline std::size_t directoryEntry(const std::vector<std::byte>& b, dbformat::SectionId id) {
  for (std::uint32_t k = 0; k < sectionCount(b); ++k)
    if (readU32(b, 64 + 32 * k) == static_cast<std::uint32_t>(id)) return 64 + 32 * k;
  ADD_FAILURE() << "no section " << static_cast<std::uint32_t>(id);
  return 0;
}
inline std::uint64_t sectionOffset(const std::vector<std::byte>& b, dbformat::SectionId id) {
  return readU64(b, directoryEntry(b, id) + 8);
}
inline std::uint64_t sectionSize(const std::vector<std::byte>& b, dbformat::SectionId id) {
  return readU64(b, directoryEntry(b, id) + 16);
}

// Recomputes the header checksum after an edit of the header or directory.
inline void resealHeader(std::vector<std::byte>& b) {
  const std::size_t headerSize = 64 + 32 * std::size_t{sectionCount(b)};
  writeU32(b, 32, 0);
  writeU32(b, 32, crc32c(std::span<const std::byte>(b).first(headerSize)));
}

// Recomputes a section's checksum (and then the header's) after an edit of its bytes.
inline void resealSection(std::vector<std::byte>& b, dbformat::SectionId id) {
  const std::size_t at = directoryEntry(b, id);
  const auto section = std::span<const std::byte>(b).subspan(readU64(b, at + 8), readU64(b, at + 16));
  writeU32(b, at + 24, crc32c(section));
  resealHeader(b);
}

// A view together with the aligned copy of the bytes it reads.
struct OpenedDatabase {
  std::unique_ptr<AlignedBytes> bytes;
  Result<DatabaseView> view = Status::error("not opened");
};

inline OpenedDatabase openBytes(const std::vector<std::byte>& b, Verify verify = Verify::Full) {
  auto copy = std::make_unique<AlignedBytes>(b);
  Result<DatabaseView> view = DatabaseView::open(copy->span(), "db.chromodb", verify);
  return {std::move(copy), std::move(view)};
}

}  // namespace chromocap::testing
