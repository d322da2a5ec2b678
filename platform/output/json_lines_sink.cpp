#include "chromocap/platform/output/json_lines_sink.h"

#include "chromocap/platform/output/body_json.h"
#include "chromocap/platform/output/pose_json.h"
#include "unique_fd.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace chromocap::platform {

Result<std::unique_ptr<JsonLinesSink>> JsonLinesSink::open(const std::string& path) {
  if (path.empty()) {
    return Result<std::unique_ptr<JsonLinesSink>>::error("json: path: empty (use json:- for stdout)");
  }
  if (path == "-") return std::unique_ptr<JsonLinesSink>(new JsonLinesSink(1, false, "stdout"));
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    return Result<std::unique_ptr<JsonLinesSink>>::error(errnoMessage("json: open " + path, errno));
  }
  return std::unique_ptr<JsonLinesSink>(new JsonLinesSink(fd, true, path));
}

JsonLinesSink::~JsonLinesSink() {
  if (owned_) ::close(fd_);
}

int JsonLinesSink::publish(const TrackedPose& pose) {
  line_.clear();  // keeps its capacity: no allocation after the first frame
  appendPoseJson(pose, line_);
  return writeLine();
}

int JsonLinesSink::publishBody(const TrackedBody& body) {
  line_.clear();
  appendBodyJson(body, line_);
  return writeLine();
}

int JsonLinesSink::writeLine() {
  line_ += '\n';
  std::size_t done = 0;
  while (done < line_.size()) {
    const ssize_t n = ::write(fd_, line_.data() + done, line_.size() - done);
    if (n < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      lastError_ = errnoMessage("json: write " + path_, err);
      return -err;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace chromocap::platform
