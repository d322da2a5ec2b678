// chromocap track: frames in (simulated, files, cameras), poses out (JSON lines and any sink).
#include "commands.h"
#include "sim_options.h"

#include "assets.h"
#include "sequence_run.h"
#include "bvh_body.h"
#include "live_outputs.h"
#include "live_session.h"
#include "live_sim_sources.h"
#include "session.h"
#include "sim_source.h"
#include "video_file.h"

#include "chromocap/platform/capture/frame_pairing.h"
#include "chromocap/platform/capture/frame_source_factory.h"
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

// --overlay (one glove): FILE.mp4 / FILE.avi, every frame with the tracked hand in the glove's
// colours and its skeleton; FILE.png, the first frame of a sim: input with the hand.
class OverlayOutput {
 public:
  OverlayOutput(std::string path, const eval::LiveScene& scene) : path_(std::move(path)), scene_(scene) {}
  Status add(const Frame& frame, const eval::LivePoses& poses, eval::SimulatedFrameSource* simulated, int index) {
    if (path_.empty() || poses.hands == 0) return Status::ok();
    const TrackedPose& pose = poses.hand[0];
    const CameraIntrinsics camera = cameraOf(frame);
    if (!isVideoName(path_)) {
      if (simulated == nullptr || index != 0) return Status::ok();
      RgbImage picture = simulated->current().image;
      eval::HandOverlay overlay(*scene_.hands[0], *scene_.handGarments[0], camera);
      if (pose.found) overlay.draw(picture, pose.pose);
      if (Status st = platform::writePng(path_, picture.view()); !st)
        std::cerr << "chromocap track: " << st.message() << "\n";
      return Status::ok();
    }
    if (!video_) {  // opened at the first frame: its size is the video's
      Result<std::unique_ptr<eval::VideoFileWriter>> opened =
          eval::VideoFileWriter::open(path_, frame.image.width, frame.image.height, 30.0);
      if (!opened) return Status::error("--overlay: " + opened.message());
      video_ = std::move(opened.value());
      overlay_ = std::make_unique<eval::HandOverlay>(*scene_.hands[0], *scene_.handGarments[0], camera);
    }
    RgbImage picture = copyOf(frame.image);
    if (pose.found) {
      overlay_->draw(picture, pose.pose);
      eval::drawSkeleton(picture, pose.joints2, {40, 255, 60});
    } else {
      eval::drawLabel(picture, 8, 8, "NO GLOVE", {255, 60, 40}, 2);
    }
    if (Status st = video_->write(picture.view()); !st) return Status::error("--overlay: " + st.message());
    return Status::ok();
  }
  Status close() {
    if (!video_) return Status::ok();
    if (Status st = video_->close(); !st) return st;
    std::cerr << "chromocap track: wrote " << video_->path() << " (" << video_->framesWritten() << " frames)\n";
    return Status::ok();
  }

 private:
  // The tracker's camera follows the source's size (matchCameraToSource); so does the overlay.
  CameraIntrinsics cameraOf(const Frame& frame) const {
    if (frame.image.width == scene_.camera.width && frame.image.height == scene_.camera.height) return scene_.camera;
    Result<CameraIntrinsics> scaled = cameraForSource(scene_.camera, frame.image.width, frame.image.height);
    return scaled ? scaled.value() : scene_.camera;
  }
  std::string path_;
  eval::LiveScene scene_;
  std::unique_ptr<eval::VideoFileWriter> video_;
  std::unique_ptr<eval::HandOverlay> overlay_;
};

struct TrackArgs {
  eval::SessionOptions session;
  std::string database2, garment2;
  std::string input, input2;
  std::vector<std::string> sinks{"json:-"};
  std::string overlay, bvh;
  int maxFrames = 0;
  double offsetMs = 0.0;
  bool lamp = false;
  SimOptions sim;
};

bool isSim(const std::string& uri) { return uri.rfind("sim:", 0) == 0; }

