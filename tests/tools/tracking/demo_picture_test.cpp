// The demo's pictures on the real pipeline (the CLI-built test database, the simulator, the
// tracker): the strip of hand-cropped tiles has its size and shows the hand in every panel,
// and the overlay video gets every frame.
#include "test_session.h"
#include "hand_tile.h"
#include "sequence.h"
#include "sequence_run.h"
#include "session.h"
#include "video_file.h"

#include <opencv2/videoio.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include <unistd.h>

namespace chromocap {
namespace {

class DemoPicture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { testing::openTestSession(session_); }
  static void TearDownTestSuite() { delete session_; }

  eval::SequenceRun run(const char* name, int frames, const eval::RunOptions& options) {
    eval::Session& s = *session_;
    s.tracker->reset();
    eval::SequenceRunner runner(s.model, s.garment, s.tracker->camera());
    auto seq = poses::Sequence::make(name, frames, 5);
    EXPECT_TRUE(seq) << seq.message();
    eval::SimulatedFrameSource source(s.model, s.garment, sim::SimulationConfig{}, std::move(seq.value()));
    return runner.run(*s.tracker, source, options);
  }
  static eval::Session* session_;
};
eval::Session* DemoPicture::session_ = nullptr;

bool same(const std::uint8_t* p, eval::Rgb c) { return p[0] == c[0] && p[1] == c[1] && p[2] == c[2]; }

// Pixels of the square panel at (x0, y0) painted in one of the garment's colours.
int gloveColoured(const RgbImage& strip, int x0, int y0, int panel, const Garment& garment) {
  int n = 0;
  for (int y = 0; y < panel; ++y)
    for (int x = 0; x < panel; ++x)
      for (const auto& albedo : garment.albedo)
        if (same(strip.view().pixel(x0 + x, y0 + y), albedo)) {
          ++n;
          break;
        }
  return n;
}

TEST_F(DemoPicture, StripOfHandTilesShowsTheGloveInEveryTile) {
  eval::RunOptions options;
  options.stripTiles = 6;
  options.panel = 200;
  const eval::SequenceRun r = run("medley", 24, options);
  ASSERT_EQ(r.metrics.found, r.metrics.frames);
  const int panel = 200, tileWidth = 3 * panel + 2 * eval::HandTileRenderer::kGap;
  EXPECT_EQ(r.strip.width(), 2 * tileWidth + eval::kStripGap);
  EXPECT_EQ(r.strip.height(), 3 * panel + 2 * eval::kStripGap);
  const Garment& garment = session_->garment;
  for (int tile = 0; tile < 6; ++tile) {
    const int x0 = (tile % 2) * (tileWidth + eval::kStripGap), y0 = (tile / 2) * (panel + eval::kStripGap);
    const int idPanel = x0 + 2 * (panel + eval::HandTileRenderer::kGap);
    // The crop is around the hand, so the classified glove fills a good part of the id panel
    // (a whole 640x480 frame would leave it under 5%).
    const int glove = gloveColoured(r.strip, idPanel, y0, panel, garment);
    EXPECT_GT(glove, panel * panel / 8) << "tile " << tile;
    // The truth panel is the frame, not the id map: it has almost no exact garment colours
    // but is not blank either.
    EXPECT_LT(gloveColoured(r.strip, x0, y0, panel, garment), glove / 4) << "tile " << tile;
    // The estimate panel differs from the truth panel: the tracked hand is drawn over it.
    int differ = 0;
    for (int y = 20; y < panel; ++y)
      for (int x = 0; x < panel; ++x)
        differ += !std::equal(r.strip.view().pixel(x0 + x, y0 + y), r.strip.view().pixel(x0 + x, y0 + y) + 3,
                              r.strip.view().pixel(x0 + panel + eval::HandTileRenderer::kGap + x, y0 + y));
    EXPECT_GT(differ, panel * panel / 10) << "tile " << tile;
  }
}

// The crop holds every true joint with a margin, whatever the estimate.
TEST(HandSquare, HoldsTheTrueJointsWithAMargin) {
  Joints2 truth;
  for (std::size_t i = 0; i < truth.size(); ++i) truth[i] = Vec2f(300.0f + 4.0f * i, 200.0f + 2.0f * i);
  TrackedPose lost;  // not found: only the truth counts
  const eval::SquareCrop crop = eval::handSquare(truth, lost, 0.15f, 10.0f);
  EXPECT_NEAR(crop.side, 80.0f * 1.3f, 1e-3f);
  for (const Vec2f& j : truth) {
    const Vec2f p = crop.toPanel(j, 200);
    EXPECT_GE(p.x(), 0.15f / 1.3f * 200 - 1e-3f);
    EXPECT_LE(p.x(), 200 - 0.15f / 1.3f * 200 + 1e-3f);
    EXPECT_GE(p.y(), 0.0f);
    EXPECT_LE(p.y(), 200.0f);
  }
  EXPECT_NEAR(eval::handSquare(truth, lost, 0.15f, 400.0f).side, 400.0f, 1e-3f);
}

TEST_F(DemoPicture, WholeFrameStripKeepsItsLayout) {
  eval::RunOptions options;
  options.stripTiles = 6;
  options.stripStyle = eval::StripStyle::kWholeFrames;
  const eval::SequenceRun r = run("rigid", 12, options);
  const CameraIntrinsics& camera = session_->tracker->camera();
  EXPECT_EQ(r.strip.width(), 6 * camera.width / 2);
  EXPECT_EQ(r.strip.height(), camera.height);
}

TEST_F(DemoPicture, OverlayVideoHasEveryFrame) {
  const CameraIntrinsics& camera = session_->tracker->camera();
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("chromocap-demo-" + std::to_string(::getpid()) + ".mp4");
  auto video = eval::VideoFileWriter::open(path.string(), camera.width, camera.height, 30.0);
  ASSERT_TRUE(video) << video.message();
  eval::RunOptions options;
  options.stripTiles = 0;
  int called = 0;
  options.overlayFrame = [&](const RgbImage& picture) {
    ++called;
    return (*video)->write(picture.view());
  };
  const eval::SequenceRun r = run("open-close", 15, options);
  ASSERT_TRUE(r.overlayStatus) << r.overlayStatus.message();
  ASSERT_TRUE((*video)->close());
  EXPECT_EQ(called, 15);
  cv::VideoCapture capture(path.string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), 15);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)), camera.width);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)), camera.height);
  std::filesystem::remove(path);
}

// A failing writer stops the calls after the first failure and the run reports it.
TEST_F(DemoPicture, OverlayFailureIsReportedOnce) {
  eval::RunOptions options;
  options.stripTiles = 0;
  int called = 0;
  options.overlayFrame = [&](const RgbImage&) {
    ++called;
    return Status::error("disk full");
  };
  const eval::SequenceRun r = run("rigid", 6, options);
  EXPECT_EQ(called, 1);
  EXPECT_EQ(r.overlayStatus.message(), "disk full");
  EXPECT_EQ(r.metrics.frames, 6);
}

}  // namespace
}  // namespace chromocap
