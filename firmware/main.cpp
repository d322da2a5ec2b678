// chromocapd: the tracker appliance. Frames from a camera (or, with no camera attached, the
// built-in synthetic glove sequence) go through the tracker; poses go to USB HID, CAN, uinput
// or JSON lines.
#include "appliance.h"
#include "appliance_config.h"
#include "service_notifier.h"

#include "assets.h"
#include "sequence_run.h"
#include "session.h"
#include "video_file.h"

#include "chromocap/config.h"
#include "chromocap/platform/capture/frame_source_factory.h"
#include "chromocap/platform/capture/v4l2_source.h"
#include "chromocap/platform/output/pose_sink_factory.h"
#include "chromocap/platform/png_file.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

namespace chromocap::firmware {

namespace {

using Sinks = std::vector<std::unique_ptr<PoseSink>>;

void publish(Sinks& sinks, const TrackedPose& pose) {
  for (auto& sink : sinks) {
    const int rc = sink->publish(pose);
    // kErrAgain: the sink dropped this pose by design (e.g. a USB host not polling one of the
    // HID interfaces) and counted it; only real errors are worth a line per frame.
    if (rc < 0 && rc != kErrAgain)
      std::fprintf(stderr, "chromocapd: %s: %s\n", sink->name().c_str(), sink->lastError().c_str());
  }
}

int runSynthetic(const ApplianceConfig& config, eval::Session& session, Sinks& sinks) {
  Result<poses::Sequence> sequence =
      poses::Sequence::make(config.sequence, config.frames > 0 ? config.frames : 150, 1);
  if (!sequence) {
    std::fprintf(stderr, "chromocapd: sequence: %s\n", sequence.message().c_str());
    return 2;
  }
  std::printf("chromocapd: no camera, tracking the synthetic '%s' sequence (%d frames) with %s\n",
              config.sequence.c_str(), sequence->frameCount(), config.database.c_str());
  eval::SimulatedFrameSource source(session.model, session.garment, sim::SimulationConfig{},
                                    std::move(sequence.value()));
  eval::SequenceRunner runner(session.model, session.garment, session.tracker->camera());
  eval::RunOptions options;
  options.perFrame = &std::cout;
  options.stripTiles = config.strip.empty() ? 0 : 6;
  options.stripStyle = config.stripFrames ? eval::StripStyle::kWholeFrames : eval::StripStyle::kHandCrops;
  options.onPose = [&](const TrackedPose& pose) { publish(sinks, pose); };
  // The video is opened before the first frame, so a bad path fails at once.
  std::unique_ptr<eval::VideoFileWriter> video;
  if (!config.overlay.empty()) {
    const CameraIntrinsics& camera = session.tracker->camera();
    Result<std::unique_ptr<eval::VideoFileWriter>> opened =
        eval::VideoFileWriter::open(config.overlay, camera.width, camera.height, 30.0);
    if (!opened) {
      std::fprintf(stderr, "chromocapd: --overlay: %s\n", opened.message().c_str());
      return 2;
    }
    video = std::move(opened.value());
    options.overlayFrame = [&](const RgbImage& picture) { return video->write(picture.view()); };
  }
  const eval::SequenceRun run = runner.run(*session.tracker, source, options);
  const eval::SequenceMetrics& m = run.metrics;
  std::printf("\n%s: tracked %d of %d frames\n  joint error   %.1f mm mean, %.1f mm median "
              "(root-relative; answering the mean pose: %.1f mm)\n  2-D error     %.1f px\n"
              "  jitter        %.2f mm (ground truth's own: %.2f mm)\n  time/frame    %.2f ms median\n",
              m.name.c_str(), m.found, m.frames, m.jointErrorMm, m.jointErrorMedianMm,
              m.meanPoseErrorMm, m.keypointErrorPx, m.jitterMm, m.truthJitterMm,
              m.medianTimes.total * 1e-6);
  std::printf("  stages (ms)  ");
  for (const StageTimeField& f : kStageTimeFields)
    if (f.field != &StageTimes::total) std::printf(" %s %.2f", f.name, m.medianTimes.*f.field * 1e-6);
  std::printf("\n");
  if (!config.strip.empty()) {
    if (Status s = platform::writePng(config.strip, run.strip.view()); !s) {
      std::fprintf(stderr, "chromocapd: %s\n", s.message().c_str());
      return 1;
    }
    std::printf(config.stripFrames
                    ? "  picture       %s (top: frames with the true skeleton; bottom: the tracked hand)\n"
                    : "  picture       %s (cropped around the glove: truth | tracked hand | classified colours)\n",
                config.strip.c_str());
  }
  if (video) {
    Status s = run.overlayStatus;
    if (s) s = video->close();
    if (!s) {
      std::fprintf(stderr, "chromocapd: --overlay: %s\n", s.message().c_str());
      return 1;
    }
    std::printf("  video         %s (%d frames with the tracked hand)\n", config.overlay.c_str(),
                video->framesWritten());
  }
  return 0;
}

std::string chooseSource(const std::string& requested) {
  if (requested != "auto") return requested;
  const auto cameras = platform::enumerateV4l2Devices();
  return cameras.empty() ? "sim" : "v4l2:" + cameras.front().path;
}

int run(int argc, char** argv) {
  CLI::App app{"chromocapd " CHROMOCAP_VERSION " - the chromocap tracker appliance"};
  std::string configPath;
  ApplianceConfig cli;
  std::vector<std::string> sinks;
  app.add_option("-c,--config", configPath, "Configuration file (key = value lines)");
  app.add_option("--db", cli.database, "Pose database file");
  app.add_option("--garment", cli.garment, "Garment file");
  app.add_option("--colours", cli.colours, "Colour model file");
  app.add_option("--profile", cli.profile, "Calibration profile (chromocap calibrate, colours fit)");
  app.add_flag("--scale-hand", cli.scaleHand,
               "Track the profile's hand length with a database built for another (depth placement scaled, §6.1.1)");
  app.add_option("--source", cli.source, "auto | sim (the scored demo) | sim:NAME (the sequence, live) | v4l2:/dev/videoN | libcamera:N | video:F | folder:D | recording:F");
  app.add_option("--db2", cli.database2, "The second glove's database (the other hand): two hands");
  app.add_option("--garment2", cli.garment2, "The second glove's garment (default: glove20-right)");
  app.add_option("--source2", cli.source2,
                 "A second camera, paired by timestamp: one glove in two cameras (the profile's stereo\n"
                 "extrinsics) or the body (a 'kind body' garment); with sim:NAME, repeat sim:NAME");
  app.add_option("--sink", sinks, "Pose output (repeatable): hid:..., hidraw:/dev/hidg0, can:can0, uinput:gamepad, json:-");
  app.add_option("--sequence", cli.sequence, "Synthetic sequence when there is no camera");
  app.add_option("--frames", cli.frames, "Stop after this many frames (0: until stopped)");
  app.add_option("--strip", cli.strip,
                 "Synthetic mode: write a PNG of six frames cropped around the glove (truth, estimate,\n"
                 "classified colours)");
  app.add_flag("--strip-frames", cli.stripFrames, "The --strip picture of whole frames instead (truth above, estimate below)");
  app.add_option("--overlay", cli.overlay, "Synthetic mode: write a video (.mp4 or .avi) of every frame with the tracked hand");
  app.add_option("--neighbours", cli.neighbours, "k of the Eq. 4.1 blend")->check(CLI::Range(1, 32));
  std::string lookup;
  app.add_option("--lookup", lookup, "auto | hamming | brute-force")
      ->check(CLI::IsMember({"auto", "hamming", "brute-force"}));
  app.add_option("--rerank", cli.rerank, "K of §4.2: Hamming candidates re-ranked exactly")
      ->check(CLI::Range(1, static_cast<int>(kHammingMaxK)));
  app.add_option("--record", cli.record, "Record every captured frame to this file (.ccrec; replay with --source recording:FILE); with --source2 camera 2 too (--record2)");
  app.add_option("--record2", cli.record2,
                 "With --source2: camera 2's recording (default: --record's FILE with -camera2 before its extension)");
  app.add_option("--record-max-mb", cli.recordMaxMb, "Start a new recording segment at this size (MiB; 0: no limit)")
      ->check(CLI::Range(0, 1 << 20));
  app.add_option("--record-keep", cli.recordKeep, "Keep only the newest N finished segments (0: all)")
      ->check(CLI::Range(0, 1 << 20));
  std::string recordCodec;
  app.add_option("--record-codec", recordCodec, "deflate (lossless, smaller) | raw (no CPU to write or replay)")
      ->check(CLI::IsMember({"deflate", "raw"}));
  app.add_option("--pace", cli.pace, "Deliver a recording or sim:NAME in real time at this fps (0: as fast as possible)")
      ->check(CLI::Range(0.0, 1000.0));
  bool statsFlag = false;
  app.add_flag("--stats", statsFlag, "Print fps, drops, capture-to-report latency and stage times every 5 s");
  app.add_option("--stats-every", cli.statsSeconds, "Seconds between --stats lines")->check(CLI::Range(1, 86400));
  CLI11_PARSE(app, argc, argv);

  // The configuration: the file (when given), then the command line over it. Read again on
  // every SIGHUP, so the command line keeps precedence after a reload.
  auto load = [&]() -> Result<ApplianceConfig> {
    ApplianceConfig config;
    if (!configPath.empty()) {
      Result<std::string> text = eval::readTextFile(configPath);
      if (!text) return text.status();
      if (Status s = parseApplianceConfig(*text, configPath, config); !s) return s;
    }
    if (app.count("--db")) config.database = cli.database;
    if (app.count("--garment")) config.garment = cli.garment;
    if (app.count("--colours")) config.colours = cli.colours;
    if (app.count("--profile")) config.profile = cli.profile;
    if (app.count("--scale-hand")) config.scaleHand = cli.scaleHand;
    if (app.count("--source")) config.source = cli.source;
    if (app.count("--db2")) config.database2 = cli.database2;
    if (app.count("--garment2")) config.garment2 = cli.garment2;
    if (app.count("--source2")) config.source2 = cli.source2;
    if (app.count("--sequence")) config.sequence = cli.sequence;
    if (app.count("--frames")) config.frames = cli.frames;
    if (app.count("--strip")) config.strip = cli.strip;
    if (app.count("--strip-frames")) config.stripFrames = cli.stripFrames;
    if (app.count("--overlay")) config.overlay = cli.overlay;
    if (app.count("--neighbours")) config.neighbours = cli.neighbours;
    if (app.count("--lookup")) parseLookupMethod(lookup, config.lookup);  // checked by IsMember
    if (app.count("--rerank")) config.rerank = cli.rerank;
    if (app.count("--record")) config.record = cli.record;
    if (app.count("--record2")) config.record2 = cli.record2;
    if (app.count("--record-max-mb")) config.recordMaxMb = cli.recordMaxMb;
    if (app.count("--record-keep")) config.recordKeep = cli.recordKeep;
    if (app.count("--record-codec"))  // checked by IsMember
      config.recordRaw = recordCodec == "raw";
    if (app.count("--pace")) config.pace = cli.pace;
    if (app.count("--stats-every")) config.statsSeconds = cli.statsSeconds;
    else if (statsFlag && config.statsSeconds == 0) config.statsSeconds = 5;
    if (!sinks.empty()) config.sinks = sinks;
    return config;
  };
  Result<ApplianceConfig> config = load();
  if (!config) {
    std::fprintf(stderr, "chromocapd: %s\n", config.message().c_str());
    return 2;
  }

  // The demo: the synthetic sequence scored against its ground truth (./run.sh). The
  // appliance proper (any other source, sim:NAME among them) runs as a service.
  if (chooseSource(config->source) == "sim") {
    if (!config->database2.empty() || !config->source2.empty()) {
      std::fprintf(stderr, "chromocapd: %s: the scored demo (source = sim) tracks one glove in one camera; "
                   "track two gloves or two cameras live with source = sim:NAME\n",
                   config->database2.empty() ? "source2" : "database2");
      return 2;
    }
    Result<std::unique_ptr<eval::Session>> session = openSessionFor(*config);
    if (!session) {
      std::fprintf(stderr, "chromocapd: %s\n", session.message().c_str());
      return 2;
    }
    Sinks opened;
    for (const std::string& uri : config->sinks) {
      Result<std::unique_ptr<PoseSink>> sink = platform::openPoseSink(uri);
      if (!sink) {
        std::fprintf(stderr, "chromocapd: sink %s: %s\n", uri.c_str(), sink.message().c_str());
        return 2;
      }
      opened.push_back(std::move(sink.value()));
    }
    return runSynthetic(*config, **session, opened);
  }

  // Signals are taken synchronously by Appliance::run(); block them before any thread starts.
  Appliance::blockServiceSignals();
  const ServiceNotifier notifier = ServiceNotifier::fromEnvironment();
  Result<std::unique_ptr<Appliance>> appliance = Appliance::open(*config);
  if (!appliance) {
    std::fprintf(stderr, "chromocapd: %s\n", appliance.message().c_str());
    notifier.notify("STATUS=failed: " + appliance.message());
    return 2;
  }
  return (*appliance)->run(load, notifier);
}

}  // namespace

}  // namespace chromocap::firmware

int main(int argc, char** argv) { return chromocap::firmware::run(argc, argv); }
