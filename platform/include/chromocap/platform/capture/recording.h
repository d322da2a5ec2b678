// chromocap recordings (.ccrec): a capture session — every frame with its sequence number and
// timestamp, and the camera settings as text — that replays bit-identically through the
// tracker. The byte layout is in platform/capture/recording_format.h.
//
// A recording is written to "<path>.partial" and renamed to <path> only by finish(), after
// the index and trailer are on disk, so a file that reads as a recording is complete. A crash
// (SIGKILL, SIGTERM without a handler, power loss, a full disk) leaves only the .partial
// file, which the reader refuses and recoverRecording() turns into a recording of every frame
// that reached the file (append() flushes each frame to the kernel).
#pragma once

#include "chromocap/io.h"
#include "chromocap/status.h"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace chromocap::platform {

enum class RecordingCodec : std::uint32_t { Raw = 0, Deflate = 1 };  // deflate: zlib, lossless

struct RecordingInfo {
  int width = 0;
  int height = 0;
  RecordingCodec codec = RecordingCodec::Deflate;
  std::string settings;  // free text, by convention JSON: source name, applied camera settings
};

// Rebuilds the index and trailer of an unfinished recording (`partialPath`, usually
// "<path>.partial"): scans the frame records from the start and keeps every one that is
// complete with a matching CRC, up to the first that is not (a frame cut by the crash), then
// writes `outPath` atomically. Returns the number of frames kept (0 is an error: nothing to
// replay). The header is checked as RecordingSource::open checks it.
Result<std::uint64_t> recoverRecording(const std::string& partialPath, const std::string& outPath);

class RecordingWriter {
 public:
  static Result<std::unique_ptr<RecordingWriter>> create(const std::string& path,
                                                         const RecordingInfo& info);
  ~RecordingWriter();  // without finish(): the .partial file is removed

  // Appends one frame; its size must match the recording's. Not for the hot path of a
  // deployed tracker (deflate costs time), but it allocates nothing after the first frame.
  Status append(const Frame& frame);
  // Writes the index and trailer, flushes to disk and renames into place.
  Status finish();
  // After a failed write (a full disk): cuts the .partial file back to the end of the last
  // complete frame, writes the index and trailer there and renames it into place, so the
  // recording replays up to that frame. Truncating first gives back the space the failed frame
  // took. When even that fails the .partial file is kept for recoverRecording() and the error
  // says so. On a writer that has not failed it is finish().
  Status salvage();
  std::uint64_t frames() const { return offsets_.size(); }

 private:
  RecordingWriter() = default;
  Status writeBytes(const void* data, std::size_t size);

  std::string path_, partial_;
  std::FILE* file_ = nullptr;
  RecordingInfo info_;
  std::uint64_t position_ = 0;
  std::uint64_t committed_ = 0;  // end of the last complete frame (or of the header)
  std::vector<std::uint64_t> offsets_;
  std::vector<std::uint8_t> packed_, compressed_;
  bool failed_ = false;
};

// Replays a recording: the same pixels, sequence numbers and timestamps in the same order.
class RecordingSource final : public FrameSource {
 public:
  // Checks the header, trailer and index against the file size before returning.
  static Result<std::unique_ptr<RecordingSource>> open(const std::string& path, bool loop = false);
  ~RecordingSource() override;

  // 0; kErrEndOfStream after the last frame (unless looping); kErrInvalid for a frame whose
  // checksum or size is wrong.
  int next(Frame& out, int timeoutMs) override;
  std::string name() const override { return path_; }
  std::string lastError() const override { return error_; }

  const RecordingInfo& info() const { return info_; }
  std::uint64_t frameCount() const { return offsets_.size(); }
  int seek(std::uint64_t index);  // next() then returns frame `index`

 private:
  RecordingSource() = default;

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t fileSize_ = 0;
  RecordingInfo info_;
  std::vector<std::uint64_t> offsets_;
  std::uint64_t cursor_ = 0;
  bool loop_ = false;
  RgbImage image_;
  std::vector<std::uint8_t> payload_;
  std::string error_;
};

// A pass-through source that records every frame it delivers (the appliance's --record).
class RecordingTee final : public FrameSource {
 public:
  RecordingTee(std::unique_ptr<FrameSource> inner, std::unique_ptr<RecordingWriter> writer);
  // Creates the recording at `path` on the first frame, sized by it, with the source's name
  // and applied camera settings as the settings text (JSON).
  RecordingTee(std::unique_ptr<FrameSource> inner, std::string path,
               RecordingCodec codec = RecordingCodec::Deflate);
  int next(Frame& out, int timeoutMs) override;
  std::string name() const override { return inner_->name(); }
  std::string lastError() const override { return error_.empty() ? inner_->lastError() : error_; }
  Status finish();
  // Empty unless a frame could not be recorded (tracking continues regardless).
  const std::string& recordingError() const { return error_; }

 private:
  std::unique_ptr<FrameSource> inner_;
  std::unique_ptr<RecordingWriter> writer_;
  std::string path_;
  RecordingCodec codec_ = RecordingCodec::Deflate;
  std::string error_;
};

}  // namespace chromocap::platform
