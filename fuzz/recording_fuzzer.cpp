// RecordingSource on an arbitrary file (platform/capture/recording_source.cpp): open, then
// every frame (bounded), as `--source recording:FILE` would. The bytes go to a memfd, opened
// through /proc/self/fd so the reader's own fopen/fseeko path is the one fuzzed.
#include "chromocap/platform/capture/recording.h"
#include "fuzz_check.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const int fd = memfd_create("fuzz.ccrec", MFD_CLOEXEC);
  FUZZ_CHECK(fd >= 0);
  FUZZ_CHECK(ftruncate(fd, 0) == 0);
  FUZZ_CHECK(pwrite(fd, data, size, 0) == static_cast<ssize_t>(size));
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  auto r = chromocap::platform::RecordingSource::open(path, /*loop=*/false);
  if (!r) return 0;
  chromocap::Frame frame;
  for (int i = 0; i < 64; ++i) {
    const int rc = (*r)->next(frame, 0);
    if (rc == chromocap::kErrEndOfStream) break;
    if (rc == 0) {
      FUZZ_CHECK(frame.image.width == (*r)->info().width && frame.image.height == (*r)->info().height);
    } else {
      FUZZ_CHECK(!(*r)->lastError().empty());
    }
  }
  return 0;
}
