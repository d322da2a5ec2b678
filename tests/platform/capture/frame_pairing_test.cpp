// Stereo pairing of unsynchronised cameras (§6.1.2: up to 30 ms apart) on synthetic
// timestamps: the rule alone, then PairingSource over two recordings with scripted clocks.
#include "chromocap/platform/capture/frame_pairing.h"

#include "chromocap/platform/capture/recording.h"
#include "test_dir.h"

#include <gtest/gtest.h>

namespace chromocap::platform {
namespace {

constexpr std::uint64_t kMs = 1'000'000;
using D = TimestampPairer::Decision;

TEST(TimestampPairer, PairsWithinTheWindowAndDropsTheOlderOtherwise) {
  TimestampPairer p(30 * kMs);
  EXPECT_EQ(p.decide(100 * kMs, 100 * kMs), D::Pair);
  EXPECT_EQ(p.decide(100 * kMs, 130 * kMs), D::Pair);  // the window is inclusive
  EXPECT_EQ(p.decide(130 * kMs, 100 * kMs), D::Pair);
  EXPECT_EQ(p.decide(100 * kMs, 131 * kMs), D::DropA);
  EXPECT_EQ(p.decide(200 * kMs, 100 * kMs), D::DropB);
}

// A recording whose frames carry the given timestamps; the pixel value is the frame number.
std::unique_ptr<FrameSource> camera(const std::string& path, const std::vector<std::uint64_t>& ts) {
  auto w = RecordingWriter::create(path, {4, 2, RecordingCodec::Raw, ""});
  EXPECT_TRUE(w);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    RgbImage img(4, 2);
    std::fill(img.data(), img.data() + 24, static_cast<std::uint8_t>(i));
    EXPECT_TRUE((*w)->append(Frame{img.view(), i, ts[i]}));
  }
  EXPECT_TRUE((*w)->finish());
  auto r = RecordingSource::open(path);
  EXPECT_TRUE(r) << r.message();
  return std::move(r.value());
}

TEST(PairingSource, PairsDriftingCamerasAndReportsOffsets) {
  testing::TestDir dir;
  // A at 30 fps; B at 30 fps started 12 ms later, then B stalls (a 100 ms gap), then resumes.
  std::vector<std::uint64_t> a, b;
  for (int i = 0; i < 8; ++i) a.push_back(1000 * kMs + i * 33 * kMs);
  for (int i : {0, 1, 2}) b.push_back(1012 * kMs + i * 33 * kMs);
  for (int i : {6, 7}) b.push_back(1012 * kMs + i * 33 * kMs);
  PairingSource pairs(camera(dir.file("a.ccrec"), a), camera(dir.file("b.ccrec"), b), 30 * kMs);
  FramePair p;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> got;
  while (pairs.nextPair(p, 0) == 0) {
    got.emplace_back(p.a.sequence, p.b.sequence);
    EXPECT_EQ(p.offsetNs, 12 * static_cast<std::int64_t>(kMs));
    EXPECT_EQ(p.a.image.data[0], p.a.sequence);  // each view still shows its own frame
    EXPECT_EQ(p.b.image.data[0], p.b.sequence);
  }
  // B's frames 3..5 never came: A's frames 3, 4, 5 are dropped, pairing resumes at 6.
  EXPECT_EQ(got, (std::vector<std::pair<std::uint64_t, std::uint64_t>>{{0, 0}, {1, 1}, {2, 2}, {6, 3}, {7, 4}}));
  EXPECT_EQ(pairs.droppedA(), 3u);
  EXPECT_EQ(pairs.droppedB(), 0u);
  EXPECT_EQ(pairs.lastOffsetNs(), 12 * static_cast<std::int64_t>(kMs));
  EXPECT_NE(pairs.lastError().find("a.ccrec"), std::string::npos);  // the camera that ran out first
}

TEST(PairingSource, NegativeOffsetWhenTheSecondCameraLeads) {
  testing::TestDir dir;
  PairingSource pairs(camera(dir.file("a.ccrec"), {500 * kMs, 533 * kMs}),
                      camera(dir.file("b.ccrec"), {480 * kMs, 513 * kMs}), 30 * kMs);
  FramePair p;
  ASSERT_EQ(pairs.nextPair(p, 0), 0);
  EXPECT_EQ(p.offsetNs, -20 * static_cast<std::int64_t>(kMs));
  ASSERT_EQ(pairs.nextPair(p, 0), 0);
  EXPECT_EQ(pairs.nextPair(p, 0), kErrEndOfStream);
}

}  // namespace
}  // namespace chromocap::platform
