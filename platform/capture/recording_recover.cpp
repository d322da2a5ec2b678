// recoverRecording: an unfinished .ccrec (no index, no trailer) to a complete one.
#include "chromocap/platform/atomic_file.h"
#include "chromocap/platform/capture/recording.h"

#include "recording_format.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <span>
#include <vector>

namespace chromocap::platform {

namespace {

bool readAt(std::FILE* f, std::uint64_t offset, void* data, std::size_t size) {
  return fseeko(f, static_cast<off_t>(offset), SEEK_SET) == 0 && std::fread(data, 1, size, f) == size;
}

struct FileCloser {
  std::FILE* f;
  ~FileCloser() {
    if (f) std::fclose(f);
  }
};

}  // namespace

Result<std::uint64_t> recoverRecording(const std::string& partialPath, const std::string& outPath) {
  auto bad = [&](const std::string& why) { return Status::error(partialPath + ": cannot recover: " + why); };
  const FileCloser in{std::fopen(partialPath.c_str(), "rb")};
  if (!in.f) return Status::error(partialPath + ": cannot open: " + std::strerror(errno));
  if (fseeko(in.f, 0, SEEK_END) != 0) return bad("cannot seek");
  const auto fileSize = static_cast<std::uint64_t>(ftello(in.f));
  std::uint8_t header[ccrec::kHeaderBytes];
  if (fileSize < ccrec::kHeaderBytes || !readAt(in.f, 0, header, sizeof header)) return bad("no header");
  if (std::memcmp(header, ccrec::kMagic, 8) != 0) return bad("wrong magic");
  if (ccrec::get32(header + 8) != ccrec::kVersion) return bad("version " + std::to_string(ccrec::get32(header + 8)));
  const std::uint32_t width = ccrec::get32(header + 12), height = ccrec::get32(header + 16);
  const std::uint32_t codec = ccrec::get32(header + 20), settingsBytes = ccrec::get32(header + 24);
  if (!width || !height || width > ccrec::kMaxDimension || height > ccrec::kMaxDimension ||
      std::uint64_t{width} * height > ccrec::kMaxFramePixels)
    return bad("frame size " + std::to_string(width) + "x" + std::to_string(height));
  if (codec > 1) return bad("unknown codec " + std::to_string(codec));
  if (settingsBytes > ccrec::kMaxSettingsBytes || ccrec::kHeaderBytes + settingsBytes > fileSize)
    return bad("settings length");

  const std::uint64_t raw = std::uint64_t{width} * height * 3;
  const std::uint64_t maxPayload = codec == 0 ? raw : compressBound(static_cast<uLong>(raw));
  std::vector<std::uint8_t> payload;
  std::vector<std::uint64_t> offsets;
  std::uint64_t at = ccrec::kHeaderBytes + settingsBytes;
  // Stop at the first record that is not whole and intact: the process died writing it.
  while (offsets.size() < ccrec::kMaxFrames && fileSize - at >= ccrec::kFrameHeaderBytes) {
    std::uint8_t frame[ccrec::kFrameHeaderBytes];
    if (!readAt(in.f, at, frame, sizeof frame) || std::memcmp(frame, ccrec::kFrameTag, 4) != 0) break;
    const std::uint32_t bytes = ccrec::get32(frame + 4);
    if (bytes > maxPayload || (codec == 0 && bytes != raw) || bytes > fileSize - at - ccrec::kFrameHeaderBytes) break;
    payload.resize(bytes);
    if (!readAt(in.f, at + ccrec::kFrameHeaderBytes, payload.data(), bytes) ||
        crc32(0, payload.data(), static_cast<uInt>(bytes)) != ccrec::get32(frame + 24))
      break;
    offsets.push_back(at);
    at += ccrec::kFrameHeaderBytes + bytes;
  }
  if (offsets.empty()) return bad("no complete frame");

  const std::uint64_t framesEnd = at;
  std::vector<std::uint8_t> tail(ccrec::kIndexHeaderBytes + 8 * offsets.size() + ccrec::kTrailerBytes, 0);
  std::memcpy(tail.data(), ccrec::kIndexTag, 4);
  for (std::size_t i = 0; i < offsets.size(); ++i) ccrec::put64(tail.data() + 8 + 8 * i, offsets[i]);
  std::uint8_t* trailer = tail.data() + tail.size() - ccrec::kTrailerBytes;
  ccrec::put64(trailer, framesEnd);
  ccrec::put64(trailer + 8, offsets.size());
  ccrec::put32(trailer + 16, static_cast<std::uint32_t>(crc32(0, tail.data() + 8, static_cast<uInt>(8 * offsets.size()))));
  std::memcpy(trailer + 24, ccrec::kEndMagic, 8);

  Status written = writeFileAtomically(outPath, [&](const ByteSink& sink) -> Status {
    std::vector<std::uint8_t> chunk(1 << 20);
    for (std::uint64_t done = 0; done < framesEnd;) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(chunk.size(), framesEnd - done));
      if (!readAt(in.f, done, chunk.data(), n)) return Status::error(partialPath + ": read failed while recovering");
      if (Status s = sink(std::as_bytes(std::span(chunk.data(), n))); !s) return s;
      done += n;
    }
    return sink(std::as_bytes(std::span(tail)));
  });
  if (!written) return written;
  return offsets.size();
}

}  // namespace chromocap::platform
