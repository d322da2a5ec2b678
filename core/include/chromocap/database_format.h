// The on-disk layout of a chromocap pose database (.chromodb), §4.1. docs/DATABASE_FORMAT.md
// is the prose version of this file; the two must agree.
//
// Everything is little-endian and encoded byte by byte, so a big-endian reader would decode the
// same values; the entry sections are arrays of fixed-size records starting on 64-byte
// boundaries, so on our (little-endian) targets a kernel may read them in place from the mmap.
// The one exception is 'tiny', variable-length run-length records found through 'tiny_index'.
//
//   File      = Header, Directory, zero padding to 64, Section, padding to 64, Section, ...
//   Header    (64 bytes)
//     0   8  magic "CHROMODB"
//     8   4  u32 format version (kFormatVersion)
//    12   4  u32 header size: 64 + 32 * section count (the directory is part of the header)
//    16   8  u64 entry count
//    24   4  u32 section count (1 .. kMaxSections)
//    28   4  u32 flags, 0
//    32   4  u32 header checksum: CRC-32C of the header bytes [0, header size) with this
//              field taken as zero
//    36  28  reserved, 0
//   Directory entry (32 bytes, one per section, in increasing offset order)
//     0   4  u32 section id (SectionId)
//     4   4  u32 element size in bytes (one record; 1 for byte blobs)
//     8   8  u64 offset from the start of the file, a multiple of 64, >= header size
//    16   8  u64 size in bytes, a multiple of the element size
//    24   4  u32 CRC-32C of the section's bytes
//    28   4  reserved, 0
//
// Per-entry sections hold exactly `entry count` records, entry i at offset i * element size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace chromocap::dbformat {

inline constexpr char kMagic[8] = {'C', 'H', 'R', 'O', 'M', 'O', 'D', 'B'};
inline constexpr std::uint32_t kFormatVersion = 2;
// Version 1 stored the tiny maps at 4 bits per pixel; this build refuses it (rebuild).
inline constexpr std::uint32_t kOldestReadableVersion = 2;
inline constexpr std::size_t kHeaderFixedSize = 64;
inline constexpr std::size_t kDirectoryEntrySize = 32;
inline constexpr std::size_t kSectionAlignment = 64;
inline constexpr std::uint32_t kMaxSections = 32;
// Neighbour indices are 32-bit; a database this large would be 80 GB of tiny images anyway.
inline constexpr std::uint64_t kMaxEntries = 0xFFFFFFFFull;

namespace header {
inline constexpr std::size_t kMagic = 0, kVersion = 8, kHeaderSize = 12, kEntryCount = 16,
                             kSectionCount = 24, kFlags = 28, kChecksum = 32;
}
namespace dir {
inline constexpr std::size_t kId = 0, kElementSize = 4, kOffset = 8, kSize = 16, kChecksum = 24;
}

enum class SectionId : std::uint32_t {
  kMetadata = 1,   // byte blob, see `meta` below
  kPoses = 2,      // PoseRecord per entry
  kTiny = 3,       // byte blob: every entry's run-length tiny image, in entry order
  kCentroids = 4,  // CentroidRecord per entry
  kCodes = 5,      // §4.2, optional: one bit-packed code row per entry
  kStumps = 6,     // §4.2, optional: one StumpRecord per code bit
  kTinyIndex = 7,  // u32 per entry: where its tiny record ends in 'tiny'
};

std::string_view sectionName(SectionId id);  // "metadata", "poses", ...; "unknown" otherwise

// Metadata blob (element size 1).
//     0 u32 tiny size (kTinySize)       4 u32 camera width      8 u32 camera height
//    12 f32 hand length, mm            16 f32 reference depth, mm (the wrist's render depth)
//    20 u32 hand side: 0 left (the thesis' glove; files written before the field was added
//           hold 0 here, reserved), 1 right (the mirrored model, hand_model.h)
//    24 f64 fx  32 f64 fy  40 f64 cx  48 f64 cy  56..95 f64 distortion k1 k2 p1 p2 k3
//    96 u64 garment table hash (fnv1a64 of the patch -> colour id table, one byte per patch)
//   104 u64 builder seed
//   112 strings, each u32 byte length + UTF-8 bytes: garment name, builder version, description
namespace meta {
inline constexpr std::size_t kTinySize = 0, kWidth = 4, kHeight = 8, kHandLength = 12,
                             kReferenceDepth = 16, kHandSide = 20, kFx = 24, kFy = 32, kCx = 40, kCy = 48,
                             kDistortion = 56, kGarmentHash = 96, kSeed = 104, kStrings = 112;
inline constexpr std::uint32_t kMaxStringBytes = 1u << 16;
}  // namespace meta

