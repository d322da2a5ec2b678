// `chromocap calibrate` and `chromocap colours fit` end to end on the simulated inputs of
// `chromocap calibrate simulate`, and the profile they write read back; `calibrate hand --auto`
// against the end-to-end test database.
#include "cli_run.h"
#include "profile_file.h"

#include "chromocap/platform/capture/recording.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace chromocap {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
CliRun run(const std::string& args) { return testing::runCli(args); }

class CalibrationCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("chromocap_calib_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const CliRun sim = run("calibrate simulate -o " + dir_.string());
    ASSERT_EQ(sim.status, 0) << sim.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string at(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path CalibrationCli::dir_;

TEST_F(CalibrationCli, CameraDeskHandAndColoursLandInOneProfile) {
  const std::string profile = at("my.profile");
  CliRun cam = run("calibrate camera --images " + at("boards") + " --board chessboard:10x7:28 -o " + profile);
  ASSERT_EQ(cam.status, 0) << cam.output;
  EXPECT_NE(cam.output.find("RMS reprojection error"), std::string::npos);
  CliRun desk = run("calibrate desk --profile " + profile + " --image " + at("desk.png") + " --marker-mm 60");
  ASSERT_EQ(desk.status, 0) << desk.output;
  CliRun hand = run("calibrate hand --profile " + profile + " --length 187");
  ASSERT_EQ(hand.status, 0) << hand.output;
  Result<CalibrationProfile> measured = eval::loadProfile(profile);
  ASSERT_TRUE(measured && measured->handLengthMm) << measured.message();
  EXPECT_EQ(*measured->handLengthMm, 187.0f);
  CliRun colours = run("colours fit --photo " + at("glove.png") + " --box 187,0,241,273 -o " + at("glove.colours") +
                    " --profile " + profile + " --overlay " + at("overlay.png"));
  ASSERT_EQ(colours.status, 0) << colours.output;
  EXPECT_NE(colours.output.find("10 of 10 colours aligned"), std::string::npos) << colours.output;
  EXPECT_TRUE(fs::exists(at("overlay.png")));

  // §6.1.1: the 210 mm hand of flat-hand/ on this desk, through this camera and colour model.
  const char* db = std::getenv("CHROMOCAP_TEST_DB");
  ASSERT_NE(db, nullptr);
  CliRun autoHand = run("calibrate hand --auto --profile " + profile + " --db '" + db + "' folder:" + at("flat-hand"));
  ASSERT_EQ(autoHand.status, 0) << autoHand.output;
  EXPECT_NE(autoHand.output.find("<- nearest"), std::string::npos) << autoHand.output;

  Result<CalibrationProfile> p = eval::loadProfile(profile);
  ASSERT_TRUE(p) << p.message();
  ASSERT_TRUE(p->handLengthMm);
  EXPECT_LE(std::abs(*p->handLengthMm - 210.0f), 120.0f / 11.0f + 0.01f) << autoHand.output;
  EXPECT_LT(std::abs(p->camera.fx / 622.0 - 1), 0.005);
  EXPECT_LT(std::abs(p->camera.fy / 617.5 - 1), 0.005);
  ASSERT_TRUE(p->desk && p->colours && p->whiteBalance);
  // calibrate simulate's desk: targetPose((150, 100), 550, -0.8, 0.1, 0.05).
  const Vec3d trueNormal(-0.0336148, -0.719936, -0.693226);
  EXPECT_GT(p->desk->normal().dot(trueNormal), std::cos(0.5 * M_PI / 180));
  Result<std::optional<eval::SessionProfile>> session = eval::loadSessionProfile(profile);
  ASSERT_TRUE(session) << session.message();
  ASSERT_TRUE(session->has_value());
  EXPECT_TRUE((*session)->colours.has_value());
}

// §5.2's semi-automatic set-up from a camera: the frames of the countdown go to the preview
// with the box outlined, the last is the photograph (kept with --save-photo). A folder source
// stands in for the camera here (the VM tests drive vivid); a stream shorter than the
// countdown is an error that says how far it got.
TEST_F(CalibrationCli, ColoursFromALiveSourceWithAPreview) {
  const fs::path frames = dir_ / "live";
  fs::create_directories(frames);
  for (int i = 0; i < 3; ++i) fs::copy_file(at("glove.png"), frames / ("f" + std::to_string(i) + ".png"));
  const std::string common = " --source folder:" + frames.string() + " --box auto -o " + at("live.colours");
  CliRun live = run("colours fit" + common + " --countdown 3 --preview " + at("preview.png") + " --save-photo " +
                    at("taken.png"));
  ASSERT_EQ(live.status, 0) << live.output;
  EXPECT_NE(live.output.find("10 of 10 colours aligned"), std::string::npos) << live.output;
  const cv::Mat photo = cv::imread(at("glove.png")), taken = cv::imread(at("taken.png")), preview = cv::imread(at("preview.png"));
  ASSERT_FALSE(taken.empty());
  ASSERT_FALSE(preview.empty());
  EXPECT_EQ(cv::norm(photo, taken, cv::NORM_INF), 0.0);  // the photograph is the last frame
  cv::Mat diff;
  cv::absdiff(photo, preview, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 200);  // the box is drawn on the preview
  CliRun shortStream = run("colours fit" + common + " --countdown 10");
  EXPECT_EQ(shortStream.status, 1);
  EXPECT_NE(shortStream.output.find("the stream ended after 3 of the 10 countdown frames"), std::string::npos)
      << shortStream.output;
  CliRun noBox = run("colours fit --source folder:" + frames.string() + " --labels x.png -o " + at("x.colours"));
  EXPECT_EQ(noBox.status, 2);
}

TEST_F(CalibrationCli, ScribblesAndBadInputsNameTheFile) {
  CliRun labels = run("colours fit --photo " + at("glove.png") + " --labels " + at("glove-labels.png") + " -o " +
                   at("scribbled.colours"));
  ASSERT_EQ(labels.status, 0) << labels.output;
  CliRun noLabels = run("colours fit --photo " + at("glove.png") + " --labels " + at("missing.png") + " -o " + at("x.colours"));
  EXPECT_NE(noLabels.status, 0);
  EXPECT_NE(noLabels.output.find("missing.png"), std::string::npos) << noLabels.output;
  CliRun photoAsLabels = run("colours fit --photo " + at("glove.png") + " --labels " + at("glove.png") + " -o " + at("x.colours"));
  EXPECT_NE(photoAsLabels.status, 0);
  EXPECT_NE(photoAsLabels.output.find("is not grey"), std::string::npos) << photoAsLabels.output;
  // A profile cut short is refused, naming it.
  {
    std::ofstream cut(at("cut.profile"));
    cut << "chromocap-profile 1\ncamera width 640 height 480 fx 600 fy 600 cx 319.5 cy 239.5\n"
           "distortion k1 0 k2 0 p1 0 p2 0 k3 0\nhand len";
  }
  CliRun truncated = run("calibrate hand --profile " + at("cut.profile") + " --length 190");
  EXPECT_NE(truncated.status, 0);
  EXPECT_NE(truncated.output.find("cut.profile:4: field 'length': missing"), std::string::npos) << truncated.output;
  CliRun emptyFolder = run("calibrate camera --images " + at("nothing") + " -o " + at("n.profile"));
  EXPECT_NE(emptyFolder.status, 0);
  EXPECT_NE(emptyFolder.output.find("nothing: not a folder"), std::string::npos) << emptyFolder.output;
  EXPECT_FALSE(fs::exists(at("n.profile")));
}

// calibrate camera --source: the path a camera takes (platform FrameSource), fed by folders
// and a recording of the rendered boards.
TEST_F(CalibrationCli, CameraFromASourceKeepsDistinctViewsAndStops) {
  // Looping over the 12 views: every repeat is a near-duplicate; the timeout ends it.
  const CliRun looped = run("calibrate camera --source 'folder:" + at("boards") + "?loop=1' --boards 20 --timeout 4" +
                            " --board chessboard:10x7:28 -o " + at("live.profile"));
  ASSERT_EQ(looped.status, 0) << looped.output;
  EXPECT_NE(looped.output.find("board 1/20"), std::string::npos) << looped.output;
  EXPECT_NE(looped.output.find("near-duplicates skipped"), std::string::npos) << looped.output;
  EXPECT_NE(looped.output.find("time is up"), std::string::npos) << looped.output;
  EXPECT_EQ(looped.output.find("board 13/20"), std::string::npos) << looped.output;  // only 12 distinct
  Result<CalibrationProfile> p = eval::loadProfile(at("live.profile"));
  ASSERT_TRUE(p) << p.message();
  EXPECT_LT(std::abs(p->camera.fx / 622.0 - 1), 0.005);
  EXPECT_LT(std::abs(p->camera.fy / 617.5 - 1), 0.005);
  // Enough views: it stops there.
  const CliRun counted = run("calibrate camera --source folder:" + at("boards") +
                             " --boards 5 --board chessboard:10x7:28 -o " + at("five.profile"));
  ASSERT_EQ(counted.status, 0) << counted.output;
  EXPECT_NE(counted.output.find("board 5/5"), std::string::npos) << counted.output;
  EXPECT_NE(counted.output.find("5 views from 5 frames"), std::string::npos) << counted.output;
}

TEST_F(CalibrationCli, CameraFromASourceThatFailsNamesIt) {
  // No board in time: the desk photograph, looped.
  fs::create_directories(at("noboard"));
  fs::copy_file(at("desk.png"), at("noboard/desk.png"), fs::copy_options::overwrite_existing);
  const CliRun none = run("calibrate camera --source 'folder:" + at("noboard") + "?loop=1' --timeout 1" +
                          " --board chessboard:10x7:28 -o " + at("none.profile"));
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.output.find(at("noboard") + ": no board found in 1 s"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(at("none.profile")));
  // A camera that is not there.
  const CliRun missing = run("calibrate camera --source v4l2:/dev/video-not-here -o " + at("none.profile"));
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.output.find("/dev/video-not-here"), std::string::npos) << missing.output;
  // A source that fails mid-stream: a recording of the boards with a frame damaged after its
  // index was written (the reader checks each frame's CRC as it replays it).
  const std::string rec = at("boards.ccrec");
  {
    platform::RecordingInfo info;
    info.width = 640;
    info.height = 480;
    info.codec = platform::RecordingCodec::Raw;
    Result<std::unique_ptr<platform::RecordingWriter>> w = platform::RecordingWriter::create(rec, info);
    ASSERT_TRUE(w) << w.message();
    std::vector<fs::path> views;
    for (const auto& e : fs::directory_iterator(at("boards"))) views.push_back(e.path());
    std::sort(views.begin(), views.end());
    for (std::size_t i = 0; i < views.size(); ++i) {
      cv::Mat rgb;
      cv::cvtColor(cv::imread(views[i].string(), cv::IMREAD_COLOR), rgb, cv::COLOR_BGR2RGB);
      const Frame f{RgbImageView{rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step)}, i, 1000 * i};
      ASSERT_TRUE((*w)->append(f));
    }
    ASSERT_TRUE((*w)->finish());
  }
  {
    std::fstream f(rec, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(rec) * 2 / 3));
    const char junk[64] = {};
    f.write(junk, sizeof junk);
  }
  const CliRun damaged = run("calibrate camera --source recording:" + rec + " --boards 20 --board chessboard:10x7:28 -o " +
                             at("none.profile"));
  EXPECT_EQ(damaged.status, 1);
  EXPECT_NE(damaged.output.find(rec + ": "), std::string::npos) << damaged.output;
  EXPECT_NE(damaged.output.find("distinct board views)"), std::string::npos) << damaged.output;
  EXPECT_FALSE(fs::exists(at("none.profile")));
}

}  // namespace
}  // namespace chromocap
