#include "chromocap/platform/mapped_file.h"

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

}  // namespace

Result<MappedFile> MappedFile::open(const std::string& path, AccessHint hint) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Result<MappedFile>::error(failure(path, "cannot open", errno));
  const FdCloser closer{fd};  // the mapping keeps the file alive on its own
  struct stat st {};
  if (::fstat(fd, &st) != 0) return Result<MappedFile>::error(failure(path, "cannot stat", errno));
  if (!S_ISREG(st.st_mode)) return Result<MappedFile>::error(path + ": not a regular file");
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) return MappedFile(path, nullptr, 0);
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  if (p == MAP_FAILED) return Result<MappedFile>::error(failure(path, "cannot mmap", errno));
  MappedFile file(path, static_cast<const std::byte*>(p), size);
  file.advise(hint);
  return file;
}

void MappedFile::advise(AccessHint hint) const {
  if (data_ != nullptr) ::madvise(const_cast<std::byte*>(data_), size_, adviceOf(hint));
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : path_(std::move(other.path_)),
      data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

MappedFile::~MappedFile() { release(); }

void MappedFile::release() {
  if (data_ != nullptr) ::munmap(const_cast<std::byte*>(data_), size_);
  data_ = nullptr;
  size_ = 0;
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
