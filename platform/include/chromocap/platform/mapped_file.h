// Read-only memory-mapped files, and the pose database opened on one (the tracker's way in:
// the kernel pages in only what a lookup touches, and several processes share the pages).
#pragma once

#include "chromocap/database.h"
#include "chromocap/status.h"

#include <cstddef>
#include <span>
#include <string>

namespace chromocap::platform {

// How the mapping will be read, passed to madvise: Sequential for a full scan (readahead, drop
// behind), Random for a lookup that touches a few hundred entries, WillNeed to prefetch all.
enum class AccessHint { Normal, Sequential, Random, WillNeed };

// A file mapped PROT_READ, MAP_PRIVATE. Move-only; unmaps on destruction. An empty file is
// valid and maps to an empty span (mmap cannot map zero bytes).
class MappedFile {
 public:
  // Errors name the path and the failing call with strerror, e.g.
  // "/x/db.chromodb: cannot open: No such file or directory".
  static Result<MappedFile> open(const std::string& path, AccessHint hint = AccessHint::Normal);

  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  std::span<const std::byte> bytes() const { return {data_, size_}; }
  const std::string& path() const { return path_; }
  // A later madvise, e.g. Random after a Full verification scan. Failures are ignored: advice.
  void advise(AccessHint hint) const;

 private:
  MappedFile(std::string path, const std::byte* data, std::size_t size)
      : path_(std::move(path)), data_(data), size_(size) {}
  void release();

  std::string path_;
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
};

// A database file mapped and validated; the view stays valid as long as this object (moving it
// keeps the mapping where it is).
class DatabaseFile {
 public:
  const DatabaseView& view() const { return view_; }
  const MappedFile& file() const { return file_; }

 private:
  friend Result<DatabaseFile> openDatabase(const std::string& path, Verify verify);
  DatabaseFile(MappedFile file, DatabaseView view) : file_(std::move(file)), view_(std::move(view)) {}
  MappedFile file_;
  DatabaseView view_;
};

// Maps `path` and validates it (DatabaseView::open with the path as source name). After a Full
// verification the mapping is advised Random, the tracker's access pattern.
Result<DatabaseFile> openDatabase(const std::string& path, Verify verify = Verify::Full);

}  // namespace chromocap::platform
