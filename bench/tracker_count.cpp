// Tracks the first N frames of a frame file (written by `tracker_frame --write-frames`) with the
// default TrackerConfig, for counting instructions per frame: under valgrind --tool=callgrind on
// x86 and under bench/qemu_insn_count.py on aarch64 (docs/RESULTS.md, "Tracker frame cost").
// Core only, so it cross-builds: the files are read into memory, not mapped, and every frame of
// the file is read whatever N is, so two runs differ only in the frames tracked.
//
// usage: tracker_count DB GARMENT COLOURS FRAMES <frames to track>
#include "frame_file.h"
#include "lookup_queries.h"

#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/tracker.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string readText(const char* path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "%s: cannot open\n", path);
    std::exit(1);
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <typename T>
T orExit(chromocap::Result<T> r) {
  if (!r) {
    std::fprintf(stderr, "%s\n", r.message().c_str());
    std::exit(1);
  }
  return std::move(r.value());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace chromocap;
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s DB GARMENT COLOURS FRAMES <frames to track>\n", argv[0]);
    return 2;
  }
  const bench::AlignedFile dbFile(argv[1]);
  // HeaderOnly: a Full check of the file would dominate a count of a few frames.
  const DatabaseView db = orExit(DatabaseView::open(dbFile.bytes(), argv[1], Verify::HeaderOnly));
  const Garment garment = orExit(parseGarment(readText(argv[2]), argv[2]));
  const ColourModel colours = orExit(parseColourModel(readText(argv[3]), argv[3]));
  std::vector<RgbImage> frames;
  if (!bench::readFrameFile(argv[4], -1, frames)) return 1;
  const long n = std::strtol(argv[5], nullptr, 10);
  if (n < 0 || n > static_cast<long>(frames.size())) {
    std::fprintf(stderr, "%s: has %zu frames, asked to track %ld\n", argv[4], frames.size(), n);
    return 2;
  }
  const HandModel model = HandModel::create(db.metadata().handLengthMm);
  CameraIntrinsics camera;  // the simulator's default camera, as tracker_frame's session
  if (!frames.empty() && (frames[0].width() != camera.width || frames[0].height() != camera.height))
    camera = camera.scaled(frames[0].width(), frames[0].height());
  const TrackerConfig config;  // the defaults, as tracker_frame's session without a profile
  std::unique_ptr<Tracker> tracker = orExit(Tracker::create(config, db, model, colours, garment, camera, nullptr));
  double checksum = 0.0;
  int found = 0;
  for (long i = 0; i < n; ++i) {
    Frame frame;
    frame.image = frames[static_cast<std::size_t>(i)].view();
    frame.sequence = static_cast<std::uint64_t>(i);
    const TrackedPose pose = tracker->track(frame);
    found += pose.found ? 1 : 0;
    checksum += pose.pose.sum();
  }
  std::printf("%ld frames tracked, %d found, checksum %.6f\n", n, found, checksum);
  return 0;
}
