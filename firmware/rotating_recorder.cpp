#include "rotating_recorder.h"

#include <sys/stat.h>

#include <cstdio>

namespace chromocap::firmware {

std::string recordingSegmentPath(const std::string& path, std::uint64_t index) {
  if (index == 0) return path;
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const std::string n = "." + std::to_string(index);
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == slash + 1)
    return path + n;
  return path.substr(0, dot) + n + path.substr(dot);
}

std::string secondCameraRecordingPath(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == slash + 1)
    return path + "-camera2";
  return path.substr(0, dot) + "-camera2" + path.substr(dot);
}

RotatingRecorder::RotatingRecorder(RecordOptions options) : options_(std::move(options)) {}

RotatingRecorder::~RotatingRecorder() { (void)finish(); }

std::uint64_t RotatingRecorder::openSegmentBytes() const {
  // The writer's .partial file; stdio may still hold up to one buffer (a few KiB) of it,
  // which is far below any sensible limit.
  struct stat st {};
  if (::stat((current_ + ".partial").c_str(), &st) != 0) return 0;
  return static_cast<std::uint64_t>(st.st_size);
}

Status RotatingRecorder::startSegment(const Frame& frame) {
  // Never over an earlier recording (a restart of the service, a reload): the next free index.
  struct stat st {};
  while (::stat(recordingSegmentPath(options_.path, nextIndex_).c_str(), &st) == 0) ++nextIndex_;
  current_ = recordingSegmentPath(options_.path, nextIndex_++);
  platform::RecordingInfo info{frame.image.width, frame.image.height, options_.codec, options_.settings};
  auto created = platform::RecordingWriter::create(current_, info);
  if (!created) return created.status();
  writer_ = std::move(created.value());
  ++segments_;
  return Status::ok();
}

Status RotatingRecorder::append(const Frame& frame) {
  if (failed_) return Status::error(options_.path + ": recording stopped after an earlier error");
  Status s = Status::ok();
  if (writer_ && options_.maxBytes > 0 && openSegmentBytes() >= options_.maxBytes) s = finish();
  if (s && !writer_) s = startSegment(frame);
  if (s) s = writer_->append(frame);
  if (!s) {
    failed_ = true;
    if (writer_) {
      // A full disk: the segment is kept up to its last complete frame, readable as it is.
      const std::uint64_t kept = writer_->frames();
      const Status salvaged = writer_->salvage();
      writer_.reset();
      if (salvaged && kept > 0)
        return Status::error(s.message() + "; " + current_ + " keeps its first " + std::to_string(kept) + " frames");
      if (!salvaged) return Status::error(s.message() + "; " + salvaged.message());
    }
    return s;
  }
  ++frames_;
  return s;
}

Status RotatingRecorder::finish() {
  if (!writer_) return Status::ok();
  Status s = writer_->finish();
  writer_.reset();
  if (!s) {
    failed_ = true;
    return s;
  }
  finished_.push_back(current_);
  while (options_.keep > 0 && finished_.size() > static_cast<std::size_t>(options_.keep)) {
    std::remove(finished_.front().c_str());
    finished_.pop_front();
  }
  return s;
}

}  // namespace chromocap::firmware
