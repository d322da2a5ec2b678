#include "appliance_config.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace chromocap::firmware {
namespace {

TEST(ApplianceConfig, ParsesEveryKeyAndKeepsWhatTheTextDoesNotSet) {
  ApplianceConfig c;
  c.garment = "kept.garment";
  const Status s = parseApplianceConfig(
      "# chromocapd.conf\n"
      "database = /var/lib/chromocap/hand.chromodb\n"
      "source = v4l2:/dev/video0?width=640&height=480\n"
      "sink = hid:\n"
      "sink = can:can0?base=0x300   # a second output\n"
      "frames = 0\nneighbours = 12\nsequence = alphabet\nlookup = brute-force\nrerank = 100\n"
      "profile = /etc/chromocap/desk.profile\nscale_hand = yes\nrecord_codec = raw\nstatic_camera = true\n"
      "hypotheses = cluster, previous\n",
      "test.conf", c);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(c.database, "/var/lib/chromocap/hand.chromodb");
  EXPECT_EQ(c.source, "v4l2:/dev/video0?width=640&height=480");
  ASSERT_EQ(c.sinks.size(), 2u);
  EXPECT_EQ(c.sinks[1], "can:can0?base=0x300");
  EXPECT_EQ(c.neighbours, 12);
  EXPECT_EQ(c.sequence, "alphabet");
  EXPECT_EQ(c.garment, "kept.garment");
  EXPECT_EQ(c.lookup, LookupMethod::BruteForce);
  EXPECT_EQ(c.rerank, 100);
  EXPECT_EQ(c.profile, "/etc/chromocap/desk.profile");
  EXPECT_TRUE(c.scaleHand);
  EXPECT_TRUE(c.recordRaw);
  EXPECT_TRUE(c.staticCamera);
  EXPECT_TRUE(c.hypothesisCluster);
  EXPECT_TRUE(c.hypothesisPrevious);
  ApplianceConfig one;
  ASSERT_TRUE(parseApplianceConfig("hypotheses = previous\n", "test.conf", one));
  EXPECT_FALSE(one.hypothesisCluster);
  EXPECT_TRUE(one.hypothesisPrevious);
}

// A profile or hand-scaling change on SIGHUP needs a new session (a new hand model, camera and
// colours): comparing only the database and tracker settings kept the old profile.
TEST(ApplianceConfig, AProfileOrHandScalingChangeNeedsANewSession) {
  ApplianceConfig a, b;
  EXPECT_TRUE(sameSessionSettings(a, b));
  b.profile = "desk.profile";
  EXPECT_FALSE(sameSessionSettings(a, b));
  b = a;
  b.scaleHand = true;
  EXPECT_FALSE(sameSessionSettings(a, b));
  b = a;
  b.staticCamera = true;  // a tracker setting: a new tracker
  EXPECT_FALSE(sameSessionSettings(a, b));
  b = a;
  b.sinks.push_back("json:-");  // outputs change without a new session
  EXPECT_TRUE(sameSessionSettings(a, b));
}

TEST(ApplianceConfig, LookupDefaultsToAutoWithTheThesisK) {
  ApplianceConfig c;
  ASSERT_TRUE(parseApplianceConfig("database = x\n", "test.conf", c));
  EXPECT_EQ(c.lookup, LookupMethod::Auto);
  EXPECT_EQ(c.rerank, 300);
  for (const char* m : {"auto", "hamming", "brute-force"}) {
    LookupMethod method = LookupMethod::Auto;
    EXPECT_TRUE(parseLookupMethod(m, method)) << m;
  }
  LookupMethod method = LookupMethod::Hamming;
  EXPECT_FALSE(parseLookupMethod("fast", method));
  EXPECT_EQ(method, LookupMethod::Hamming);  // untouched on failure
}

// The file deploy/ installs as /etc/chromocap/chromocapd.conf must start the service.
TEST(ApplianceConfig, TheShippedConfigParses) {
  const char* source = std::getenv("CHROMOCAP_SOURCE_DIR");
  ASSERT_NE(source, nullptr) << "CTest sets CHROMOCAP_SOURCE_DIR";
  const std::string path = std::string(source) + "/deploy/chromocapd.conf";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  ApplianceConfig c;
  const Status s = parseApplianceConfig(text.str(), path, c);
  ASSERT_TRUE(s) << s.message();
  EXPECT_FALSE(c.database.empty());
  EXPECT_FALSE(c.sinks.empty());
  EXPECT_EQ(c.lookup, LookupMethod::Auto);
  EXPECT_EQ(c.rerank, 300);
}

TEST(ApplianceConfig, ErrorsNameTheFileTheLineAndTheKey) {
  struct Case { const char* text; const char* expected; };
  for (const Case& c : {Case{"database = a\nbogus = 1\n", "test.conf:2: unknown key 'bogus'"},
                        Case{"frames = -3\n", "test.conf:1: frames: '-3' is not a count"},
                        Case{"neighbours = 40\n", "test.conf:1: neighbours: '40' is not within 1..32"},
                        Case{"neighbours = 4x\n", "test.conf:1: neighbours"},
                        Case{"lookup = fast\n", "test.conf:1: lookup: 'fast' is not auto, hamming or brute-force"},
                        Case{"rerank = 0\n", "test.conf:1: rerank: '0' is not within 1..1024"},
                        Case{"rerank = 2000\n", "test.conf:1: rerank: '2000' is not within 1..1024"},
                        Case{"\n\nsource\n", "test.conf:3: expected 'key = value'"},
                        Case{"sink =   \n", "test.conf:1: sink: empty value"},
                        Case{"record_codec = lz4\n", "test.conf:1: record_codec: 'lz4' is not deflate or raw"},
                        Case{"scale_hand = maybe\n", "test.conf:1: scale_hand: 'maybe' is not true or false"},
                        Case{"static_camera = 2\n", "test.conf:1: static_camera: '2' is not true or false"},
                        Case{"hypotheses = cluster,search\n", "test.conf:1: hypotheses: 'cluster,search' is not cluster, previous"}}) {
    ApplianceConfig config;
    const Status s = parseApplianceConfig(c.text, "test.conf", config);
    ASSERT_FALSE(s) << c.text;
    EXPECT_NE(s.message().find(c.expected), std::string::npos) << s.message();
  }
}

// Last-wins would silently hide the first value; `sink` is the one key meant to repeat.
TEST(ApplianceConfig, ADuplicateKeyIsAnErrorNamingFileLineAndKey) {
  for (const char* key : {"database", "garment", "colours", "source", "sequence", "strip", "overlay", "frames", "neighbours",
                          "lookup", "rerank"}) {
    const std::string value = std::string(key) == "lookup" ? "auto" : "3";
    const std::string text = std::string(key) + " = " + value + "\n# comment\n\n" + key + " = " + value + "\n";
    ApplianceConfig config;
    const Status s = parseApplianceConfig(text, "dup.conf", config);
    ASSERT_FALSE(s) << text;
    EXPECT_NE(s.message().find("dup.conf:4: duplicate key '" + std::string(key) + "' (first set on line 1)"),
              std::string::npos) << s.message();
  }
  ApplianceConfig config;
  ASSERT_TRUE(parseApplianceConfig("sink = json:a.jsonl\nsink = can:vcan0\n", "sinks.conf", config));
  EXPECT_EQ(config.sinks.size(), 2u);
}

// Issue 11: the second glove's database and garment and the second camera; a change of any of
// them (or between a simulated and a real source) needs a new live session.
TEST(ApplianceConfig, TheSecondGloveAndTheSecondCameraKeys) {
  ApplianceConfig config;
  ASSERT_TRUE(parseApplianceConfig("database = l.chromodb\ndatabase2 = r.chromodb\ngarment2 = r.garment\n"
                                   "source = v4l2:/dev/video0\nsource2 = v4l2:/dev/video2\n",
                                   "live.conf", config));
  EXPECT_EQ(config.database2, "r.chromodb");
  EXPECT_EQ(config.garment2, "r.garment");
  EXPECT_EQ(config.source2, "v4l2:/dev/video2");
  for (const char* key : {"database2", "garment2", "source2"}) {
    ApplianceConfig twice;
    const Status s = parseApplianceConfig(std::string(key) + " = a\n" + key + " = b\n", "dup.conf", twice);
    ASSERT_FALSE(s) << key;
    EXPECT_NE(s.message().find("dup.conf:2: duplicate key '" + std::string(key) + "'"), std::string::npos) << s.message();
  }
  ApplianceConfig b = config;
  EXPECT_TRUE(sameSessionSettings(config, b));
  b.source2 = "v4l2:/dev/video4";  // another second camera: the same session
  EXPECT_TRUE(sameSessionSettings(config, b));
  b.source2.clear();  // one camera: another mode
  EXPECT_FALSE(sameSessionSettings(config, b));
  b = config;
  b.database2.clear();
  EXPECT_FALSE(sameSessionSettings(config, b));
  b = config;
  b.garment2 = "other.garment";
  EXPECT_FALSE(sameSessionSettings(config, b));
  b = config;
  b.source = "sim:medley";  // the simulator's rig instead of the profile's
  EXPECT_FALSE(sameSessionSettings(config, b));
  const Status unknown = parseApplianceConfig("camera2 = x\n", "k.conf", b);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.message().find("source2"), std::string::npos) << unknown.message();
}

}  // namespace
}  // namespace chromocap::firmware
