#include "chromocap/platform/capture/recording.h"

#include "recording_format.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>

namespace chromocap::platform {

namespace {

bool readAt(std::FILE* f, std::uint64_t offset, void* data, std::size_t size) {
  return fseeko(f, static_cast<off_t>(offset), SEEK_SET) == 0 && std::fread(data, 1, size, f) == size;
}

}  // namespace

Result<std::unique_ptr<RecordingSource>> RecordingSource::open(const std::string& path, bool loop) {
  std::unique_ptr<RecordingSource> r(new RecordingSource());
  r->path_ = path;
  r->loop_ = loop;
  r->file_ = std::fopen(path.c_str(), "rb");
  auto bad = [&](const std::string& why) { return Status::error(path + ": not a complete chromocap recording: " + why); };
  if (!r->file_) return Status::error(path + ": cannot open: " + std::strerror(errno));
  if (fseeko(r->file_, 0, SEEK_END) != 0) return bad("cannot seek");
  r->fileSize_ = static_cast<std::uint64_t>(ftello(r->file_));
  if (r->fileSize_ < ccrec::kHeaderBytes + ccrec::kIndexHeaderBytes + ccrec::kTrailerBytes) return bad("too short");

  std::uint8_t header[ccrec::kHeaderBytes];
  if (!readAt(r->file_, 0, header, sizeof header)) return bad("header unreadable");
  if (std::memcmp(header, ccrec::kMagic, 8) != 0) return bad("wrong magic");
  if (ccrec::get32(header + 8) != ccrec::kVersion)
    return bad("version " + std::to_string(ccrec::get32(header + 8)) + " (this build reads 1)");
  const std::uint32_t width = ccrec::get32(header + 12), height = ccrec::get32(header + 16);
  const std::uint32_t codec = ccrec::get32(header + 20), settingsBytes = ccrec::get32(header + 24);
  if (!width || !height || width > ccrec::kMaxDimension || height > ccrec::kMaxDimension ||
      std::uint64_t{width} * height > ccrec::kMaxFramePixels)
    return bad("frame size " + std::to_string(width) + "x" + std::to_string(height) + " (at most " +
               std::to_string(ccrec::kMaxDimension) + " a side and " + std::to_string(ccrec::kMaxFramePixels) +
               " pixels)");
  if (codec > 1) return bad("unknown codec " + std::to_string(codec));
  if (settingsBytes > ccrec::kMaxSettingsBytes || ccrec::kHeaderBytes + settingsBytes > r->fileSize_)
    return bad("settings length");
  r->info_.width = static_cast<int>(width);
  r->info_.height = static_cast<int>(height);
  r->info_.codec = static_cast<RecordingCodec>(codec);
  r->info_.settings.resize(settingsBytes);
  if (!readAt(r->file_, ccrec::kHeaderBytes, r->info_.settings.data(), settingsBytes)) return bad("settings");

  std::uint8_t trailer[ccrec::kTrailerBytes];
  if (!readAt(r->file_, r->fileSize_ - ccrec::kTrailerBytes, trailer, sizeof trailer)) return bad("trailer");
  if (std::memcmp(trailer + 24, ccrec::kEndMagic, 8) != 0) return bad("no trailer (unfinished or truncated)");
  const std::uint64_t indexOffset = ccrec::get64(trailer), count = ccrec::get64(trailer + 8);
  const std::uint64_t framesEnd = r->fileSize_ - ccrec::kTrailerBytes - ccrec::kIndexHeaderBytes;
  const std::uint64_t firstFrame = ccrec::kHeaderBytes + settingsBytes;
  if (indexOffset < firstFrame || indexOffset > framesEnd || (framesEnd - indexOffset) / 8 != count ||
      (framesEnd - indexOffset) % 8 != 0)
    return bad("index does not fit the file");
  if (count > ccrec::kMaxFrames) return bad(std::to_string(count) + " frames (at most " +
                                            std::to_string(ccrec::kMaxFrames) + ")");
  std::vector<std::uint8_t> index(ccrec::kIndexHeaderBytes + 8 * count);
  if (!readAt(r->file_, indexOffset, index.data(), index.size())) return bad("index unreadable");
  if (std::memcmp(index.data(), ccrec::kIndexTag, 4) != 0) return bad("index tag");
  if (crc32(0, index.data() + 8, static_cast<uInt>(8 * count)) != ccrec::get32(trailer + 16))
    return bad("index checksum");
  r->offsets_.resize(count);
  std::uint64_t previous = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint64_t o = ccrec::get64(index.data() + 8 + 8 * i);
    // indexOffset - o, not o + header: an offset near 2^64 must not wrap into range.
    if (o < firstFrame || o > indexOffset || indexOffset - o < ccrec::kFrameHeaderBytes || (i && o <= previous))
      return bad("frame offset " + std::to_string(i) + " out of range");
    r->offsets_[i] = previous = o;
  }
  r->image_ = RgbImage(r->info_.width, r->info_.height);
  r->payload_.reserve(compressBound(static_cast<uLong>(width) * height * 3));
  return r;
}

RecordingSource::~RecordingSource() {
  if (file_) std::fclose(file_);
}

int RecordingSource::seek(std::uint64_t index) {
  if (index > offsets_.size()) return kErrInvalid;
  cursor_ = index;
  return 0;
}

int RecordingSource::next(Frame& out, int) {
  if (cursor_ >= offsets_.size()) {
    if (!loop_ || offsets_.empty()) {
      error_ = path_ + ": end of recording";
      return kErrEndOfStream;
    }
    cursor_ = 0;
  }
  const std::uint64_t offset = offsets_[cursor_];
  const std::uint64_t end = cursor_ + 1 < offsets_.size() ? offsets_[cursor_ + 1]
                                                          : fileSize_ - ccrec::kTrailerBytes;
  const std::string where = path_ + ": frame " + std::to_string(cursor_);
  ++cursor_;
  std::uint8_t header[ccrec::kFrameHeaderBytes];
  if (!readAt(file_, offset, header, sizeof header) || std::memcmp(header, ccrec::kFrameTag, 4) != 0) {
    error_ = where + ": bad record header";
    return kErrInvalid;
  }
  const std::uint32_t bytes = ccrec::get32(header + 4);
  if (end - offset < ccrec::kFrameHeaderBytes || bytes > end - offset - ccrec::kFrameHeaderBytes ||
      bytes > payload_.capacity()) {
    error_ = where + ": payload overruns the record";
    return kErrInvalid;
  }
  payload_.resize(bytes);  // within the reserve made at open: no allocation
  if (!readAt(file_, offset + ccrec::kFrameHeaderBytes, payload_.data(), bytes) ||
      crc32(0, payload_.data(), bytes) != ccrec::get32(header + 24)) {
    error_ = where + ": checksum mismatch";
    return kErrInvalid;
  }
  const std::size_t raw = static_cast<std::size_t>(info_.width) * info_.height * 3;
  if (info_.codec == RecordingCodec::Raw) {
    if (bytes != raw) {
      error_ = where + ": raw payload has the wrong size";
      return kErrInvalid;
    }
    std::memcpy(image_.data(), payload_.data(), raw);
  } else {
    uLongf produced = static_cast<uLongf>(raw);
    if (uncompress(image_.data(), &produced, payload_.data(), bytes) != Z_OK || produced != raw) {
      error_ = where + ": deflate payload does not decode to one frame";
      return kErrInvalid;
    }
  }
  out.image = image_.view();
  out.sequence = ccrec::get64(header + 8);
  out.timestampNs = ccrec::get64(header + 16);
  return 0;
}

}  // namespace chromocap::platform
