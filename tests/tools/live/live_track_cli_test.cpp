// `chromocap track` in every live mode, as a user runs it (issue 11): the simulated sources of
// each mode, JSON lines read back and scored against the simulator's ground truth.
//   - two gloves: both tracked, each keeping its identity through the crossing sequence;
//   - one glove in two cameras: the wrist depth better than one camera's, in sync and with
//     camera 2 30 ms late (the pairing's offset into the two-view IK);
//   - the body: joints within `chromocap body evaluate`'s accuracy on the same frames, BVH out;
//   - bad set-ups refused with the option at fault named.
#include "../calib/cli_run.h"
#include "json_lines.h"
#include "test_files.h"

#include "assets.h"
#include "sim/two_hand_simulator.h"
#include "two_hand_sequence.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace chromocap {
namespace {

namespace fs = std::filesystem;
using testing::runCli;

using testing::env;
using testing::garmentPath;
using testing::readJsonLines;
using testing::TempDir;

double meanDistance(const nlohmann::json& joints2, const Joints2& truth) {
  double sum = 0;
  for (std::size_t j = 0; j < truth.size(); ++j)
    sum += std::hypot(joints2.at(j).at(0).get<double>() - truth[j].x(), joints2.at(j).at(1).get<double>() - truth[j].y());
  return sum / static_cast<double>(truth.size());
}

TEST(LiveTrack, TwoGlovesKeepTheirIdentitiesThroughACrossing) {
  TempDir dir;
  const std::string out = dir.file("hands.jsonl");
  const testing::CliRun run = runCli("track sim:crossing --frames 60 --db '" + env("CHROMOCAP_TEST_DB") + "' --db2 '" +
                                     env("CHROMOCAP_TEST_DB_RIGHT") + "' --sink json:" + out);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("tracking two hands"), std::string::npos) << run.output;
  const std::vector<nlohmann::json> lines = readJsonLines(out);
  ASSERT_EQ(lines.size(), 120u);  // one line per hand and frame

  // The truth of the very frames the command rendered (evaluate --hands 2 renders the same).
  const HandModel left = HandModel::create(190.0f, HandSide::kLeft), right = HandModel::create(190.0f, HandSide::kRight);
  Result<Garment> g0 = eval::loadGarment(garmentPath("glove20.garment"));
  Result<Garment> g1 = eval::loadGarment(garmentPath("glove20-right.garment"));
  ASSERT_TRUE(g0 && g1);
  sim::TwoHandSimulator simulator({sim::SimulatedHand{&left, *g0}, sim::SimulatedHand{&right, *g1}}, {});
  Result<poses::TwoHandSequence> seq = poses::TwoHandSequence::make("crossing", 60, 1);
  ASSERT_TRUE(seq) << seq.message();
  std::array<int, 2> found{}, kept{};
  for (int i = 0; i < 60; ++i) {
    const sim::TwoHandFrame f = simulator.render(*seq, i);
    for (int k = 0; k < 2; ++k) {
      const nlohmann::json& line = lines[static_cast<std::size_t>(2 * i + k)];
      ASSERT_EQ(line.at("frame").get<int>(), i);
      const int hand = line.at("hand").get<int>();  // hand 0 left, hand 1 right, both every frame
      ASSERT_EQ(hand, k);
      if (!line.at("found").get<bool>()) continue;
      ++found[static_cast<std::size_t>(hand)];
      const double own = meanDistance(line.at("joints2"), f.truth[static_cast<std::size_t>(hand)].joints2);
      const double other = meanDistance(line.at("joints2"), f.truth[static_cast<std::size_t>(1 - hand)].joints2);
      kept[static_cast<std::size_t>(hand)] += own < other;
    }
  }
  std::printf("crossing, 60 frames: hand 0 found %d, identity kept %d; hand 1 found %d, kept %d\n", found[0], kept[0],
              found[1], kept[1]);
  for (int h = 0; h < 2; ++h) {
    SCOPED_TRACE("hand " + std::to_string(h));
    EXPECT_GE(found[static_cast<std::size_t>(h)], 45);  // 3 frames in 4
    EXPECT_GE(kept[static_cast<std::size_t>(h)], found[static_cast<std::size_t>(h)] * 95 / 100);
  }
}

