// The pose database of §4.1: entries (pose, 40x40 tiny id map, per-patch centroids for IK and
// the image geometry that recovers global position), read in place from a byte buffer — in
// practice an mmap of the file (platform/mapped_file.h). Layout: database_format.h.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/database_format.h"
#include "chromocap/status.h"
#include "chromocap/tiny_image.h"
#include "chromocap/types.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace chromocap {

// How the database was made; stored once per file.
struct DatabaseMetadata {
  float handLengthMm = 0.f;
  HandSide handSide = HandSide::kLeft;  // the model the entries were rendered with (hand_model.h)
  std::string garmentName;
  std::uint64_t garmentTableHash = 0;  // garmentTableHash() of the garment's patch -> colour table
  CameraIntrinsics renderCamera;       // the camera the entries were rendered with
  float referenceDepthMm = 0.f;        // depth of the wrist when rendering (see EntryGeometry)
  std::uint32_t tinySize = kTinySize;
  std::string builderVersion;
  std::uint64_t builderSeed = 0;
  std::string description;
};

// Identifies a garment's colouring: patchColour[p] is the colour id of patch p + 1.
std::uint64_t garmentTableHash(std::span<const std::uint8_t> patchColour);

// Where the entry's hand sat in its render (database_format.h, PoseRecord, explains how the
// tracker turns this into a global position).
struct EntryGeometry {
  Vec2f wristTiny = Vec2f::Zero();  // wrist projection, tiny pixels
  float cropHalfSize = 0.f;         // crop half-side, render pixels at the reference depth
  float wristDepthOffsetMm = 0.f;   // wrist render depth - reference depth
};

// One entry as the builder produces it. pose's translation is ignored (the geometry carries
// position); its rotation and finger angles are stored in fixed point.
struct DatabaseEntry {
  HandPose pose = HandPose::Zero();
  EntryGeometry geometry;
  TinyImage tiny;
  PatchCentroids centroids;  // tiny-image pixels
};

// What open() checks. Both check the header, the directory against the file size, the
// element sizes against the entry count, the end of the tiny index against the tiny section,
// and the checksums of the small sections (metadata, stumps). Full also checksums the
// per-entry sections and checks every tiny record's layout, which reads the whole file (36 MB
// for 100k entries, and it pages the whole mapping in);
// HeaderOnly opens in microseconds and lets the lookup page in only what it touches, at the
// price of not noticing a flipped bit inside an entry. Accessors stay memory-safe either way:
// a malformed tiny record decodes as its valid prefix and background.
enum class Verify { Full, HeaderOnly };

// A validated, non-owning view of a database in memory. Cheap to copy; the bytes must outlive
// it. Accessor indices must be < size() (checked by assert).
class DatabaseView {
 public:
  // sourceName (usually the path) prefixes every error message.
  static Result<DatabaseView> open(std::span<const std::byte> bytes, std::string sourceName,
                                   Verify verify = Verify::Full);

  std::size_t size() const { return entryCount_; }
  const DatabaseMetadata& metadata() const { return metadata_; }
  const std::string& sourceName() const { return sourceName_; }

  void tinyImage(std::size_t i, TinyImage& out) const;  // decodes the row runs
  HandPose pose(std::size_t i) const;                   // translation zero
  EntryGeometry geometry(std::size_t i) const;
  PatchCentroids centroids(std::size_t i) const;

  // §4.2 codes, absent until a builder learns them.
  bool hasCodes() const { return !codes_.empty(); }
  std::uint32_t codeBits() const { return codeBits_; }
  std::size_t codeStride() const { return codeStride_; }  // bytes per row, multiple of 8
  std::span<const std::byte> code(std::size_t i) const;
  std::uint16_t stumpFeature(std::uint32_t bit) const;
  std::int32_t stumpThreshold(std::uint32_t bit) const;

  // Raw sections for kernels (layouts in database_format.h). Each starts at a multiple of 64
  // within the file; open() requires the buffer to be 8-byte aligned (an mmap is 4096), so
  // a section is at least 8-byte aligned in memory.
  std::span<const std::byte> poseRecords() const { return poses_; }
  std::span<const std::byte> centroidRecords() const { return centroids_; }
  std::span<const std::byte> codeRows() const { return codes_; }
  // Entry i's run-length tiny record (database_format.h), clamped to the section so that a
  // corrupt index read without Verify::Full still yields bytes inside the file.
  std::span<const std::byte> tinyRecord(std::size_t i) const;

 private:
  friend class DatabaseParser;
  DatabaseView() = default;

  std::string sourceName_;
  DatabaseMetadata metadata_;
  std::size_t entryCount_ = 0;
  std::span<const std::byte> poses_, tinyIndex_, tiny_, centroids_, codes_, stumps_;
  std::uint32_t codeBits_ = 0;
  std::size_t codeStride_ = 0;
};

}  // namespace chromocap
