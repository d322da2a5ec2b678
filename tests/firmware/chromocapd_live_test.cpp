// chromocapd in every live mode (issue 11), as systemd runs it: two gloves, one glove in two
// cameras and the body, each on its simulated sources, writing JSON lines (CAN needs vcan: the
// VM tests; its encoding is tests/platform/output/can_dbc_test); --stats per camera; SIGHUP
// from one glove to two; bad configurations refused with the key named.
#include "daemon_harness.h"
#include "json_lines.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <string>
#include <vector>

namespace chromocap::firmware {
namespace {

using namespace daemon_test;

constexpr int kStartMs = 120'000;  // opening a session fits the colour model on simulated frames
constexpr int kRunMs = 240'000;

using chromocap::testing::readJsonLines;

// Runs chromocapd on `config` until its frame limit; its log.
std::string runToEnd(const TempDir& dir, const std::string& config, int& status) {
  const std::string path = dir.file("chromocapd.conf"), log = dir.file("log");
  writeText(path, config);
  NotifySocket notify(dir.file("notify"));
  Daemon daemon({"--config", path}, notify.path(), log, 0);
  status = daemon.wait(kRunMs);
  return readAll(log);
}

TEST(ChromocapdLive, TwoGlovesReachTheSinkWithTheirHandIds) {
  TempDir dir;
  const std::string out = dir.file("hands.jsonl");
  int status = -1;
  const std::string log = runToEnd(dir,
                                   "database = " + env("CHROMOCAP_TEST_DB") + "\ndatabase2 = " + env("CHROMOCAP_TEST_DB_RIGHT") +
                                       "\nsource = sim:crossing\nframes = 30\nstats = 1\nsink = json:" + out + "\n",
                                   status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("tracking two hands from sim:crossing"), std::string::npos) << log;
  const std::vector<nlohmann::json> lines = readJsonLines(out);
  ASSERT_EQ(lines.size(), 62u) << log;  // 30 frames x 2 hands, then each hand's neutral pose
  int found[2] = {0, 0};
  for (std::size_t i = 0; i < 60; ++i) {
    ASSERT_EQ(lines[i].at("hand").get<int>(), static_cast<int>(i % 2));
    ASSERT_EQ(lines[i].at("frame"), lines[i - i % 2].at("frame"));  // both hands of one frame
    found[i % 2] += lines[i].at("found").get<bool>();
  }
  EXPECT_GE(found[0], 15) << log;
  EXPECT_GE(found[1], 15) << log;
  for (std::size_t i = 60; i < 62; ++i) {  // on the way out: 'no glove' for each hand id
    EXPECT_EQ(lines[i].at("hand").get<int>(), static_cast<int>(i - 60));
    EXPECT_FALSE(lines[i].at("found").get<bool>());
  }
}

TEST(ChromocapdLive, OneGloveInTwoCamerasIsPairedAndCountedPerCamera) {
  TempDir dir;
  const std::string out = dir.file("stereo.jsonl");
  int status = -1;
  const std::string log = runToEnd(dir,
                                   "database = " + env("CHROMOCAP_TEST_DB") +
                                       "\nsource = sim:medley\nsource2 = sim:medley\nframes = 45\nstats = 1\nsink = json:" +
                                       out + "\n",
                                   status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("tracking one hand, two cameras from sim:medley + sim:medley (camera 2)"), std::string::npos) << log;
  EXPECT_NE(log.find("; camera 2: "), std::string::npos) << log;  // --stats per camera
  const std::vector<nlohmann::json> lines = readJsonLines(out);
  ASSERT_EQ(lines.size(), 46u) << log;
  int found = 0;
  for (std::size_t i = 0; i < 45; ++i) found += lines[i].at("found").get<bool>();
  EXPECT_GE(found, 40) << log;
  EXPECT_FALSE(lines.back().at("found").get<bool>());
}

TEST(ChromocapdLive, TheBodyGoesOutAsJointsAndANeutralLastLine) {
  TempDir dir;
  const std::string out = dir.file("body.jsonl");
  int status = -1;
  const std::string log = runToEnd(dir,
                                   "database = " + env("CHROMOCAP_TEST_BODY_DB") + "\ngarment = " + garmentPath("shirt20.garment") +
                                       "\nsource = sim:reach\nsource2 = sim:reach\nframes = 30\nsink = json:" + out + "\n",
                                   status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("tracking body, two cameras"), std::string::npos) << log;
  const std::vector<nlohmann::json> lines = readJsonLines(out);
  ASSERT_EQ(lines.size(), 31u) << log;
  int found = 0;
  for (std::size_t i = 0; i < 30; ++i) {
    ASSERT_EQ(lines[i].at("joints").size(), 10u);
    ASSERT_EQ(lines[i].at("views").size(), 2u);
    if (!lines[i].at("found").get<bool>()) continue;
    ++found;
    const double z = lines[i].at("joints").at("Pelvis").at(2).get<double>();
    EXPECT_GT(z, 1500.0);  // the subject stands metres in front of the rig
    EXPECT_LT(z, 5000.0);
  }
  EXPECT_GE(found, 25) << log;
  EXPECT_FALSE(lines.back().at("found").get<bool>());
  for (const auto& [name, p] : lines.back().at("joints").items()) EXPECT_EQ(p.at(2).get<double>(), 0.0) << name;
}

// The sink stays open across the reload (its URI is unchanged, as the USB gadget's would be):
// one glove's lines, then both hands', then each hand id's neutral pose on the way out.
TEST(ChromocapdLive, SighupSwitchesFromOneGloveToTwoOnTheSameSink) {
  TempDir dir;
  const std::string path = dir.file("chromocapd.conf"), log = dir.file("log"), out = dir.file("poses.jsonl");
  writeText(path, "database = " + env("CHROMOCAP_TEST_DB") + "\nsource = sim:medley\npace = 30\nsink = json:" + out + "\n");
  NotifySocket notify(dir.file("notify"));
  Daemon daemon({"--config", path}, notify.path(), log, 0);
  ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  writeText(path, "database = " + env("CHROMOCAP_TEST_DB") + "\ndatabase2 = " + env("CHROMOCAP_TEST_DB_RIGHT") +
                      "\nsource = sim:crossing\npace = 30\nsink = json:" + out + "\n");
  daemon.signal(SIGHUP);
  ASSERT_TRUE(notify.waitFor("STATUS=reloaded", kStartMs)) << readAll(log);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  daemon.signal(SIGTERM);
  ASSERT_EQ(daemon.wait(30'000), 0) << readAll(log);
  const std::vector<nlohmann::json> lines = readJsonLines(out);  // parses: the file was never reopened
  ASSERT_GE(lines.size(), 6u) << readAll(log);
  EXPECT_EQ(lines.front().at("hand").get<int>(), 0);
  std::size_t firstRight = lines.size();
  for (std::size_t i = 0; i < lines.size() && firstRight == lines.size(); ++i)
    if (lines[i].at("hand").get<int>() == 1) firstRight = i;
  ASSERT_LT(firstRight, lines.size() - 2) << readAll(log);
  for (std::size_t i = firstRight; i < lines.size(); ++i)  // from then on, both hands in turn
    EXPECT_EQ(lines[i].at("hand").get<int>(), static_cast<int>((i - firstRight + 1) % 2)) << i;
  const nlohmann::json& last0 = lines[lines.size() - 2];
  const nlohmann::json& last1 = lines.back();
  EXPECT_EQ(last0.at("hand").get<int>(), 0);
  EXPECT_EQ(last1.at("hand").get<int>(), 1);
  EXPECT_FALSE(last0.at("found").get<bool>());
  EXPECT_FALSE(last1.at("found").get<bool>());
}

// The database watch covers the second glove's database too: cut, every hand is sent 'no
// glove'; renamed over by a valid one, the session reopens and both hands track again.
TEST(ChromocapdLive, TheSecondGlovesDatabaseIsWatchedToo) {
  TempDir dir;
  NotifySocket notify(dir.file("notify"));
  const std::string db2 = dir.file("right.chromodb"), poses = dir.file("poses.jsonl"), log = dir.file("log");
  fs::copy_file(env("CHROMOCAP_TEST_DB_RIGHT"), db2);
  Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--db2", db2, "--source", "sim:apart", "--pace", "30", "--sink",
                 "json:" + poses},
                notify.path(), log, 0);
  ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  fs::resize_file(db2, 1000);
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < until && readAll(log).find("not tracking on it") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_NE(readAll(log).find("chromocapd: database " + db2 + ": truncated while mapped"), std::string::npos) << readAll(log);
  const std::size_t mark = readAll(poses).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::string during = readAll(poses).substr(mark);
  EXPECT_NE(during.find("\"hand\":1"), std::string::npos) << during;  // both hand ids still reported ...
  EXPECT_EQ(during.find("\"found\":true"), std::string::npos) << during;  // ... as 'no glove'

  fs::copy_file(env("CHROMOCAP_TEST_DB_RIGHT"), db2 + ".new");
  fs::rename(db2 + ".new", db2);
  ASSERT_TRUE(notify.waitFor("STATUS=database reopened", kStartMs)) << readAll(log);
  const std::size_t mark2 = readAll(poses).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  EXPECT_NE(readAll(poses).substr(mark2).find("\"found\":true"), std::string::npos) << readAll(log);
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait(10'000), 0) << readAll(log);
}

TEST(ChromocapdLive, BadConfigurationsAreRefusedNamingTheKey) {
  const std::string db = "database = " + env("CHROMOCAP_TEST_DB") + "\n";
  const std::string profile = env("CHROMOCAP_SOURCE_DIR") + "/fuzz/corpus/profile/simulated.profile";
  struct Case {
    std::string config, says;
  };
  const std::vector<Case> cases = {
      {"database = " + env("CHROMOCAP_TEST_BODY_DB") + "\ngarment = " + garmentPath("shirt20.garment") + "\nsource = sim:reach\n",
       "give the second one with source2"},
      {db + "database2 = " + env("CHROMOCAP_TEST_DB") + "\ngarment2 = " + garmentPath("glove20.garment") + "\nsource = sim:crossing\n",
       "database2: "},
      {db + "source = folder:/nonexistent\nsource2 = folder:/nonexistent\n",
       "source2: two cameras need their stereo extrinsics: give profile"},
      {db + "profile = " + profile + "\nscale_hand = true\nsource = sim:medley\nsource2 = sim:medley\n",
       "profile: " + profile + ": field 'stereo'"},
      {db + "source = sim:medley\nsource2 = sim:alphabet\n", "source2 sim:alphabet: with source sim:medley"},
      {db + "garment2 = " + garmentPath("glove20-right.garment") + "\nsource = sim:medley\n", "garment2: "},
      // Camera 2's recording needs a camera 2, and camera 1's recording beside it.
      {db + "source = sim:medley\nrecord = /tmp/x.ccrec\nrecord2 = /tmp/y.ccrec\n",
       "record2: there is no second camera (give source2)"},
      {db + "source = sim:medley\nsource2 = sim:medley\nrecord2 = /tmp/y.ccrec\n",
       "record2: needs record (camera 1's recording)"},
  };
  for (const Case& c : cases) {
    TempDir dir;
    int status = -1;
    const std::string log = runToEnd(dir, c.config, status);
    EXPECT_EQ(status, 2) << c.config << "\n" << log;
    EXPECT_NE(log.find(c.says), std::string::npos) << c.config << "\n" << log;
  }
}

}  // namespace
}  // namespace chromocap::firmware
