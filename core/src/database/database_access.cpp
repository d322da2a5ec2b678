// DatabaseView accessors: decode one entry's records from the validated sections.
#include "chromocap/database.h"
#include "database/byte_io.h"
#include "database/entry_codec.h"
#include "database/tiny_runs.h"

#include <algorithm>
#include <cassert>

namespace chromocap {

namespace fmt = dbformat;

void DatabaseView::tinyImage(std::size_t i, TinyImage& out) const {
  detail::decodeTinyRuns(tinyRecord(i), out);
}

std::span<const std::byte> DatabaseView::tinyRecord(std::size_t i) const {
  assert(i < entryCount_);
  const std::byte* index = tinyIndex_.data();
  const std::size_t size = tiny_.size();
  const std::size_t end = std::min<std::size_t>(detail::getU32(index + i * fmt::tiny::kIndexRecordSize), size);
  const std::size_t begin =
      i == 0 ? 0 : std::min<std::size_t>(detail::getU32(index + (i - 1) * fmt::tiny::kIndexRecordSize), end);
  return tiny_.subspan(begin, end - begin);
}

HandPose DatabaseView::pose(std::size_t i) const {
  assert(i < entryCount_);
  return detail::decodePose(poses_.data() + i * fmt::pose::kRecordSize);
}

EntryGeometry DatabaseView::geometry(std::size_t i) const {
  assert(i < entryCount_);
  return detail::decodeGeometry(poses_.data() + i * fmt::pose::kRecordSize);
}

PatchCentroids DatabaseView::centroids(std::size_t i) const {
  assert(i < entryCount_);
  return detail::decodeCentroids(centroids_.data() + i * fmt::centroid::kRecordSize);
}

std::span<const std::byte> DatabaseView::code(std::size_t i) const {
  assert(hasCodes() && i < entryCount_);
  return codes_.subspan(i * codeStride_, codeStride_);
}

std::uint16_t DatabaseView::stumpFeature(std::uint32_t bit) const {
  assert(bit < codeBits_);
  return detail::getU16(stumps_.data() + std::size_t{bit} * fmt::codes::kStumpRecordSize);
}

std::int32_t DatabaseView::stumpThreshold(std::uint32_t bit) const {
  assert(bit < codeBits_);
  return detail::getS32(stumps_.data() + std::size_t{bit} * fmt::codes::kStumpRecordSize + 4);
}

}  // namespace chromocap
