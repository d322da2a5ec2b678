// The held-out queries of the lookup benchmarks: the tiny images of a second database, built
// from another seed, so no query is a database entry. Shared by lookup_bench, lookup_memory and
// lookup_count.
#pragma once

#include "chromocap/database.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace chromocap::bench {

inline std::vector<TinyImage> queryImages(const DatabaseView& queries) {
  std::vector<TinyImage> images(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) queries.tinyImage(i, images[i]);
  return images;
}

// A whole file in 64-byte aligned memory, for the core-only builds that have no mmap wrapper
// (platform/ is not cross-built). Exits with a message naming the file on failure.
class AlignedFile {
 public:
  explicit AlignedFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) fail(path, "cannot open");
    size_ = static_cast<std::size_t>(in.tellg());
    storage_.reset(new std::byte[size_ + 64]);
    const auto base = reinterpret_cast<std::uintptr_t>(storage_.get());
    data_ = storage_.get() + (64 - base % 64) % 64;
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(data_), static_cast<std::streamsize>(size_))) fail(path, "cannot read");
  }
  std::span<const std::byte> bytes() const { return {data_, size_}; }

 private:
  [[noreturn]] static void fail(const std::string& path, const char* what) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), what);
    std::exit(1);
  }
  std::unique_ptr<std::byte[]> storage_;
  std::byte* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace chromocap::bench
