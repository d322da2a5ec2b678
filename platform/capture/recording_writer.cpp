#include "chromocap/platform/capture/recording.h"

#include "chromocap/platform/capture/frame_source_factory.h"
#include "recording_format.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

namespace chromocap::platform {

namespace {
std::string errnoText() { return std::strerror(errno); }
}  // namespace

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::create(const std::string& path,
                                                                 const RecordingInfo& info) {
  if (info.width <= 0 || info.height <= 0 || info.width > int(ccrec::kMaxDimension) ||
      info.height > int(ccrec::kMaxDimension))
    return Status::error(path + ": recording size " + std::to_string(info.width) + "x" +
                         std::to_string(info.height) + " is invalid");
  if (info.settings.size() > ccrec::kMaxSettingsBytes)
    return Status::error(path + ": settings text is larger than 1 MiB");
  std::unique_ptr<RecordingWriter> w(new RecordingWriter());
  w->path_ = path;
  w->partial_ = path + ".partial";
  w->info_ = info;
  w->file_ = std::fopen(w->partial_.c_str(), "wb");
  if (!w->file_) return Status::error(w->partial_ + ": cannot create: " + errnoText());
  std::uint8_t header[ccrec::kHeaderBytes] = {};
  std::memcpy(header, ccrec::kMagic, 8);
  ccrec::put32(header + 8, ccrec::kVersion);
  ccrec::put32(header + 12, static_cast<std::uint32_t>(info.width));
  ccrec::put32(header + 16, static_cast<std::uint32_t>(info.height));
  ccrec::put32(header + 20, static_cast<std::uint32_t>(info.codec));
  ccrec::put32(header + 24, static_cast<std::uint32_t>(info.settings.size()));
  Status s = w->writeBytes(header, sizeof header);
  if (s) s = w->writeBytes(info.settings.data(), info.settings.size());
  if (!s) return s;
  w->committed_ = w->position_;
  const std::size_t raw = static_cast<std::size_t>(info.width) * info.height * 3;
  w->packed_.resize(raw);
  if (info.codec == RecordingCodec::Deflate) w->compressed_.resize(compressBound(static_cast<uLong>(raw)));
  return w;
}

RecordingWriter::~RecordingWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(partial_.c_str());
  }
}

Status RecordingWriter::writeBytes(const void* data, std::size_t size) {
  if (size && std::fwrite(data, 1, size, file_) != size) {
    failed_ = true;
    return Status::error(partial_ + ": write failed: " + errnoText());
  }
  position_ += size;
  return Status::ok();
}

Status RecordingWriter::append(const Frame& frame) {
  if (!file_) return Status::error(path_ + ": recording already finished");
  if (failed_) return Status::error(partial_ + ": an earlier write failed");
  if (frame.image.width != info_.width || frame.image.height != info_.height || !frame.image.data)
    return Status::error(path_ + ": frame is " + std::to_string(frame.image.width) + "x" +
                         std::to_string(frame.image.height) + ", recording is " +
                         std::to_string(info_.width) + "x" + std::to_string(info_.height));
  const std::size_t rowBytes = static_cast<std::size_t>(info_.width) * 3;
  for (int y = 0; y < info_.height; ++y)
    std::memcpy(packed_.data() + y * rowBytes, frame.image.row(y), rowBytes);
  const std::uint8_t* payload = packed_.data();
  uLongf payloadBytes = static_cast<uLongf>(packed_.size());
  if (info_.codec == RecordingCodec::Deflate) {
    payloadBytes = static_cast<uLongf>(compressed_.size());
    if (compress2(compressed_.data(), &payloadBytes, packed_.data(), static_cast<uLong>(packed_.size()), 1) != Z_OK)
      return Status::error(path_ + ": zlib could not compress a frame");
    payload = compressed_.data();
  }
  std::uint8_t header[ccrec::kFrameHeaderBytes] = {};
  std::memcpy(header, ccrec::kFrameTag, 4);
  ccrec::put32(header + 4, static_cast<std::uint32_t>(payloadBytes));
  ccrec::put64(header + 8, frame.sequence);
  ccrec::put64(header + 16, frame.timestampNs);
  ccrec::put32(header + 24, static_cast<std::uint32_t>(crc32(0, payload, static_cast<uInt>(payloadBytes))));
  const std::uint64_t offset = position_;
  Status s = writeBytes(header, sizeof header);
  if (s) s = writeBytes(payload, payloadBytes);
  // To the kernel now, so a killed process loses at most the frame being written and
  // recoverRecording() finds every earlier one (no fsync: that is finish()'s job).
  if (s && std::fflush(file_) != 0) {
    failed_ = true;
    s = Status::error(partial_ + ": write failed: " + errnoText());
  }
  if (s) {
    offsets_.push_back(offset);
    committed_ = position_;
  }
  return s;
}

