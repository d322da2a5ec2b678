// DatabaseView::open: every count, offset and size is checked against the buffer before any
// section is read, in 64-bit arithmetic that cannot overflow (a + b <= n is tested as
// a <= n && b <= n - a).
#include "chromocap/checksum.h"
#include "chromocap/database.h"
#include "database/byte_io.h"
#include "database/entry_codec.h"
#include "database/metadata_codec.h"
#include "database/tiny_runs.h"

#include <array>
#include <cstring>
#include <optional>
#include <string>

namespace chromocap {

namespace fmt = dbformat;
using namespace detail;

namespace {

struct DirectoryEntry {
  std::uint32_t id = 0;
  std::uint32_t elementSize = 0;
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
  std::uint32_t checksum = 0;
};

std::string nameOf(std::uint32_t id) {
  const std::string_view n = fmt::sectionName(static_cast<fmt::SectionId>(id));
  return n == "unknown" ? "#" + std::to_string(id) : std::string(n);
}

std::string quoted(std::uint32_t id) { return "'" + nameOf(id) + "'"; }

std::uint32_t expectedElementSize(fmt::SectionId id) {
  switch (id) {
    case fmt::SectionId::kMetadata: return 1;
    case fmt::SectionId::kPoses: return fmt::pose::kRecordSize;
    case fmt::SectionId::kTiny: return 1;  // a blob of variable-length records
    case fmt::SectionId::kTinyIndex: return fmt::tiny::kIndexRecordSize;
    case fmt::SectionId::kCentroids: return fmt::centroid::kRecordSize;
    case fmt::SectionId::kStumps: return fmt::codes::kStumpRecordSize;
    case fmt::SectionId::kCodes: return 0;  // any multiple of 8
  }
  return 0;
}

bool isPerEntry(fmt::SectionId id) {
  return id == fmt::SectionId::kPoses || id == fmt::SectionId::kTinyIndex ||
         id == fmt::SectionId::kCentroids || id == fmt::SectionId::kCodes;
}

}  // namespace

class DatabaseParser {
 public:
  DatabaseParser(std::span<const std::byte> bytes, std::string source, Verify verify)
      : bytes_(bytes), verify_(verify) {
    view_.sourceName_ = std::move(source);
  }

  Result<DatabaseView> run() {
    if (Status s = checkHeader(); !s) return s;
    if (Status s = readDirectory(); !s) return s;
    if (Status s = checkSections(); !s) return s;
    if (Status s = bindSections(); !s) return s;
    return view_;
  }

 private:
  Status fail(const std::string& what) const { return Status::error(view_.sourceName_ + ": " + what); }
  std::string fileHas() const { return " but the file has " + std::to_string(bytes_.size()) + " bytes"; }

  Status checkHeader() {
    const std::size_t n = bytes_.size();
    if (n == 0) return fail("empty file");
    const std::size_t magicBytes = n < sizeof fmt::kMagic ? n : sizeof fmt::kMagic;
    if (std::memcmp(bytes_.data(), fmt::kMagic, magicBytes) != 0) return fail("not a chromocap database (bad magic)");
    if (n < fmt::kHeaderFixedSize)
      return fail("truncated: the header needs " + std::to_string(fmt::kHeaderFixedSize) + " bytes" + fileHas());
    if (reinterpret_cast<std::uintptr_t>(bytes_.data()) % 8 != 0)
      return fail("the buffer is not 8-byte aligned (map the file, or copy it to aligned memory)");
    const std::byte* h = bytes_.data();
    const std::uint32_t version = getU32(h + fmt::header::kVersion);
    if (version == 0) return fail("version 0 is not a valid format version");
    if (version > fmt::kFormatVersion)
      return fail("version " + std::to_string(version) + " is newer than this build (" +
                  std::to_string(fmt::kFormatVersion) + ")");
    if (version < fmt::kOldestReadableVersion)
      return fail("version " + std::to_string(version) + " is no longer read by this build (" +
                  std::to_string(fmt::kFormatVersion) + "): rebuild the database with `chromocap db build`");
    sectionCount_ = getU32(h + fmt::header::kSectionCount);
    if (sectionCount_ == 0 || sectionCount_ > fmt::kMaxSections)
      return fail("section count " + std::to_string(sectionCount_) + " is outside 1.." +
                  std::to_string(fmt::kMaxSections));
    headerSize_ = fmt::kHeaderFixedSize + fmt::kDirectoryEntrySize * sectionCount_;
    const std::uint32_t declared = getU32(h + fmt::header::kHeaderSize);
    if (declared != headerSize_)
      return fail("header size " + std::to_string(declared) + " does not match " + std::to_string(sectionCount_) +
                  " sections (" + std::to_string(headerSize_) + ")");
    if (n < headerSize_) return fail("truncated: the header needs " + std::to_string(headerSize_) + " bytes" + fileHas());
    std::array<std::byte, 4> zero{};
    std::uint32_t crc = crc32c(bytes_.first(fmt::header::kChecksum));
    crc = crc32c(zero, crc);
    crc = crc32c(bytes_.subspan(fmt::header::kChecksum + 4, headerSize_ - fmt::header::kChecksum - 4), crc);
    if (crc != getU32(h + fmt::header::kChecksum)) return fail("header checksum mismatch");
    if (getU32(h + fmt::header::kFlags) != 0) return fail("unsupported header flags");
    const std::uint64_t entries = getU64(h + fmt::header::kEntryCount);
    if (entries > fmt::kMaxEntries)
      return fail("entry count " + std::to_string(entries) + " exceeds the limit of " + std::to_string(fmt::kMaxEntries));
    view_.entryCount_ = static_cast<std::size_t>(entries);
    return Status::ok();
  }

