// The appliance's recording (issue 10 point 8; `chromocapd --record FILE`, config key
// `record`): every captured frame, as the camera delivered it, into chromocap recordings
// (platform/capture/recording.h) that replay bit for bit with `--source recording:FILE`.
//
// Size limit and rotation: when a segment reaches maxBytes it is finished (index, trailer,
// fsync, renamed into place) and the next one starts. Segment 0 is FILE itself, segment n is
// FILE with ".n" before its extension (rec.ccrec, rec.1.ccrec, rec.2.ccrec, ...); with keep > 0
// only the newest `keep` finished segments of this recorder are kept. A segment path that
// exists already (an earlier run's) is skipped, never overwritten. finish() (the appliance calls it on
// SIGTERM) completes the open segment, so a stopped recording is readable to its last frame.
// A write error (disk full) stops recording and is reported once; tracking goes on. The
// segment being written is then cut back to its last complete frame and finished there
// (RecordingWriter::salvage), so it replays up to that frame.
#pragma once

#include "chromocap/io.h"
#include "chromocap/platform/capture/recording.h"
#include "chromocap/status.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <string>

namespace chromocap::firmware {

struct RecordOptions {
  std::string path;                 // empty: no recording
  std::uint64_t maxBytes = 0;       // per segment; 0: no limit
  int keep = 0;                     // finished segments to keep; 0: all
  platform::RecordingCodec codec = platform::RecordingCodec::Deflate;
  std::string settings;             // the recording's settings text (source, camera)
};

// The path of segment `index` of a recording at `path`.
std::string recordingSegmentPath(const std::string& path, std::uint64_t index);

// Where the second camera of a two-camera session records when `record2` is not given: FILE
// with "-camera2" before its extension (rec.ccrec -> rec-camera2.ccrec, whose segments are
// rec-camera2.1.ccrec, ...). Each camera's recording replays on its own: --source
// recording:rec.ccrec --source2 recording:rec-camera2.ccrec.
std::string secondCameraRecordingPath(const std::string& path);

class RotatingRecorder {
 public:
  explicit RotatingRecorder(RecordOptions options);
  ~RotatingRecorder();  // finishes the open segment

  // Records one frame (the recording is sized by the first). Fails once with the reason
  // and then refuses every later frame (check failed()).
  Status append(const Frame& frame);
  // Completes the open segment; harmless when none is open.
  Status finish();

  bool failed() const { return failed_; }
  std::uint64_t frames() const { return frames_; }      // over all segments
  std::uint64_t segments() const { return segments_; }  // started so far
  const std::string& currentPath() const { return current_; }  // the last segment started
  const std::string& path() const { return options_.path; }    // segment 0's

 private:
  Status startSegment(const Frame& frame);
  std::uint64_t openSegmentBytes() const;

  RecordOptions options_;
  std::unique_ptr<platform::RecordingWriter> writer_;
  std::string current_;
  std::deque<std::string> finished_;
  std::uint64_t frames_ = 0, segments_ = 0;
  std::uint64_t nextIndex_ = 0;  // of the next segment's path
  bool failed_ = false;
};

}  // namespace chromocap::firmware
