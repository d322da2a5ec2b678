#include "chromocap/platform/mapped_file.h"

#include "sigbus_guard.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace chromocap::platform {

namespace {

std::string failure(const std::string& path, const char* what, int error) {
  return path + ": " + what + ": " + std::strerror(error);
}

int adviceOf(AccessHint hint) {
  switch (hint) {
    case AccessHint::Sequential: return MADV_SEQUENTIAL;
    case AccessHint::Random: return MADV_RANDOM;
    case AccessHint::WillNeed: return MADV_WILLNEED;
    case AccessHint::Normal: break;
  }
  return MADV_NORMAL;
}

struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd >= 0) ::close(fd);
  }
};

long long nanoseconds(const struct timespec& t) { return static_cast<long long>(t.tv_sec) * 1'000'000'000 + t.tv_nsec; }

}  // namespace

Result<MappedFile> MappedFile::open(const std::string& path, AccessHint hint) {
  FdCloser fd{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (fd.fd < 0) return Result<MappedFile>::error(failure(path, "cannot open", errno));
  struct stat st {};
  if (::fstat(fd.fd, &st) != 0) return Result<MappedFile>::error(failure(path, "cannot stat", errno));
  if (!S_ISREG(st.st_mode)) return Result<MappedFile>::error(path + ": not a regular file");
  const Identity id{static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino),
                    nanoseconds(st.st_mtim)};
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) return MappedFile(path, nullptr, 0, std::exchange(fd.fd, -1), id);
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd.fd, 0);
  if (p == MAP_FAILED) return Result<MappedFile>::error(failure(path, "cannot mmap", errno));
  MappedFile file(path, static_cast<const std::byte*>(p), size, std::exchange(fd.fd, -1), id);
  file.advise(hint);
  return file;
}

MappedFile::MappedFile(std::string path, const std::byte* data, std::size_t size, int fd, Identity id)
    : path_(std::move(path)), data_(data), size_(size), fd_(fd), id_(id) {
  if (data_ != nullptr) guard_ = detail::guardMapping(data_, size_);
}

void MappedFile::advise(AccessHint hint) const {
  if (data_ != nullptr) ::madvise(const_cast<std::byte*>(data_), size_, adviceOf(hint));
}

Status MappedFile::check() const {
  if (detail::mappingFaulted(guard_))
    return Status::error(path_ + ": truncated while mapped: the mapping now reads zeros");
  if (fd_ < 0) return Status::ok();
  struct stat st {};
  if (::fstat(fd_, &st) != 0) return Status::error(failure(path_, "cannot stat the mapped file", errno));
  if (static_cast<std::size_t>(st.st_size) < size_)
    return Status::error(path_ + ": truncated while mapped (" + std::to_string(st.st_size) + " bytes, " +
                         std::to_string(size_) + " mapped)");
  // mtime, not ctime: renaming a new file over this one unlinks it, which moves its ctime.
  if (nanoseconds(st.st_mtim) != id_.mtimeNs || static_cast<std::size_t>(st.st_size) != size_)
    return Status::error(path_ + ": written while mapped (its bytes may no longer be the ones verified)");
  return Status::ok();
}

bool MappedFile::replacedOnDisk() const {
  struct stat st {};
  if (::stat(path_.c_str(), &st) != 0) return true;
  return static_cast<unsigned long long>(st.st_dev) != id_.device ||
         static_cast<unsigned long long>(st.st_ino) != id_.inode;
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : path_(std::move(other.path_)),
      data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      fd_(std::exchange(other.fd_, -1)),
      guard_(std::exchange(other.guard_, -1)),
      id_(other.id_) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    fd_ = std::exchange(other.fd_, -1);
    guard_ = std::exchange(other.guard_, -1);
    id_ = other.id_;
  }
  return *this;
}

MappedFile::~MappedFile() { release(); }

void MappedFile::release() {
  detail::unguardMapping(guard_);
  guard_ = -1;
  if (data_ != nullptr) ::munmap(const_cast<std::byte*>(data_), size_);
  if (fd_ >= 0) ::close(fd_);
  data_ = nullptr;
  size_ = 0;
  fd_ = -1;
}

Result<DatabaseFile> openDatabase(const std::string& path, Verify verify) {
  // A full verification reads the file front to back; a header-only open is followed by the
  // lookup's scattered reads.
  auto file = MappedFile::open(path, verify == Verify::Full ? AccessHint::Sequential : AccessHint::Random);
  if (!file) return file.status();
  auto view = DatabaseView::open(file->bytes(), path, verify);
  if (!view) return view.status();
  file->advise(AccessHint::Random);
  return DatabaseFile(std::move(file).value(), std::move(view).value());
}

}  // namespace chromocap::platform
