#include "chromocap/platform/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace chromocap::platform {

namespace {

std::string failure(const std::string& path, const char* what, int error) {
  return path + ": " + what + ": " + std::strerror(error);
}

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

Status writeAll(int fd, const std::string& temp, std::span<const std::byte> bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Status::error(failure(temp, "write failed", errno));
    bytes = bytes.subspan(static_cast<std::size_t>(n));
  }
  return Status::ok();
}

// Writes and syncs the temporary file; the caller removes it if this fails.
Status fillTemp(int fd, const std::string& temp, const ContentProducer& produce) {
  const ByteSink sink = [fd, &temp](std::span<const std::byte> piece) { return writeAll(fd, temp, piece); };
  if (Status s = produce(sink); !s) return s;
  if (::fsync(fd) != 0) return Status::error(failure(temp, "fsync failed", errno));
  return Status::ok();
}

}  // namespace

Status writeFileAtomically(const std::string& path, const ContentProducer& produce) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Status::error(failure(temp, "cannot create", errno));
  Status s = fillTemp(fd, temp, produce);
  if (::close(fd) != 0 && s) s = Status::error(failure(temp, "close failed", errno));
  if (s && ::rename(temp.c_str(), path.c_str()) != 0)
    s = Status::error(failure(path, ("cannot rename from " + temp).c_str(), errno));
  if (!s) {
    ::unlink(temp.c_str());
    return s;
  }
  // The data is safe; this makes the new name durable too.
  const std::string dir = directoryOf(path);
  const int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirFd < 0) return Status::error(failure(dir, "cannot open directory to sync it", errno));
  const int synced = ::fsync(dirFd);
  const int error = errno;
  ::close(dirFd);
  if (synced != 0) return Status::error(failure(dir, "directory fsync failed", error));
  return Status::ok();
}

Status writeFileAtomically(const std::string& path, std::span<const std::byte> bytes) {
  return writeFileAtomically(path, [bytes](const ByteSink& sink) { return sink(bytes); });
}

Status writeDatabaseFile(const std::string& path, const DatabaseWriter& writer) {
  return writeFileAtomically(path, [&writer](const ByteSink& sink) { return writer.serialise(sink); });
}

}  // namespace chromocap::platform