// PoseRecord (56 bytes): the entry's articulation, orientation and image geometry.
//     0  s16[20] finger angles q[6..25] in order, units of 1e-4 rad (range +-3.2767 rad)
//    40  s16[4]  orientation quaternion w, x, y, z (hand frame -> camera frame), Q14
//                (1.0 = 16384); stored with w >= 0
//    48  s16[2]  wristTiny: the wrist joint's projection in tiny-image pixels (x right, y down,
//                origin at the tiny image's top-left corner), units of 1/64 px; may lie outside
//                0..40 (range +-512 px)
//    52  u16     cropHalfSize: half the side of the square crop that was scaled to 40x40, in
//                render-camera pixels at the reference depth, units of 1/16 px (max 4095.9)
//    54  s16     wristDepthOffset: the wrist's render depth minus the reference depth, units of
//                1/16 mm (range +-2048 mm); 0 when the builder renders the wrist at the
//                reference depth
// With these the tracker recovers the global position: a query crop of half-size h at image
// centre c puts the wrist at pixel c + (wristTiny - 20) * h / 20, depth about
// (referenceDepth + wristDepthOffset) * cropHalfSize / h.
namespace pose {
inline constexpr std::size_t kRecordSize = 56;
inline constexpr std::size_t kAngles = 0, kQuaternion = 40, kWristTiny = 48, kCropHalfSize = 52,
                             kWristDepthOffset = 54;
inline constexpr float kAngleUnit = 1e-4f;        // rad
inline constexpr float kQuaternionOne = 16384.f;  // Q14
inline constexpr float kTinyPositionScale = 64.f; // units per tiny pixel
inline constexpr float kCropScale = 16.f;         // units per pixel
inline constexpr float kDepthScale = 16.f;        // units per mm
}  // namespace pose

// Tiny images (section 'tiny', a blob of element size 1): each entry's 40x40 colour-id map as
// row runs, one record after the other in entry order. Record layout (core/src/database/
// tiny_runs.h): for each row y = 0..39 either 0xFF (no glove pixel) or x0, n (first glove
// column, span to the last glove column), then run bytes (id << 4) | (length - 1) with id 0..10
// and length 1..16 that cover the n columns exactly. About 210 bytes per entry on a hand
// database (800 at 4 bits per pixel in version 1).
// Section 'tiny_index' (element size 4, one per entry): u32 end offset of entry i's record in
// 'tiny'; entry i starts where entry i - 1 ends (entry 0 at 0), and the last end is the size
// of 'tiny'.
namespace tiny {
inline constexpr std::size_t kIndexRecordSize = 4;
inline constexpr std::size_t kMinRecordSize = 40;    // 40 empty rows
inline constexpr std::size_t kMaxRecordSize = 1680;  // 40 rows of x0, n and 40 one-pixel runs
}  // namespace tiny

// CentroidRecord (60 bytes), per patch p = 0..19 (patch id p + 1):
//     0  u8[20][2] centroid x, y in tiny pixels, units of 1/4 px (0..160); 0xFF 0xFF = patch
//                  not visible in the tiny image
//    40  u8[20]    the patch's pixel count in the tiny image, saturated at 255; 0 = not visible
namespace centroid {
inline constexpr std::size_t kRecordSize = 60;
inline constexpr std::size_t kPositions = 0, kCounts = 40;
inline constexpr std::uint8_t kNotVisible = 0xFF;
inline constexpr float kScale = 4.f;
}  // namespace centroid

// Codes (§4.2): one row per entry, element size = row stride (a multiple of 8 bytes). Bit n of
// an entry's code is bit (n % 8) of byte n / 8 of its row, i.e. bit n % 64 of little-endian
// 64-bit word n / 64. Unused trailing bits are 0. The code length in bits is the number of
// stumps; a file holds both sections or neither.
// StumpRecord (8 bytes), one per code bit n: bit n = feature[featureIndex] > threshold.
//     0  u16 feature index into the §4.2 feature tensor D: (colour - 1) * 1600 + y * 40 + x
//     2  u16 reserved, 0
//     4  s32 threshold, in the fixed-point units of the feature extractor that built the codes
namespace codes {
inline constexpr std::size_t kStrideMultiple = 8;
inline constexpr std::size_t kStumpRecordSize = 8;
inline constexpr std::uint32_t kFeatureCount = 40 * 40 * 10;
}  // namespace codes

}  // namespace chromocap::dbformat
