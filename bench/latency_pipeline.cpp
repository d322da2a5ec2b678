// Capture -> report latency of the appliance pipeline (issue 10 point 4), paced in real time.
//
// The synthetic glove sequence is rendered once into a raw recording (the "camera"); the
// recording is replayed in a loop through PacedSource at each frame rate, so frame n is
// released at t0 + n / fps and stamped then, as a V4L2 driver stamps a filled buffer. The
// two-thread pipeline of chromocapd (firmware/tracking_pipeline.h) tracks it with the real
// tracker and database and writes every pose to a JSON-lines sink; latency is measured from
// the release stamp to the moment the last sink returned. Prints a Markdown table.
//
//   latency_pipeline --db hand.chromodb [--frames 900] [--fps 30 --fps 60] [--sequence medley]
#include "paced_source.h"
#include "live_outputs.h"
#include "live_session.h"
#include "session.h"
#include "sim_source.h"
#include "tracking_pipeline.h"

#include "chromocap/platform/capture/recording.h"
#include "chromocap/platform/output/pose_sink_factory.h"
#include "chromocap/platform/steady_clock.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <unistd.h>

namespace chromocap {
namespace {

int run(int argc, char** argv) {
  CLI::App app{"Capture-to-report latency of chromocapd's pipeline, paced in real time"};
  std::string database, sequenceName = "medley", sink = "json:/dev/null";
  int frames = 900, clipFrames = 90;
  std::vector<double> rates;
  app.add_option("--db", database, "Pose database")->required();
  app.add_option("--sequence", sequenceName, "Synthetic sequence rendered as the camera");
  app.add_option("--frames", frames, "Frames tracked per rate (at most 1024 enter the percentiles)")
      ->check(CLI::Range(10, 1024));
  app.add_option("--clip", clipFrames, "Frames rendered (the recording loops)")->check(CLI::Range(1, 600));
  app.add_option("--fps", rates, "Frame rates (repeatable; default 30 and 60)");
  app.add_option("--sink", sink, "Where the poses go");
  CLI11_PARSE(app, argc, argv);
  if (rates.empty()) rates = {30.0, 60.0};

  eval::LiveOptions options;
  options.session.database = database;
  auto session = eval::openLiveSession(options);
  if (!session) {
    std::fprintf(stderr, "latency_pipeline: %s\n", session.message().c_str());
    return 2;
  }
  eval::LiveSession& live = **session;
  const eval::LiveScene scene = live.scene();

  // The camera: the sequence rendered once into a raw recording (replay costs a read + CRC,
  // before the pacing wait, so outside the measured interval as a camera's exposure is).
  const std::string clip = (std::filesystem::temp_directory_path() /
                            ("latency_pipeline_" + std::to_string(::getpid()) + ".ccrec")).string();
  {
    auto sequence = poses::Sequence::make(sequenceName, clipFrames, 1);
    if (!sequence) {
      std::fprintf(stderr, "latency_pipeline: %s\n", sequence.message().c_str());
      return 2;
    }
    eval::SimulatedFrameSource sim(*scene.hands[0], *scene.handGarments[0], sim::SimulationConfig{}, std::move(sequence.value()));
    std::unique_ptr<platform::RecordingWriter> writer;
    Frame f;
    while (sim.next(f, 0) == 0) {
      if (!writer) {
        auto w = platform::RecordingWriter::create(clip, {f.image.width, f.image.height, platform::RecordingCodec::Raw, "{}"});
        if (!w) {
          std::fprintf(stderr, "latency_pipeline: %s\n", w.message().c_str());
          return 2;
        }
        writer = std::move(w.value());
      }
      if (Status st = writer->append(f); !st) {
        std::fprintf(stderr, "latency_pipeline: %s\n", st.message().c_str());
        return 2;
      }
    }
    if (Status st = writer->finish(); !st) {
      std::fprintf(stderr, "latency_pipeline: %s\n", st.message().c_str());
      return 2;
    }
  }

  auto out = eval::LiveSink::open(live.mode(), sink);
  if (!out) {
    std::fprintf(stderr, "latency_pipeline: %s\n", out.message().c_str());
    return 2;
  }
  const platform::SteadyClock clock;
  std::printf("| fps | frames | tracked fps | dropped | latency p50 | p99 | max | target (period + 5 ms) | "
              "tracker total (median) | lookup (median) |\n|---|---|---|---|---|---|---|---|---|---|\n");
  int failed = 0;
  for (const double fps : rates) {
    auto recording = platform::RecordingSource::open(clip, true);
    if (!recording) {
      std::fprintf(stderr, "latency_pipeline: %s\n", recording.message().c_str());
      return 2;
    }
    firmware::PacedSource paced(std::move(recording.value()), fps, clock);
    firmware::TrackingPipeline pipeline;
    firmware::PipelineParts parts;
    parts.sources = {&paced, nullptr};
    parts.session = &live;
    parts.sinks = {out->get()};
    parts.clock = &clock;
    parts.monotonicTimestamps = true;  // PacedSource stamps CLOCK_MONOTONIC release times
    parts.frameLimit = frames;
    pipeline.snapshot();  // starts the window
    pipeline.start(parts);
    while (!pipeline.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    pipeline.stop();
    const firmware::PipelineSnapshot r = pipeline.snapshot();
    const double periodMs = 1000.0 / fps, targetMs = periodMs + 5.0;
    const double p99 = static_cast<double>(r.latencyP99) * 1e-6;
    failed += p99 > targetMs;
    std::printf("| %.0f | %llu | %.1f | %llu | %.2f ms | %.2f ms | %.2f ms | %.1f ms: %s | %.2f ms | %.2f ms |\n", fps,
                static_cast<unsigned long long>(r.total.tracked), r.fps,
                static_cast<unsigned long long>(r.total.dropped), static_cast<double>(r.latencyP50) * 1e-6, p99,
                static_cast<double>(r.latencyMax) * 1e-6, targetMs, p99 <= targetMs ? "met" : "missed",
                static_cast<double>(r.medianStages.total) * 1e-6, static_cast<double>(r.medianStages.lookup) * 1e-6);
    std::fflush(stdout);
  }
  std::filesystem::remove(clip);
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace chromocap

int main(int argc, char** argv) { return chromocap::run(argc, argv); }
