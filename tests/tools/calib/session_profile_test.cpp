// openSession with --profile: the tracker takes the profile's camera, colour model and white
// balance (from the first frame); a bad profile fails naming the file.
#include "assets.h"
#include "colour_calibration.h"
#include "profile_file.h"
#include "session.h"
#include "sim/frame_simulator.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace chromocap {
namespace {

namespace fs = std::filesystem;

std::string testDatabase() {
  const char* path = std::getenv("CHROMOCAP_TEST_DB");
  return path ? path : "";
}

int glovePixelsWith(const std::string& profilePath) {
  eval::SessionOptions options;
  options.database = testDatabase();
  options.profile = profilePath;
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(options);
  EXPECT_TRUE(session) << session.message();
  if (!session) return -1;
  eval::Session& s = **session;
  sim::FrameSimulator simulator(s.model, s.garment, sim::SimulationConfig{});
  const sim::SimulatedFrame frame = simulator.renderPose(HandModel::neutralPose(), 0);
  Frame f;
  f.image = frame.image.view();
  s.tracker->track(f);
  return s.tracker->diagnostics().glovePixels;
}

TEST(SessionProfile, TheTrackerUsesTheProfilesCameraColoursAndWhiteBalance) {
  const fs::path dir = fs::temp_directory_path() / ("chromocap_session_profile_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CalibrationProfile p;
  p.camera.fx = 640.0;
  p.camera.fy = 636.0;
  Result<ColourModel> colours = eval::fitColourModelFromSimulation(HandModel::create(), defaultGlove(), 3);
  ASSERT_TRUE(colours) << colours.message();
  p.colours = *colours;
  p.whiteBalance = Mat3f::Identity();
  const std::string good = (dir / "good.profile").string();
  ASSERT_TRUE(eval::saveProfile(good, p));

  eval::SessionOptions options;
  options.database = testDatabase();
  options.profile = good;
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(options);
  ASSERT_TRUE(session) << session.message();
  EXPECT_EQ((*session)->tracker->camera().fx, 640.0);
  EXPECT_EQ((*session)->colours.colours[3].mean, colours->colours[3].mean);

  // A white balance that darkens everything fourfold leaves the glove unrecognised: the W of
  // the profile is applied from the first frame.
  const int balanced = glovePixelsWith(good);
  p.whiteBalance = 0.25f * Mat3f::Identity();
  const std::string dark = (dir / "dark.profile").string();
  ASSERT_TRUE(eval::saveProfile(dark, p));
  const int darkened = glovePixelsWith(dark);
  EXPECT_GT(balanced, 1000);
  EXPECT_LT(darkened, balanced / 10);

  p.handLengthMm = 230.0f;  // the test database is built for 190 mm
  const std::string big = (dir / "big-hand.profile").string();
  ASSERT_TRUE(eval::saveProfile(big, p));
  options.profile = big;
  Result<std::unique_ptr<eval::Session>> wrongSize = eval::openSession(options);
  ASSERT_FALSE(wrongSize);
  EXPECT_NE(wrongSize.message().find("hand length 230"), std::string::npos) << wrongSize.message();
  EXPECT_NE(wrongSize.message().find("--hand-length"), std::string::npos);
  // Asked for, the 190 mm database tracks a 230 mm hand model (placement scaled, §6.1.1).
  options.scaleHand = true;
  Result<std::unique_ptr<eval::Session>> scaled = eval::openSession(options);
  ASSERT_TRUE(scaled) << scaled.message();
  EXPECT_EQ((*scaled)->model.handLengthMm(), 230.0f);
  EXPECT_EQ((*scaled)->tracker->model().handLengthMm(), 230.0f);
  options.scaleHand = false;
  {
    std::ofstream bad(dir / "bad.profile");
    bad << "chromocap-profile 1\ncamera width 640 height 480 fx 600 fy 600 cx 319.5 cy 239.5\nend\n";
  }
  options.profile = (dir / "bad.profile").string();
  Result<std::unique_ptr<eval::Session>> refused = eval::openSession(options);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.message(), options.profile + ": field 'distortion': missing");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace chromocap