  Status readDirectory() {
    std::uint64_t previousEnd = headerSize_;
    const std::uint64_t n = bytes_.size();
    for (std::uint32_t k = 0; k < sectionCount_; ++k) {
      const std::byte* d = bytes_.data() + fmt::kHeaderFixedSize + fmt::kDirectoryEntrySize * k;
      DirectoryEntry e{getU32(d + fmt::dir::kId), getU32(d + fmt::dir::kElementSize), getU64(d + fmt::dir::kOffset),
                       getU64(d + fmt::dir::kSize), getU32(d + fmt::dir::kChecksum)};
      const std::string name = "section " + quoted(e.id);
      for (std::uint32_t j = 0; j < k; ++j)
        if (dir_[j].id == e.id) return fail(name + " appears twice");
      if (e.offset % fmt::kSectionAlignment != 0)
        return fail(name + " at offset " + std::to_string(e.offset) + " is not " +
                    std::to_string(fmt::kSectionAlignment) + "-byte aligned");
      if (e.offset < previousEnd)
        return fail(name + " at offset " + std::to_string(e.offset) + " overlaps the header or the section before it");
      if (e.offset > n) return fail("truncated: " + name + " starts at " + std::to_string(e.offset) + fileHas());
      if (e.size > n - e.offset) {
        if (e.size > UINT64_MAX - e.offset)
          return fail("truncated: " + name + " claims " + std::to_string(e.size) + " bytes at offset " +
                      std::to_string(e.offset) + fileHas());
        return fail("truncated: " + name + " ends at " + std::to_string(e.offset + e.size) + fileHas());
      }
      if (e.elementSize == 0 || e.size % e.elementSize != 0)
        return fail(name + " is " + std::to_string(e.size) + " bytes, not a whole number of " +
                    std::to_string(e.elementSize) + "-byte records");
      previousEnd = e.offset + e.size;
      dir_[k] = e;
    }
    return Status::ok();
  }

  const DirectoryEntry* find(fmt::SectionId id) const {
    for (std::uint32_t k = 0; k < sectionCount_; ++k)
      if (dir_[k].id == static_cast<std::uint32_t>(id)) return &dir_[k];
    return nullptr;
  }

  std::span<const std::byte> bytesOf(const DirectoryEntry& e) const {
    return bytes_.subspan(static_cast<std::size_t>(e.offset), static_cast<std::size_t>(e.size));
  }

  Status checkSections() const {
    for (fmt::SectionId id : {fmt::SectionId::kMetadata, fmt::SectionId::kPoses, fmt::SectionId::kTinyIndex,
                              fmt::SectionId::kTiny, fmt::SectionId::kCentroids})
      if (!find(id)) return fail("missing section '" + std::string(fmt::sectionName(id)) + "'");
    if ((find(fmt::SectionId::kCodes) == nullptr) != (find(fmt::SectionId::kStumps) == nullptr))
      return fail(find(fmt::SectionId::kCodes) ? "section 'codes' without 'stumps'" : "section 'stumps' without 'codes'");
    for (std::uint32_t k = 0; k < sectionCount_; ++k) {
      const DirectoryEntry& e = dir_[k];
      const auto id = static_cast<fmt::SectionId>(e.id);
      const std::string name = "section " + quoted(e.id);
      const std::uint32_t expected = expectedElementSize(id);
      if (expected != 0 && e.elementSize != expected)
        return fail(name + " has " + std::to_string(e.elementSize) + "-byte records, this build reads " +
                    std::to_string(expected));
      if (isPerEntry(id) && e.size / e.elementSize != view_.entryCount_)
        return fail(name + " holds " + std::to_string(e.size / e.elementSize) + " records for " +
                    std::to_string(view_.entryCount_) + " entries");
      const bool small = id == fmt::SectionId::kMetadata || id == fmt::SectionId::kStumps;
      if ((small || verify_ == Verify::Full) && crc32c(bytesOf(e)) != e.checksum)
        return fail("checksum mismatch in " + name);
    }
    return Status::ok();
  }