// Mean |z_est - z_true| of the wrist over the frames found, against `chromocap simulate`'s
// truth.jsonl (camera 1 renders exactly what the one-camera simulator renders).
double wristDepthError(const std::string& jsonl, const std::vector<nlohmann::json>& truth, int& found) {
  const std::vector<nlohmann::json> lines = readJsonLines(jsonl);
  EXPECT_EQ(lines.size(), truth.size());
  double sum = 0;
  found = 0;
  for (std::size_t i = 0; i < lines.size() && i < truth.size(); ++i) {
    if (!lines[i].at("found").get<bool>()) continue;
    ++found;
    sum += std::abs(lines[i].at("joints3").at(0).at(2).get<double>() - truth[i].at("joints3").at(0).at(2).get<double>());
  }
  return found > 0 ? sum / found : 1e9;
}

TEST(LiveTrack, TwoCamerasPlaceTheWristDepthBetterThanOne) {
  TempDir dir;
  const std::string db = env("CHROMOCAP_TEST_DB");
  ASSERT_EQ(runCli("simulate --sequence medley --frames 60 -o '" + dir.file("truth") + "'").status, 0);
  const std::vector<nlohmann::json> truth = readJsonLines(dir.file("truth/truth.jsonl"));
  ASSERT_EQ(truth.size(), 60u);
  const std::string common = "track sim:medley --frames 60 --db '" + db + "' --sink json:";
  const testing::CliRun one = runCli(common + dir.file("one.jsonl"));
  ASSERT_EQ(one.status, 0) << one.output;
  const testing::CliRun two = runCli(common + dir.file("two.jsonl") + " --source2 sim:medley");
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_NE(two.output.find("tracking one hand, two cameras"), std::string::npos) << two.output;
  const testing::CliRun late = runCli(common + dir.file("late.jsonl") + " --source2 sim:medley --offset-ms 30");
  ASSERT_EQ(late.status, 0) << late.output;
  int foundOne = 0, foundTwo = 0, foundLate = 0;
  const double eOne = wristDepthError(dir.file("one.jsonl"), truth, foundOne);
  const double eTwo = wristDepthError(dir.file("two.jsonl"), truth, foundTwo);
  const double eLate = wristDepthError(dir.file("late.jsonl"), truth, foundLate);
  std::printf("wrist depth error: one camera %.1f mm (%d found), two %.1f mm (%d), camera 2 30 ms late %.1f mm (%d)\n",
              eOne, foundOne, eTwo, foundTwo, eLate, foundLate);
  EXPECT_GE(foundTwo, 55);
  EXPECT_GE(foundLate, 55);
  // The bounds of tests/tools/stereo/stereo_end_to_end_test, now through the live seam.
  EXPECT_LT(eTwo, 20.0);
  EXPECT_LT(eTwo, 0.5 * eOne);
  EXPECT_LT(eLate, 20.0);
  EXPECT_LT(eLate, eOne);
}

// RMS over the frames found and the ten joints, against `chromocap body simulate`'s truth.
double bodyRms(const std::vector<nlohmann::json>& lines, const std::vector<nlohmann::json>& truth, int& found) {
  double sum = 0;
  int n = 0;
  found = 0;
  for (std::size_t i = 0; i < lines.size() && i < truth.size(); ++i) {
    if (!lines[i].at("found").get<bool>()) continue;
    ++found;
    for (const auto& [name, p] : truth[i].at("joints").items()) {
      const auto& e = lines[i].at("joints").at(name);
      for (int a = 0; a < 3; ++a) {
        const double d = e.at(static_cast<std::size_t>(a)).get<double>() - p.at(static_cast<std::size_t>(a)).get<double>();
        sum += d * d;
      }
      ++n;
    }
  }
  return n > 0 ? std::sqrt(sum / n) : 1e9;
}

