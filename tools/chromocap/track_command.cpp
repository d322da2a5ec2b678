// chromocap track: frames in (simulated, files, cameras), poses out (JSON lines and any sink).
#include "commands.h"
#include "sim_options.h"

#include "assets.h"
#include "sequence_run.h"
#include "session.h"
#include "video_file.h"

#include "chromocap/platform/capture/frame_source_factory.h"
#include "chromocap/platform/output/pose_sink_factory.h"
#include "chromocap/platform/png_file.h"

#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

namespace chromocap::cli {

namespace {

bool isVideoName(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".mp4" || ext == ".MP4" || ext == ".avi" || ext == ".AVI";
}

RgbImage copyOf(const RgbImageView& view) {
  RgbImage image(view.width, view.height);
  for (int y = 0; y < view.height; ++y)
    std::memcpy(image.pixel(0, y), view.row(y), static_cast<std::size_t>(3 * view.width));
  return image;
}

// One frame of the --overlay video: the tracked hand in the glove's colours and its skeleton.
Status writeOverlayFrame(eval::VideoFileWriter& video, eval::HandOverlay& overlay,
                         const RgbImageView& frame, const TrackedPose& pose) {
  RgbImage picture = copyOf(frame);
  if (pose.found) {
    overlay.draw(picture, pose.pose);
    eval::drawSkeleton(picture, pose.joints2, {40, 255, 60});
  } else {
    eval::drawLabel(picture, 8, 8, "NO GLOVE", {255, 60, 40}, 2);
  }
  return video.write(picture.view());
}

struct TrackArgs {
  eval::SessionOptions session;
  std::string input;
  std::vector<std::string> sinks{"json:-"};
  std::string overlay;
  int maxFrames = 0;
  SimOptions sim;
};

int runTrack(TrackArgs& a) {
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(a.session);
  if (!session) {
    std::cerr << "chromocap track: " << session.message() << "\n";
    return 2;
  }
  std::vector<std::unique_ptr<PoseSink>> sinks;
  for (const std::string& uri : a.sinks) {
    Result<std::unique_ptr<PoseSink>> sink = platform::openPoseSink(uri);
    if (!sink) {
      std::cerr << "chromocap track: --sink " << uri << ": " << sink.message() << "\n";
      return 2;
    }
    sinks.push_back(std::move(sink.value()));
  }
  eval::Session& s = **session;
  std::unique_ptr<FrameSource> source;
  eval::SimulatedFrameSource* simulated = nullptr;
  if (a.input.rfind("sim:", 0) == 0) {
    Result<poses::Sequence> seq = a.sim.sequence(a.input.substr(4));
    if (!seq) {
      std::cerr << "chromocap track: " << a.input << ": " << seq.message() << "\n";
      return 2;
    }
    auto sim = std::make_unique<eval::SimulatedFrameSource>(s.model, s.garment, a.sim.config(), std::move(seq.value()));
    simulated = sim.get();
    source = std::move(sim);
  } else {
    Result<std::unique_ptr<FrameSource>> opened = platform::openFrameSource(a.input);
    if (!opened) {
      std::cerr << "chromocap track: " << opened.message() << "\n";
      return 2;
    }
    source = std::move(opened.value());
  }
  const bool overlayVideo = isVideoName(a.overlay);
  std::unique_ptr<eval::VideoFileWriter> video;
  std::unique_ptr<eval::HandOverlay> videoOverlay;
  eval::HandOverlay overlay(s.model, s.garment, s.tracker->camera());
  Frame frame;
  int count = 0, lost = 0;
  for (;;) {
    if (a.maxFrames > 0 && count >= a.maxFrames) break;
    const int rc = source->next(frame, 1000);
    if (rc == kErrEndOfStream) break;
    if (rc == kErrAgain) continue;
    if (rc != 0) {
      std::cerr << "chromocap track: " << source->name() << ": " << source->lastError() << "\n";
      return 1;
    }
    if (Status st = eval::matchCameraToSource(s, frame, source->name()); !st) {
      std::cerr << "chromocap track: " << st.message() << "\n";
      return 1;
    }
    if (overlayVideo && !video) {  // opened at the first frame: its size is the video's
      Result<std::unique_ptr<eval::VideoFileWriter>> opened =
          eval::VideoFileWriter::open(a.overlay, frame.image.width, frame.image.height, 30.0);
      if (!opened) {
        std::cerr << "chromocap track: --overlay: " << opened.message() << "\n";
        return 1;
      }
      video = std::move(opened.value());
      videoOverlay = std::make_unique<eval::HandOverlay>(s.model, s.garment, s.tracker->camera());
    }
    const TrackedPose pose = s.tracker->track(frame);
    if (video)
      if (Status st = writeOverlayFrame(*video, *videoOverlay, frame.image, pose); !st) {
        std::cerr << "chromocap track: --overlay: " << st.message() << "\n";
        return 1;
      }
    lost += !pose.found;
    for (auto& sink : sinks)
      if (sink->publish(pose) < 0)
        std::cerr << "chromocap track: " << sink->name() << ": " << sink->lastError() << "\n";
    ++count;
    if (!a.overlay.empty() && !overlayVideo && simulated != nullptr && count == 1) {
      RgbImage picture = simulated->current().image;
      if (pose.found) overlay.draw(picture, pose.pose);
      if (Status st = platform::writePng(a.overlay, picture.view()); !st)
        std::cerr << "chromocap track: " << st.message() << "\n";
    }
  }
  std::cerr << "chromocap track: " << count << " frames from " << source->name()
            << (count == 0 ? " (no frames: an empty folder or video?)" : "") << ", glove lost in "
            << lost << (count > 0 && lost == count ? " (no glove in any frame)" : "") << "\n";
  if (video) {
    if (Status st = video->close(); !st) {
      std::cerr << "chromocap track: --overlay: " << st.message() << "\n";
      return 1;
    }
    std::cerr << "chromocap track: wrote " << video->path() << " (" << video->framesWritten() << " frames)\n";
  }
  return 0;
}

}  // namespace

void addSessionOptions(CLI::App& command, eval::SessionOptions& s) {
  command.add_option("--db", s.database, "Pose database file (chromocap db build)")->required();
  command.add_option("--garment", s.garment, "Garment file (default: deploy/garments/glove20.garment)");
  command.add_option("--colours", s.colours,
                     "Colour model file (default: the profile's, else fitted on simulated calibration frames)");
  command.add_option("--profile", s.profile,
                     "Calibration profile (chromocap calibrate / colours fit): camera, colours, white balance");
  command.add_option("-k,--neighbours", s.tracker.neighbours, "Neighbours blended (Eq. 4.1)")->capture_default_str();
  command.add_option("--ik", s.ikCovariances,
                     "IK covariances file (chromocap ik learn; default: the shipped deploy/tracker/ik.covariances)");
  command.add_flag("--scale-hand", s.scaleHand,
                   "Track the profile's hand length with a database built for another (depth placement scaled)");
}

void addTrackCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* track = app.add_subcommand(
      "track", "Track the glove in a video, an image folder, a camera or a simulated sequence;\n"
               "writes one JSON line per frame (frame, timestamp, 26 DOFs, 21 joints, confidence)");
  addSessionOptions(*track, args->session);
  track->add_option("input", args->input,
                    "sim:<rigid|open-close|jiggle|alphabet|medley>, folder:<dir>, video:<file>,\n"
                    "recording:<file>, v4l2:/dev/videoN, libcamera:<id>")->required();
  track->add_option("--sink", args->sinks, "Pose outputs: json:-, json:<file>, can:<if>, hidraw:<dev>, uinput:gamepad ...")
      ->capture_default_str();
  track->add_option("--max-frames", args->maxFrames, "Stop after this many frames (0: all)");
  track->add_option("--overlay", args->overlay,
                    "FILE.mp4 / FILE.avi: a video of every frame with the tracked hand; FILE.png: the\n"
                    "first frame with it (sim: inputs)");
  args->sim.addTo(*track);
  track->callback([args, &exitCode] { exitCode = runTrack(*args); });
}

}  // namespace chromocap::cli