namespace {

// The index and trailer of a recording whose frames start at `offsets` and end at `indexOffset`.
std::vector<std::uint8_t> indexAndTrailer(const std::vector<std::uint64_t>& offsets, std::uint64_t indexOffset) {
  std::vector<std::uint8_t> out(ccrec::kIndexHeaderBytes + 8 * offsets.size() + ccrec::kTrailerBytes, 0);
  std::memcpy(out.data(), ccrec::kIndexTag, 4);
  for (std::size_t i = 0; i < offsets.size(); ++i) ccrec::put64(out.data() + 8 + 8 * i, offsets[i]);
  std::uint8_t* trailer = out.data() + ccrec::kIndexHeaderBytes + 8 * offsets.size();
  ccrec::put64(trailer, indexOffset);
  ccrec::put64(trailer + 8, offsets.size());
  ccrec::put32(trailer + 16, static_cast<std::uint32_t>(
      crc32(0, out.data() + 8, static_cast<uInt>(ccrec::kIndexHeaderBytes - 8 + 8 * offsets.size()))));
  std::memcpy(trailer + 24, ccrec::kEndMagic, 8);
  return out;
}

}  // namespace

Status RecordingWriter::salvage() {
  if (!file_) return Status::error(path_ + ": recording already finished");
  if (!failed_) return finish();
  // stdio may still hold bytes of the frame that failed: close it on a duplicate descriptor
  // (whatever its flush manages to write lies past committed_ and is cut off below).
  const int fd = ::dup(fileno(file_));
  std::fclose(file_);
  file_ = nullptr;
  const std::string keep = "; " + partial_ + " is kept (chromocap can recover it)";
  if (fd < 0) return Status::error(partial_ + ": cannot salvage: " + errnoText() + keep);
  Status s = Status::ok();
  if (::ftruncate(fd, static_cast<off_t>(committed_)) != 0)
    s = Status::error(partial_ + ": cannot cut back to the last complete frame: " + errnoText() + keep);
  if (s) {
    const std::vector<std::uint8_t> tail = indexAndTrailer(offsets_, committed_);
    const ssize_t n = ::pwrite(fd, tail.data(), tail.size(), static_cast<off_t>(committed_));
    if (n != static_cast<ssize_t>(tail.size()))
      s = Status::error(partial_ + ": cannot write the index after the last complete frame: " +
                        (n < 0 ? errnoText() : std::string("short write")) + keep);
  }
  if (s && ::fsync(fd) != 0) s = Status::error(partial_ + ": flush failed: " + errnoText() + keep);
  ::close(fd);
  if (s && std::rename(partial_.c_str(), path_.c_str()) != 0)
    s = Status::error(path_ + ": cannot rename from " + partial_ + ": " + errnoText() + keep);
  return s;
}

Status RecordingWriter::finish() {
  if (!file_) return Status::error(path_ + ": recording already finished");
  if (failed_) return Status::error(partial_ + ": an earlier write failed; the recording is not complete");
  const std::uint64_t indexOffset = position_;
  std::vector<std::uint8_t> index(ccrec::kIndexHeaderBytes + 8 * offsets_.size(), 0);
  std::memcpy(index.data(), ccrec::kIndexTag, 4);
  for (std::size_t i = 0; i < offsets_.size(); ++i) ccrec::put64(index.data() + 8 + 8 * i, offsets_[i]);
  std::uint8_t trailer[ccrec::kTrailerBytes] = {};
  ccrec::put64(trailer, indexOffset);
  ccrec::put64(trailer + 8, offsets_.size());
  ccrec::put32(trailer + 16, static_cast<std::uint32_t>(
      crc32(0, index.data() + 8, static_cast<uInt>(index.size() - 8))));
  std::memcpy(trailer + 24, ccrec::kEndMagic, 8);
  Status s = writeBytes(index.data(), index.size());
  if (s) s = writeBytes(trailer, sizeof trailer);
  if (s && (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0))
    s = Status::error(partial_ + ": flush failed: " + errnoText());
  std::fclose(file_);
  file_ = nullptr;
  if (s && std::rename(partial_.c_str(), path_.c_str()) != 0)
    s = Status::error(path_ + ": cannot rename from " + partial_ + ": " + errnoText());
  if (!s) std::remove(partial_.c_str());
  return s;
}

RecordingTee::RecordingTee(std::unique_ptr<FrameSource> inner, std::unique_ptr<RecordingWriter> writer)
    : inner_(std::move(inner)), writer_(std::move(writer)) {}

RecordingTee::RecordingTee(std::unique_ptr<FrameSource> inner, std::string path, RecordingCodec codec)
    : inner_(std::move(inner)), path_(std::move(path)), codec_(codec) {}

namespace {

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

}  // namespace

int RecordingTee::next(Frame& out, int timeoutMs) {
  const int r = inner_->next(out, timeoutMs);
  if (r != 0) return r;
  if (!writer_ && !path_.empty() && error_.empty()) {
    const AppliedSettings* applied = appliedSettings(*inner_);
    RecordingInfo info{out.image.width, out.image.height, codec_,
                       "{\"source\":" + jsonString(inner_->name()) +
                           ",\"camera\":" + jsonString(applied ? applied->describe() : "") + "}"};
    auto created = RecordingWriter::create(path_, info);
    if (created) writer_ = std::move(created.value());
    else error_ = created.message();
  }
  if (writer_) {
    if (Status s = writer_->append(out); !s) error_ = s.message();  // recording fails, tracking goes on
  }
  return 0;
}

Status RecordingTee::finish() {
  if (!writer_) return Status::error(error_.empty() ? path_ + ": no frame was recorded" : error_);
  return writer_->finish();
}

}  // namespace chromocap::platform
