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
//
// The file may change under the mapping (someone truncates it or writes into it in place):
// a read past the new end does not kill the process with SIGBUS, it reads zeros (the whole
// mapping is then zeros; files/sigbus_guard.h explains how and why). check() says whether the
// bytes can still be trusted; a long-running reader calls it periodically (once a frame costs
// one fstat) and drops the file when it fails.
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
  // An error naming the path when the mapped bytes are no longer the file's as opened: a read
  // hit a page past the file's end ("truncated while mapped: the mapping now reads zeros"),
  // the file is shorter than the mapping, or it was written since it was opened (its size or
  // mtime moved). A file replaced by rename leaves this mapping intact (it keeps the old
  // inode): that is not an error here; replacedOnDisk() tells.
  Status check() const;
  // Whether `path()` now names another file than the one mapped (e.g. a new database renamed
  // over it: reopen to use it).
  bool replacedOnDisk() const;

 private:
  struct Identity {
    unsigned long long device = 0, inode = 0;
    long long mtimeNs = 0;
  };
  MappedFile(std::string path, const std::byte* data, std::size_t size, int fd, Identity id);
  void release();

  std::string path_;
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
  int fd_ = -1;     // kept open for check()'s fstat
  int guard_ = -1;  // sigbus_guard slot
  Identity id_;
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