// The cameras the session asks for: the built-in simulator of its mode (sim:NAME renders both
// cameras of a two-camera mode: --source2 then repeats sim:NAME), or the URIs.
Result<std::array<std::unique_ptr<FrameSource>, 2>> openSources(const TrackArgs& a, const eval::LiveSession& live) {
  std::array<std::unique_ptr<FrameSource>, 2> out;
  if (isSim(a.input)) {
    if (!a.input2.empty() && a.input2 != a.input)
      return Status::error("--source2 " + a.input2 + ": with a simulated first camera the simulator renders both; "
                           "give the same " + a.input);
    eval::SimSourceOptions o;
    o.sequence = a.input.substr(4);
    if (live.mode() == eval::LiveMode::kOneHand || live.mode() == eval::LiveMode::kStereoHand) {
      Result<poses::Sequence> seq = a.sim.sequence(o.sequence);
      if (!seq) return Status::error(a.input + ": " + seq.message());
      o.handSequence = std::move(seq.value());
    }
    o.config = a.sim.config();
    o.frames = a.sim.frames;
    o.seed = a.sim.sequenceSeed != 0 ? a.sim.sequenceSeed : a.sim.seed;
    o.offsetMs = a.offsetMs;
    o.lamp = a.lamp;
    Result<std::array<std::unique_ptr<FrameSource>, 2>> sim = eval::openSimulatedSources(live.scene(), o);
    if (!sim) return Status::error(a.input + ": " + sim.message());
    return sim;
  }
  const std::string uris[2] = {a.input, a.input2};
  for (int v = 0; v < live.views(); ++v) {
    if (isSim(uris[v])) return Status::error("--source2 " + uris[v] + ": a simulated second camera needs a simulated first");
    Result<std::unique_ptr<FrameSource>> opened = platform::openFrameSource(uris[v]);
    if (!opened) return Status::error((v ? "--source2: " : "") + opened.message());
    out[static_cast<std::size_t>(v)] = std::move(opened.value());
  }
  return out;
}

// Reads the next frame, or the next pair matched by timestamp (frame_pairing.h: up to 30 ms
// apart, §6.1.2), from the sources the mode needs.
class Cameras {
 public:
  explicit Cameras(std::array<std::unique_ptr<FrameSource>, 2> s) {
    names_[0] = s[0]->name();
    if (s[1]) {
      names_[1] = s[1]->name();
      pairing_ = std::make_unique<platform::PairingSource>(std::move(s[0]), std::move(s[1]));
    } else {
      single_ = std::move(s[0]);
    }
  }
  int next(std::array<Frame, 2>& frames, std::int64_t& offsetNs) {
    if (single_) {
      offsetNs = 0;
      return single_->next(frames[0], 1000);
    }
    platform::FramePair pair;
    const int rc = pairing_->nextPair(pair, 1000);
    if (rc != 0) return rc;
    frames = {pair.a, pair.b};
    offsetNs = pair.offsetNs;
    return 0;
  }
  std::string lastError() const { return single_ ? single_->lastError() : pairing_->lastError(); }
  std::span<const std::string> names() const { return {names_.data(), pairing_ ? 2u : 1u}; }
  std::string describe() const {
    if (single_) return names_[0];
    return names_[0] + " + " + names_[1] + " (" + std::to_string(pairing_->droppedA()) + " / " +
           std::to_string(pairing_->droppedB()) + " frames without a partner within 30 ms)";
  }

 private:
  std::unique_ptr<FrameSource> single_;
  std::unique_ptr<platform::PairingSource> pairing_;
  std::array<std::string, 2> names_;
};

