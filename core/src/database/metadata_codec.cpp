#include "database/metadata_codec.h"

#include "database/byte_io.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace chromocap::detail {

namespace meta = dbformat::meta;

namespace {

Status appendString(const std::string& s, const char* field, std::vector<std::byte>& out) {
  if (s.size() > meta::kMaxStringBytes)
    return Status::error(std::string("metadata ") + field + " is longer than " +
                         std::to_string(meta::kMaxStringBytes) + " bytes");
  putU32(grow(out, 4), static_cast<std::uint32_t>(s.size()));
  std::byte* p = grow(out, s.size());
  for (std::size_t i = 0; i < s.size(); ++i) p[i] = static_cast<std::byte>(s[i]);
  return Status::ok();
}

Status readString(std::span<const std::byte> bytes, std::size_t& at, const char* field, std::string& out) {
  const std::string where = std::string("metadata: ") + field;
  if (bytes.size() - at < 4) return Status::error(where + " is cut off");
  const std::uint32_t n = getU32(bytes.data() + at);
  at += 4;
  if (n > meta::kMaxStringBytes) return Status::error(where + " claims " + std::to_string(n) + " bytes");
  if (bytes.size() - at < n) return Status::error(where + " is cut off");
  out.assign(reinterpret_cast<const char*>(bytes.data() + at), n);
  at += n;
  return Status::ok();
}

constexpr int kMaxImageSide = 16384;       // px, the render camera's width and height
constexpr double kMaxDistortion = 1e3;     // |k1..k3, p1, p2|; real lenses stay far below

// The CRC only proves the bytes are the ones written; a builder bug or a hand-edited file can
// still seal a NaN or an absurd value that the tracker would divide by (§4.1.2 scales the
// depth by referenceDepthMm; the IK's bones by handLengthMm). Generous physical bounds, so
// no real camera or glove is refused.
std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

Status checkRange(const char* field, double value, double lo, double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return Status::ok();
  return Status::error(std::string("metadata: ") + field + " is " + number(value) +
                       ", it must be a finite number within " + number(lo) + ".." + number(hi));
}

Status checkMetadata(const DatabaseMetadata& m) {
  const CameraIntrinsics& c = m.renderCamera;
  if (c.width < 1 || c.width > kMaxImageSide || c.height < 1 || c.height > kMaxImageSide)
    return Status::error("metadata: render camera size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                         " is outside 1.." + std::to_string(kMaxImageSide));
  const double w = c.width, h = c.height;
  for (Status s : {checkRange("hand length (mm)", m.handLengthMm, 50, 500),
                   checkRange("reference depth (mm)", m.referenceDepthMm, 50, 20000),
                   checkRange("render camera fx (px)", c.fx, 1e-3, 1e6),
                   checkRange("render camera fy (px)", c.fy, 1e-3, 1e6),
                   checkRange("render camera cx (px)", c.cx, -w, 2 * w),
                   checkRange("render camera cy (px)", c.cy, -h, 2 * h)})
    if (!s) return s;
  for (std::size_t k = 0; k < 5; ++k)
    if (Status s = checkRange(("render camera distortion[" + std::to_string(k) + "]").c_str(), c.distortion[k],
                              -kMaxDistortion, kMaxDistortion);
        !s)
      return s;
  return Status::ok();
}

}  // namespace

Status encodeMetadata(const DatabaseMetadata& m, std::vector<std::byte>& out) {
  out.clear();
  if (Status s = checkMetadata(m); !s) return s;
  std::byte* p = grow(out, meta::kStrings);
  putU32(p + meta::kTinySize, m.tinySize);
  putU32(p + meta::kWidth, static_cast<std::uint32_t>(m.renderCamera.width));
  putU32(p + meta::kHeight, static_cast<std::uint32_t>(m.renderCamera.height));
  putF32(p + meta::kHandLength, m.handLengthMm);
  putF32(p + meta::kReferenceDepth, m.referenceDepthMm);
  putU32(p + meta::kHandSide, static_cast<std::uint32_t>(m.handSide));
  putF64(p + meta::kFx, m.renderCamera.fx);
  putF64(p + meta::kFy, m.renderCamera.fy);
  putF64(p + meta::kCx, m.renderCamera.cx);
  putF64(p + meta::kCy, m.renderCamera.cy);
  for (std::size_t k = 0; k < 5; ++k) putF64(p + meta::kDistortion + 8 * k, m.renderCamera.distortion[k]);
  putU64(p + meta::kGarmentHash, m.garmentTableHash);
  putU64(p + meta::kSeed, m.builderSeed);
  if (Status s = appendString(m.garmentName, "garment name", out); !s) return s;
  if (Status s = appendString(m.builderVersion, "builder version", out); !s) return s;
  return appendString(m.description, "description", out);
}

Status decodeMetadata(std::span<const std::byte> bytes, DatabaseMetadata& m) {
  if (bytes.size() < meta::kStrings)
    return Status::error("metadata is " + std::to_string(bytes.size()) + " bytes, it needs at least " +
                         std::to_string(meta::kStrings));
  const std::byte* p = bytes.data();
  m.tinySize = getU32(p + meta::kTinySize);
  if (m.tinySize != kTinySize)
    return Status::error("tiny images are " + std::to_string(m.tinySize) + "x" + std::to_string(m.tinySize) +
                         ", this build uses " + std::to_string(kTinySize) + "x" + std::to_string(kTinySize));
  m.renderCamera.width = static_cast<int>(getU32(p + meta::kWidth));
  m.renderCamera.height = static_cast<int>(getU32(p + meta::kHeight));
  m.handLengthMm = getF32(p + meta::kHandLength);
  m.referenceDepthMm = getF32(p + meta::kReferenceDepth);
  const std::uint32_t side = getU32(p + meta::kHandSide);
  if (side > 1) return Status::error("metadata: hand side " + std::to_string(side) + " (0 left or 1 right)");
  m.handSide = static_cast<HandSide>(side);
  m.renderCamera.fx = getF64(p + meta::kFx);
  m.renderCamera.fy = getF64(p + meta::kFy);
  m.renderCamera.cx = getF64(p + meta::kCx);
  m.renderCamera.cy = getF64(p + meta::kCy);
  for (std::size_t k = 0; k < 5; ++k) m.renderCamera.distortion[k] = getF64(p + meta::kDistortion + 8 * k);
  m.garmentTableHash = getU64(p + meta::kGarmentHash);
  m.builderSeed = getU64(p + meta::kSeed);
  if (Status s = checkMetadata(m); !s) return s;
  std::size_t at = meta::kStrings;
  if (Status s = readString(bytes, at, "garment name", m.garmentName); !s) return s;
  if (Status s = readString(bytes, at, "builder version", m.builderVersion); !s) return s;
  return readString(bytes, at, "description", m.description);
}

}  // namespace chromocap::detail
