// The appliance pipeline's parts: latest-frame-wins hand-over (no queue, drops counted, no
// allocation once sized), latency percentiles, real-time pacing, and recording rotation that
// replays bit for bit.
#include "frame_exchange.h"
#include "paced_source.h"
#include "pipeline_stats.h"
#include "rotating_recorder.h"

#include "allocation_counter.h"
#include "test_files.h"
#include "chromocap/platform/capture/recording.h"
#include "chromocap/platform/steady_clock.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <thread>

namespace chromocap::firmware {
namespace {

RgbImage noise(int w, int h, unsigned seed) {
  RgbImage img(w, h);
  std::mt19937 rng(seed);
  for (int i = 0; i < w * h * 3; ++i) img.data()[i] = static_cast<std::uint8_t>(rng());
  return img;
}

bool samePixels(const RgbImageView& a, const RgbImageView& b) {
  if (a.width != b.width || a.height != b.height) return false;
  for (int y = 0; y < a.height; ++y)
    if (std::memcmp(a.row(y), b.row(y), static_cast<std::size_t>(a.width) * 3) != 0) return false;
  return true;
}

TEST(LatestFrameExchange, TheTrackerGetsTheNewestFrameAndTheRestAreCountedAsDropped) {
  LatestFrameExchange exchange;
  std::vector<RgbImage> images;
  for (unsigned i = 0; i < 4; ++i) images.push_back(noise(16, 8, i));
  EXPECT_FALSE(exchange.publish(Frame{images[0].view(), 10, 100}, 1000));
  EXPECT_TRUE(exchange.publish(Frame{images[1].view(), 11, 200}, 2000));
  EXPECT_TRUE(exchange.publish(Frame{images[2].view(), 12, 300}, 3000));
  const CapturedFrame* f = exchange.take(0);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->sequence, 12u);
  EXPECT_EQ(f->timestampNs, 300u);
  EXPECT_EQ(f->captureNs, 3000u);
  EXPECT_TRUE(samePixels(f->image.view(), images[2].view()));
  EXPECT_EQ(exchange.dropped(), 2u);
  EXPECT_EQ(exchange.published(), 3u);
  EXPECT_EQ(exchange.take(0), nullptr);  // nothing newer: no frame is handed out twice
  // The frame is a copy: the source may reuse its buffer at once.
  images[2] = noise(16, 8, 99);
  EXPECT_FALSE(samePixels(f->image.view(), images[2].view()));
  // What the tracker holds stays intact while the capture side goes on publishing.
  const RgbImage held = noise(16, 8, 2);
  for (unsigned i = 0; i < 5; ++i) exchange.publish(Frame{images[i % 2].view(), 20 + i, 0}, 0);
  EXPECT_TRUE(samePixels(f->image.view(), held.view()));
}

TEST(LatestFrameExchange, CloseWakesTheTrackerButHandsOutAFramePublishedBefore) {
  LatestFrameExchange exchange;
  const RgbImage img = noise(4, 4, 1);
  std::thread closer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    exchange.close();
  });
  EXPECT_EQ(exchange.take(10'000), nullptr);  // returns on close, not after 10 s
  closer.join();
  exchange.reopen();
  exchange.publish(Frame{img.view(), 1, 0}, 0);
  exchange.close();
  const CapturedFrame* last = exchange.take(0);
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->sequence, 1u);
  EXPECT_EQ(exchange.take(0), nullptr);
}