TEST(LiveTrack, TheBodyInTwoCamerasGivesJointsWithinTheEvaluateCommandsAccuracy) {
  TempDir dir;
  const std::string db = env("CHROMOCAP_TEST_BODY_DB"), shirt = garmentPath("shirt20.garment");
  ASSERT_EQ(runCli("body simulate --sequence reach --lamp --frames 60 -o '" + dir.file("truth") + "'").status, 0);
  const std::vector<nlohmann::json> truth = readJsonLines(dir.file("truth/truth.jsonl"));
  ASSERT_EQ(truth.size(), 60u);
  const testing::CliRun run = runCli("track sim:reach --lamp --max-frames 60 --db '" + db + "' --garment '" + shirt +
                                     "' --source2 sim:reach --sink json:" + dir.file("body.jsonl") + " --bvh " +
                                     dir.file("body.bvh"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("tracking body, two cameras"), std::string::npos) << run.output;
  const std::vector<nlohmann::json> lines = readJsonLines(dir.file("body.jsonl"));
  ASSERT_EQ(lines.size(), 60u);
  int found = 0;
  const double rms = bodyRms(lines, truth, found);

  const testing::CliRun evaluate = runCli("body evaluate --db '" + db + "' --sequences reach --frames 60");
  ASSERT_EQ(evaluate.status, 0) << evaluate.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(evaluate.output, m, std::regex(R"(reach\s+prior\+wb\s+(\d+)\s+(\d+)\s+([\d.]+))")))
      << evaluate.output;
  const double evaluated = std::stod(m[3]);
  std::printf("body RMS joint error: track %.1f mm (%d of 60 found), body evaluate %.1f mm\n", rms, found, evaluated);
  EXPECT_GE(found, std::stoi(m[2]));
  EXPECT_LE(rms, evaluated + 0.5);  // the same tracker on the same frames: the evaluate's accuracy
  EXPECT_LE(rms, 30.0);             // issue 11's target

  std::ifstream bvh(dir.file("body.bvh"));
  std::stringstream text;
  text << bvh.rdbuf();
  EXPECT_EQ(text.str().rfind("HIERARCHY", 0), 0u);
  EXPECT_NE(text.str().find("Frames: 60"), std::string::npos);
}

TEST(LiveTrack, BadSetUpsAreRefusedNamingTheOption) {
  TempDir dir;
  const std::string db = env("CHROMOCAP_TEST_DB"), right = env("CHROMOCAP_TEST_DB_RIGHT");
  const std::string body = env("CHROMOCAP_TEST_BODY_DB"), shirt = garmentPath("shirt20.garment");
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      // A shirt with one camera.
      {"track sim:reach --db '" + body + "' --garment '" + shirt + "'", "give the second one with --source2"},
      // A second database of the first one's side.
      {"track sim:crossing --db '" + db + "' --db2 '" + db + "' --garment2 '" + garmentPath("glove20.garment") + "'",
       "--db2: "},
      // Two cameras without their extrinsics (a real second camera, no profile).
      {"track folder:'" + dir.file("") + "' --db '" + db + "' --source2 folder:'" + dir.file("") + "'",
       "--source2: two cameras need their stereo extrinsics: give --profile"},
      // Two gloves and two cameras at once.
      {"track sim:medley --db '" + db + "' --db2 '" + right + "' --source2 sim:medley", "--source2: two gloves"},
      // A body goes to JSON or CAN, not to the hand's HID reports.
      {"track sim:reach --db '" + body + "' --garment '" + shirt + "' --source2 sim:reach --sink hid:", "--sink hid:"},
      // BVH is the body's.
      {"track sim:medley --db '" + db + "' --bvh " + dir.file("x.bvh"), "--bvh:"},
  };
  for (const Case& c : cases) {
    const testing::CliRun run = runCli(c.args);
    EXPECT_EQ(run.status, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.says), std::string::npos) << c.args << "\n" << run.output;
  }
}

}  // namespace
}  // namespace chromocap