  Status bindCodes() {
    const DirectoryEntry* codes = find(fmt::SectionId::kCodes);
    if (!codes) return Status::ok();
    const DirectoryEntry* stumps = find(fmt::SectionId::kStumps);
    const std::uint64_t bits = stumps->size / fmt::codes::kStumpRecordSize;
    if (bits == 0 || bits > UINT32_MAX) return fail("section 'stumps' holds " + std::to_string(bits) + " stumps");
    if (codes->elementSize % fmt::codes::kStrideMultiple != 0 || std::uint64_t{codes->elementSize} * 8 < bits)
      return fail("section 'codes' has rows of " + std::to_string(codes->elementSize) + " bytes, which cannot hold " +
                  std::to_string(bits) + " bits in whole 8-byte words");
    view_.codes_ = bytesOf(*codes);
    view_.stumps_ = bytesOf(*stumps);
    view_.codeBits_ = static_cast<std::uint32_t>(bits);
    view_.codeStride_ = codes->elementSize;
    for (std::uint32_t b = 0; b < view_.codeBits_; ++b)
      if (view_.stumpFeature(b) >= fmt::codes::kFeatureCount)
        return fail("stump " + std::to_string(b) + " uses feature " + std::to_string(view_.stumpFeature(b)) +
                    " of " + std::to_string(fmt::codes::kFeatureCount));
    return Status::ok();
  }

  Status bindSections() {
    if (Status s = decodeMetadata(bytesOf(*find(fmt::SectionId::kMetadata)), view_.metadata_); !s)
      return fail(s.message());
    view_.poses_ = bytesOf(*find(fmt::SectionId::kPoses));
    view_.centroids_ = bytesOf(*find(fmt::SectionId::kCentroids));
    if (Status s = bindTiny(); !s) return s;
    return bindCodes();
  }

  // The index's last end must be the blob's size (one read, so HeaderOnly stays O(1)); Full
  // also checks that the records follow each other and that every record is well formed.
  Status bindTiny() {
    view_.tinyIndex_ = bytesOf(*find(fmt::SectionId::kTinyIndex));
    view_.tiny_ = bytesOf(*find(fmt::SectionId::kTiny));
    const std::size_t n = view_.entryCount_;
    auto endOf = [this](std::size_t i) {
      return std::uint64_t{getU32(view_.tinyIndex_.data() + i * fmt::tiny::kIndexRecordSize)};
    };
    const std::uint64_t last = n == 0 ? 0 : endOf(n - 1);
    if (last != view_.tiny_.size())
      return fail("section 'tiny_index' ends at " + std::to_string(last) + " but section 'tiny' holds " +
                  std::to_string(view_.tiny_.size()) + " bytes");
    if (verify_ != Verify::Full) return Status::ok();
    std::uint64_t begin = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t end = endOf(i);
      if (end < begin + fmt::tiny::kMinRecordSize || end - begin > fmt::tiny::kMaxRecordSize)
        return fail("entry " + std::to_string(i) + ": its tiny record spans bytes " + std::to_string(begin) +
                    ".." + std::to_string(end) + " of section 'tiny', not " +
                    std::to_string(fmt::tiny::kMinRecordSize) + ".." + std::to_string(fmt::tiny::kMaxRecordSize) +
                    " bytes (section 'tiny_index')");
      if (const std::string problem = tinyRunsProblem(view_.tinyRecord(i)); !problem.empty())
        return fail("entry " + std::to_string(i) + ": malformed tiny record, " + problem);
      begin = end;
    }
    return Status::ok();
  }

  std::span<const std::byte> bytes_;
  Verify verify_;
  DatabaseView view_;
  std::uint32_t sectionCount_ = 0;
  std::uint64_t headerSize_ = 0;
  std::array<DirectoryEntry, fmt::kMaxSections> dir_{};
};

Result<DatabaseView> DatabaseView::open(std::span<const std::byte> bytes, std::string sourceName, Verify verify) {
  return DatabaseParser(bytes, std::move(sourceName), verify).run();
}

}  // namespace chromocap