TEST(LatestFrameExchange, AllocatesNothingOnceSizedAcrossThreads) {
  LatestFrameExchange exchange;
  const RgbImage img = noise(64, 48, 3);
  for (int i = 0; i < 3; ++i) {  // sizes all three buffers
    exchange.publish(Frame{img.view(), 0, 0}, 0);
    exchange.take(0);
  }
  std::atomic<bool> done{false};
  std::thread tracker([&] {
    while (!done) exchange.take(1);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const long before = testing::allocationCount();
  for (std::uint64_t i = 0; i < 2000; ++i) exchange.publish(Frame{img.view(), i, 0}, 0);
  const long after = testing::allocationCount();
  done = true;
  tracker.join();
  EXPECT_EQ(after - before, 0);
}

TEST(SampleWindow, NearestRankPercentilesOverTheLastSamples) {
  SampleWindow w;
  EXPECT_EQ(w.percentile(0.5), 0u);
  for (std::uint64_t v = 100; v >= 1; --v) w.add(v);  // any order
  EXPECT_EQ(w.percentile(0.50), 50u);
  EXPECT_EQ(w.percentile(0.99), 99u);
  EXPECT_EQ(w.percentile(1.0), 100u);
  EXPECT_EQ(w.percentile(0.0), 1u);
  for (std::size_t i = 0; i < SampleWindow::kCapacity; ++i) w.add(7);  // the old ones roll out
  EXPECT_EQ(w.size(), SampleWindow::kCapacity);
  EXPECT_EQ(w.percentile(1.0), 7u);
}

// Frames from a recording (the "camera") replayed from memory-speed storage.
std::string writeRecording(const std::string& path, const std::vector<RgbImage>& images,
                           platform::RecordingCodec codec = platform::RecordingCodec::Raw) {
  auto writer = platform::RecordingWriter::create(
      path, {images[0].width(), images[0].height(), codec, "{}"});
  EXPECT_TRUE(writer) << writer.message();
  for (std::size_t i = 0; i < images.size(); ++i)
    EXPECT_TRUE((*writer)->append(Frame{images[i].view(), 5 + 3 * i, 1'000'000 * i}));
  EXPECT_TRUE((*writer)->finish());
  return path;
}

using chromocap::testing::TempDir;

TEST(PacedSource, ReleasesFramesAtTheRateAndStampsTheReleaseTime) {
  TempDir dir;
  std::vector<RgbImage> images;
  for (unsigned i = 0; i < 3; ++i) images.push_back(noise(8, 8, i));
  auto inner = platform::RecordingSource::open(writeRecording(dir.file("in.ccrec"), images), true);
  ASSERT_TRUE(inner) << inner.message();
  const platform::SteadyClock clock;
  PacedSource paced(std::move(inner.value()), 50.0, clock);  // 20 ms a frame
  Frame f;
  std::vector<std::uint64_t> stamps;
  const std::uint64_t start = clock.nowNs();
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(paced.next(f, 100), 0);
    EXPECT_EQ(f.sequence, 5 + 3 * static_cast<std::uint64_t>(i % 3));
    EXPECT_TRUE(samePixels(f.image, images[static_cast<std::size_t>(i % 3)].view()));
    EXPECT_LE(f.timestampNs, clock.nowNs());
    stamps.push_back(f.timestampNs);
  }
  EXPECT_GE(clock.nowNs() - start, 95'000'000u);  // five periods after the first frame
  // Pacing keeps to a schedule (a late frame is followed by a shorter gap), so only the
  // order and the schedule as a whole are asserted, not each gap (a loaded machine delays any).
  for (std::size_t i = 1; i < stamps.size(); ++i) EXPECT_GT(stamps[i], stamps[i - 1]);
  EXPECT_GE(stamps.back() - stamps.front(), 90'000'000u);  // five periods of 20 ms, 10% slack
}

TEST(RotatingRecorder, SegmentNames) {
  EXPECT_EQ(recordingSegmentPath("/var/rec.ccrec", 0), "/var/rec.ccrec");
  EXPECT_EQ(recordingSegmentPath("/var/rec.ccrec", 2), "/var/rec.2.ccrec");
  EXPECT_EQ(recordingSegmentPath("/var.d/rec", 1), "/var.d/rec.1");
  EXPECT_EQ(recordingSegmentPath("/var/.rec", 3), "/var/.rec.3");
}

TEST(RotatingRecorder, RotatesAtTheSizeLimitKeepsTheNewestAndReplaysBitForBit) {
  TempDir dir;
  std::vector<RgbImage> images;
  for (unsigned i = 0; i < 40; ++i) images.push_back(noise(32, 32, i));  // 3 KiB raw each
  RecordOptions o;
  o.path = dir.file("rec.ccrec");
  o.maxBytes = 10 * 1024;  // about three frames a segment
  o.keep = 0;
  o.codec = platform::RecordingCodec::Raw;
  {
    RotatingRecorder recorder(o);
    for (std::size_t i = 0; i < images.size(); ++i)
      ASSERT_TRUE(recorder.append(Frame{images[i].view(), i, 7 * i}));
    ASSERT_TRUE(recorder.finish());
    EXPECT_GE(recorder.segments(), 10u);
    EXPECT_EQ(recorder.frames(), 40u);
  }
  // Every segment is a complete recording; together they hold every frame, in order.
  std::size_t frame = 0;
  for (std::uint64_t seg = 0; std::filesystem::exists(recordingSegmentPath(o.path, seg)); ++seg) {
    auto source = platform::RecordingSource::open(recordingSegmentPath(o.path, seg));
    ASSERT_TRUE(source) << source.message();
    EXPECT_LE(std::filesystem::file_size(recordingSegmentPath(o.path, seg)), o.maxBytes + 4 * 1024);
    Frame f;
    while ((*source)->next(f, 0) == 0) {
      ASSERT_LT(frame, images.size());
      EXPECT_EQ(f.sequence, frame);
      EXPECT_EQ(f.timestampNs, 7 * frame);
      EXPECT_TRUE(samePixels(f.image, images[frame].view())) << "frame " << frame;
      ++frame;
    }
  }
  EXPECT_EQ(frame, images.size());

  // keep = 2: only the two newest finished segments remain.
  TempDir again;
  o.path = again.file("rec.ccrec");
  o.keep = 2;
  RotatingRecorder recorder(o);
  for (std::size_t i = 0; i < images.size(); ++i) ASSERT_TRUE(recorder.append(Frame{images[i].view(), i, 0}));
  ASSERT_TRUE(recorder.finish());
  const std::uint64_t last = recorder.segments() - 1;
  int present = 0;
  for (std::uint64_t seg = 0; seg <= last; ++seg) present += std::filesystem::exists(recordingSegmentPath(o.path, seg));
  EXPECT_EQ(present, 2);
  EXPECT_TRUE(std::filesystem::exists(recordingSegmentPath(o.path, last)));
  EXPECT_TRUE(std::filesystem::exists(recordingSegmentPath(o.path, last - 1)));
}

TEST(RotatingRecorder, NeverOverwritesAnEarlierRecording) {
  TempDir dir;
  const RgbImage a = noise(8, 8, 1), b = noise(8, 8, 2);
  RecordOptions o;
  o.path = dir.file("rec.ccrec");
  o.codec = platform::RecordingCodec::Raw;
  for (const RgbImage* img : {&a, &b}) {  // two runs of the service
    RotatingRecorder recorder(o);
    ASSERT_TRUE(recorder.append(Frame{img->view(), 0, 0}));
    ASSERT_TRUE(recorder.finish());
  }
  for (auto [seg, img] : {std::pair{0, &a}, std::pair{1, &b}}) {
    auto source = platform::RecordingSource::open(recordingSegmentPath(o.path, seg));
    ASSERT_TRUE(source) << source.message();
    Frame f;
    ASSERT_EQ((*source)->next(f, 0), 0);
    EXPECT_TRUE(samePixels(f.image, img->view())) << "segment " << seg;
  }
}

TEST(RotatingRecorder, AnUnwritablePathFailsOnceAndNamesTheFile) {
  RecordOptions o;
  o.path = "/nonexistent-dir/rec.ccrec";
  RotatingRecorder recorder(o);
  const RgbImage img = noise(4, 4, 1);
  const Status s = recorder.append(Frame{img.view(), 0, 0});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("/nonexistent-dir/rec.ccrec"), std::string::npos) << s.message();
  EXPECT_TRUE(recorder.failed());
  EXPECT_FALSE(recorder.append(Frame{img.view(), 1, 0}));
}

}  // namespace
}  // namespace chromocap::firmware
