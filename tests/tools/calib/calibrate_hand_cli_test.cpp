// `chromocap calibrate hand --auto` end to end: simulated frames of a 250 mm hand flat on a
// known desk in a folder, a profile with that desk, the 190 mm test database; the length
// stored must be within one step of 250 mm, and `track` must then ask for --scale-hand.
#include "flat_hand_scene.h"
#include "cli_run.h"
#include "profile_file.h"

#include "chromocap/garment.h"
#include "chromocap/platform/png_file.h"

#include "assets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace chromocap {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
CliRun run(const std::string& args) { return testing::runCli(args); }

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

class CalibrateHandCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("chromocap_hand_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "flat");
    fs::create_directories(dir_ / "blank");
    Result<Garment> glove = eval::loadGarment(eval::defaultGarmentPath());
    ASSERT_TRUE(glove) << glove.message();
    const std::vector<RgbImage> frames = testing::flatHandFrames(250.0f, *glove, 4);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      ASSERT_TRUE(platform::writePng((dir_ / "flat" / ("f" + std::to_string(i) + ".png")).string(), frames[i].view()));
      ASSERT_TRUE(platform::writePng((dir_ / "blank" / ("b" + std::to_string(i) + ".png")).string(),
                                     RgbImage(640, 480).view()));
    }
    CalibrationProfile p;  // the simulator's camera (CameraIntrinsics' default)
    ASSERT_TRUE(eval::saveProfile((dir_ / "no-desk.profile").string(), p));
    p.desk = testing::flatHandDesk();
    p.handLengthMm = 190.0f;
    ASSERT_TRUE(eval::saveProfile((dir_ / "my.profile").string(), p));
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string db() {
    const char* path = std::getenv("CHROMOCAP_TEST_DB");
    return quoted(path ? path : "");
  }
  fs::path dir_;
};

TEST_F(CalibrateHandCli, FindsTheLengthAndStoresIt) {
  const std::string profile = quoted(dir_ / "my.profile");
  const CliRun r = run("calibrate hand --auto --profile " + profile + " --db " + db() + " folder:" + quoted(dir_ / "flat"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("<- nearest"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("290.0"), std::string::npos) << r.output;  // the table's last size
  Result<CalibrationProfile> p = eval::loadProfile((dir_ / "my.profile").string());
  ASSERT_TRUE(p) << p.message();
  ASSERT_TRUE(p->handLengthMm);
  EXPECT_LE(std::abs(*p->handLengthMm - 250.0f), 120.0f / 11.0f + 0.01f) << *p->handLengthMm;

  // The 190 mm database now needs to be asked to track that hand.
  const std::string track = "track --max-frames 1 --sink json:/dev/null --db " + db() + " --profile " + profile +
                            " folder:" + quoted(dir_ / "flat");
  const CliRun refused = run(track);
  EXPECT_NE(refused.status, 0);
  EXPECT_NE(refused.output.find("--scale-hand"), std::string::npos) << refused.output;
  const CliRun scaled = run(track + " --scale-hand");
  EXPECT_EQ(scaled.status, 0) << scaled.output;
  EXPECT_NE(scaled.output.find("glove lost in 0"), std::string::npos) << scaled.output;

#ifdef CHROMOCAPD_PATH
  // The appliance the same way: refused with the flag named, then tracking with it.
  const std::string daemon = "'" + std::string(CHROMOCAPD_PATH) + "' --frames 2 --sink json:- --db " + db() +
                             " --profile " + profile + " --source folder:" + quoted(dir_ / "flat");
  const CliRun daemonRefused = testing::runCommand(daemon);
  EXPECT_EQ(daemonRefused.status, 2) << daemonRefused.output;
  EXPECT_NE(daemonRefused.output.find("--scale-hand"), std::string::npos) << daemonRefused.output;
  const CliRun daemonScaled = testing::runCommand(daemon + " --scale-hand");
  EXPECT_EQ(daemonScaled.status, 0) << daemonScaled.output;
  EXPECT_NE(daemonScaled.output.find("\"found\":true"), std::string::npos) << daemonScaled.output;
#endif
}

TEST_F(CalibrateHandCli, BadInputsNameWhatIsWrong) {
  const std::string flat = " folder:" + quoted(dir_ / "flat");
  const CliRun noDesk = run("calibrate hand --auto --profile " + quoted(dir_ / "no-desk.profile") + " --db " + db() + flat);
  EXPECT_EQ(noDesk.status, 2);
  EXPECT_NE(noDesk.output.find("no-desk.profile: no desk plane"), std::string::npos) << noDesk.output;
  const CliRun blank = run("calibrate hand --auto --profile " + quoted(dir_ / "my.profile") + " --db " + db() +
                           " folder:" + quoted(dir_ / "blank"));
  EXPECT_EQ(blank.status, 1);
  EXPECT_NE(blank.output.find("blank: the glove was tracked in fewer than half"), std::string::npos) << blank.output;
  const CliRun missing = run("calibrate hand --auto --profile " + quoted(dir_ / "my.profile") + " --db " + db() +
                             " folder:" + quoted(dir_ / "nothing"));
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.output.find("nothing"), std::string::npos) << missing.output;
  const CliRun both = run("calibrate hand --auto --length 190 --profile " + quoted(dir_ / "my.profile") + flat);
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.output.find("either --length MM or --auto"), std::string::npos) << both.output;
  const CliRun noDb = run("calibrate hand --auto --profile " + quoted(dir_ / "my.profile") + flat);
  EXPECT_EQ(noDb.status, 2);
  EXPECT_NE(noDb.output.find("--auto needs --db"), std::string::npos) << noDb.output;
}

}  // namespace
}  // namespace chromocap