int runTrack(TrackArgs& a) {
  const char* who = "chromocap track: ";
  if (a.session.database.empty()) return std::cerr << who << "--db: a database file is required\n", 2;
  eval::LiveOptions o;
  o.session = a.session;
  o.database2 = a.database2;
  o.garment2 = a.garment2;
  o.secondSource = !a.input2.empty();
  o.simulatedSources = isSim(a.input);
  Result<std::unique_ptr<eval::LiveSession>> opened = eval::openLiveSession(o);
  if (!opened) return std::cerr << who << opened.message() << "\n", 2;
  eval::LiveSession& live = **opened;
  const eval::LiveMode mode = live.mode();
  if (!a.bvh.empty() && mode != eval::LiveMode::kBody)
    return std::cerr << who << "--bvh: writes the body's motion; this session tracks " << eval::toString(mode)
                     << " (a hand's BVH: chromocap export)\n", 2;
  if (!a.overlay.empty() && mode != eval::LiveMode::kOneHand)
    return std::cerr << who << "--overlay: one glove in one camera only (this session tracks " << eval::toString(mode)
                     << ")\n", 2;
  std::vector<std::unique_ptr<eval::LiveSink>> sinks;
  for (const std::string& uri : a.sinks) {
    Result<std::unique_ptr<eval::LiveSink>> sink = eval::LiveSink::open(mode, uri);
    if (!sink) return std::cerr << who << "--sink " << uri << ": " << sink.message() << "\n", 2;
    sinks.push_back(std::move(sink.value()));
  }
  Result<std::array<std::unique_ptr<FrameSource>, 2>> sources = openSources(a, live);
  if (!sources) return std::cerr << who << sources.message() << "\n", 2;
  auto* simulated = dynamic_cast<eval::SimulatedFrameSource*>((*sources)[0].get());
  Cameras cameras(std::move(sources.value()));
  std::cerr << who << "tracking " << eval::toString(mode) << "\n";

  OverlayOutput overlay(a.overlay, live.scene());
  std::vector<BodyPose> bvhPoses;
  std::array<Frame, 2> frames;
  eval::LivePoses poses;
  int count = 0;
  std::array<int, 3> lost{};  // per hand, or [0] the body
  for (;;) {
    if (a.maxFrames > 0 && count >= a.maxFrames) break;
    std::int64_t offsetNs = 0;
    const int rc = cameras.next(frames, offsetNs);
    if (rc == kErrEndOfStream) break;
    if (rc == kErrAgain) continue;
    if (rc != 0) return std::cerr << who << cameras.lastError() << "\n", 1;
    poses.frame = frames[0].sequence;
    poses.timestampNs = frames[0].timestampNs;
    poses.offsetNs = offsetNs;
    if (Status st = live.track(std::span<const Frame>(frames.data(), static_cast<std::size_t>(live.views())), offsetNs,
                               cameras.names(), poses);
        !st)
      return std::cerr << who << st.message() << "\n", 1;
    if (poses.isBody) {
      lost[0] += !poses.body.found;
      if (!a.bvh.empty()) bvhPoses.push_back(poses.body.found ? poses.body.pose : BodyModel::neutralPose());
    }
    for (int h = 0; h < poses.hands; ++h) lost[static_cast<std::size_t>(h)] += !poses.hand[static_cast<std::size_t>(h)].found;
    if (Status st = overlay.add(frames[0], poses, simulated, count); !st) return std::cerr << who << st.message() << "\n", 1;
    for (auto& sink : sinks)
      if (sink->publish(poses) < 0) std::cerr << who << sink->name() << ": " << sink->lastError() << "\n";
    ++count;
  }
  std::cerr << who << count << (live.views() == 2 ? " frame pairs from " : " frames from ") << cameras.describe()
            << (count == 0 ? " (no frames: an empty folder or video?)" : "");
  if (mode == eval::LiveMode::kBody) std::cerr << ", body lost in " << lost[0];
  else if (mode == eval::LiveMode::kTwoHands) std::cerr << ", glove lost in " << lost[0] << " (hand 0) / " << lost[1] << " (hand 1)";
  else std::cerr << ", glove lost in " << lost[0] << (count > 0 && lost[0] == count ? " (no glove in any frame)" : "");
  std::cerr << "\n";
  if (!a.bvh.empty()) {
    if (Status st = eval::writeTextFile(a.bvh, exporting::formatBodyBvh(*live.scene().body, bvhPoses, 1.0 / 30.0)); !st)
      return std::cerr << who << "--bvh: " << st.message() << "\n", 1;
    std::cerr << who << "wrote " << a.bvh << " (" << bvhPoses.size() << " frames)\n";
  }
  if (Status st = overlay.close(); !st) return std::cerr << who << "--overlay: " << st.message() << "\n", 1;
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
      "track", "Track the garment in a video, an image folder, a camera or a simulated sequence; the\n"
               "garment file and the sources choose the mode: one glove; two gloves (--db2); one glove\n"
               "in two cameras (--source2, a profile's stereo extrinsics); the body (a 'kind body' shirt,\n"
               "--source2). Writes one JSON line per hand and frame, or per body and frame pair");
  addSessionOptions(*track, args->session);
  track->add_option("input", args->input,
                    "sim:<sequence> (the mode's: medley, alphabet ...; crossing, yoke ... for two hands; reach,\n"
                    "jumping-jacks, medley for the body), folder:<dir>, video:<file>, recording:<file>,\n"
                    "v4l2:/dev/videoN, libcamera:<id>")->required();
  track->add_flag("--static-camera", args->session.tracker.staticCamera.enabled,
                  "Background subtraction for a camera that does not move (§5.1; a still glove-coloured\n"
                  "object is then not glove)");
  track->add_option("--db2", args->database2, "The second glove's database (db build --hand right): two hands");
  track->add_option("--garment2", args->garment2, "The second glove's garment (default: deploy/garments/glove20-right.garment)");
  track->add_option("--source2", args->input2,
                    "The second camera (paired with the first by timestamp, up to 30 ms apart): one glove\n"
                    "in two cameras, or the body. Its pose: the --profile's stereo statement (a sim: input\n"
                    "repeats itself here and uses the simulator's rig)");
  track->add_option("--offset-ms", args->offsetMs, "sim: inputs with two cameras: camera 2 this much later (0..30)");
  track->add_flag("--lamp", args->lamp, "sim: body inputs: §6.3's tungsten lamp");
  track->add_option("--sink", args->sinks,
                    "Outputs: json:-, json:<file>, can:<if>, hidraw:<dev>, uinput:gamepad ... (a body: json, can)")
      ->capture_default_str();
  track->add_option("--max-frames", args->maxFrames, "Stop after this many frames (0: all)");
  track->add_option("--overlay", args->overlay,
                    "One glove: FILE.mp4 / FILE.avi, a video of every frame with the tracked hand; FILE.png:\n"
                    "the first frame with it (sim: inputs)");
  track->add_option("--bvh", args->bvh, "The body: write its motion as BVH (tools/export/bvh_body.h)");
  args->sim.addTo(*track);
  track->callback([args, &exitCode] { exitCode = runTrack(*args); });
}

}  // namespace chromocap::cli
