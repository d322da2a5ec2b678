// The CAN packer and firmware/chromocap.dbc describe the same bits: this test reads the DBC
// file itself (BO_/SG_/BA_ lines), decodes every frame we pack with it, and compares each
// signal with the value it is documented to carry.
#include "chromocap/platform/output/body_can.h"
#include "chromocap/platform/output/can_messages.h"
#include "test_poses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace chromocap {
namespace {

using namespace platform;

struct DbcSignal {
  std::string name;
  int start = 0, length = 0;
  bool intel = true, isSigned = false;
  double factor = 1, offset = 0;
};
struct DbcMessage {
  std::uint32_t id = 0;
  std::string name;
  int dlc = 0;
  bool fd = false;
  std::vector<DbcSignal> signals;
};

std::map<std::uint32_t, DbcMessage> loadDbc() {
  const char* src = std::getenv("CHROMOCAP_SOURCE_DIR");
  const std::string path = std::string(src ? src : ".") + "/firmware/chromocap.dbc";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  // Read with sscanf, not std::regex: GCC 12 at -O1 with ASan (the host-asan preset) warns
  // -Wmaybe-uninitialized inside <regex>, an error under -Werror. %n checks the whole line matched.
  std::map<std::uint32_t, DbcMessage> db;
  DbcMessage* current = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    unsigned id = 0;
    int a = 0, b = 0, end = -1;
    char name[128] = {}, node[128] = {}, order = 0, sign = 0;
    double factor = 0, offset = 0;
    const char* text = line.c_str();
    const int length = static_cast<int>(line.size());
    if (std::sscanf(text, "BO_ %u %127[A-Za-z0-9_]: %d %127[A-Za-z0-9_]%n", &id, name, &a, node, &end) == 4 &&
        end == length) {
      current = &db[id];
      current->id = id;
      current->name = name;
      current->dlc = a;
    } else if (end = -1; std::sscanf(text, " SG_ %127[A-Za-z0-9_] : %d|%d@%c%c (%lf,%lf) [%n",
                                      name, &a, &b, &order, &sign, &factor, &offset, &end) == 7 &&
                         end > 0 && line.rfind(" SG_ ", 0) == 0 && (order == '0' || order == '1') &&
                         (sign == '+' || sign == '-')) {
      EXPECT_NE(current, nullptr) << line;
      if (!current) continue;
      DbcSignal s;
      s.name = name;
      s.start = a;
      s.length = b;
      s.intel = order == '1';
      s.isSigned = sign == '-';
      s.factor = factor;
      s.offset = offset;
      current->signals.push_back(s);
    } else if (end = -1; std::sscanf(text, "BA_ \"VFrameFormat\" BO_ %u %d;%n", &id, &a, &end) == 2 && end == length) {
      if (db.count(id)) db[id].fd = a >= 14;  // StandardCAN_FD / ExtendedCAN_FD
    } else if (line.rfind(" SG_", 0) == 0 || line.rfind("BO_ ", 0) == 0) {
      ADD_FAILURE() << "unparsed DBC line: " << line;
    } else if (line.empty()) {
      current = nullptr;
    }
  }
  return db;
}

double decode(const DbcSignal& s, const can::Frame& f) {
  std::uint64_t raw = can::getBits(std::span<const std::uint8_t>(f.data.data(), f.length),
                                   s.start, s.length);
  double v = static_cast<double>(raw);
  if (s.isSigned && ((raw >> (s.length - 1)) & 1u)) {
    v = static_cast<double>(static_cast<std::int64_t>(raw) - (std::int64_t{1} << s.length));
  }
  return v * s.factor + s.offset;
}

// The documented meaning of each signal (can_messages.h), by message and signal name.
std::optional<double> expected(const std::string& msg, const std::string& sig,
                               const TrackedPose& p, const can::Counters& c) {
  static const char* fingers[] = {"Thumb", "Index", "Middle", "Ring", "Little"};
  static const char* joints[] = {"BaseFlex", "BaseAbd", "MidFlex", "DistFlex"};
  static const char* tips[] = {"Wrist", "ThumbTip", "IndexTip", "MiddleTip", "RingTip",
                               "LittleTip"};
  const HandPose q = p.found ? p.pose : HandPose::Zero();
  if (sig == "Found") return p.found ? 1 : 0;
  if (sig == "Hand") return p.hand == HandSide::kRight ? 1 : 0;
  if (sig == "Confidence") return p.found ? p.confidence : 0;
  if (sig == "AliveCounter") return c.alive;
  if (sig == "Dropped") return c.dropped;
  if (sig == "Frame") return static_cast<double>(p.frame & 0xFFFFFFFFu);
  if (sig == "TimestampMs") return static_cast<double>((p.timestampNs / 1000000) & 0xFFFFFFFFu);
  for (int a = 0; a < 3; ++a) {
    if (sig == std::string("Pos") + "XYZ"[a]) return q[a];
    if (sig == std::string("Rot") + "XYZ"[a]) return q[3 + a];
  }
  for (int f = 0; f < 5; ++f) {
    for (int j = 0; j < 4; ++j) {
      if ((msg == std::string("CHROMOCAP_") + fingers[f] || msg == std::string("CHROMOCAP_R_") + fingers[f]) &&
          sig == joints[j]) {
        return q[dof::finger(f, j)];
      }
      if (sig == std::string(fingers[f]) + "_" + joints[j]) return q[dof::finger(f, j)];
    }
  }
  for (int t = 0; t < 6; ++t) {
    for (int a = 0; a < 3; ++a) {
      if (sig == std::string(tips[t]) + "XYZ"[a]) {
        return p.found ? p.joints3[static_cast<std::size_t>(can::kFdJointIds[t])][a] : 0.0;
      }
    }
  }
  return std::nullopt;
}

std::vector<can::Frame> packAll(const TrackedPose& p, const can::Counters& c,
                                std::uint32_t base) {
  std::array<can::Frame, can::kClassicFramesPerPose> classic;
  std::array<can::Frame, can::kFdFramesPerPose> fd;
  can::packClassic(p, c, base, classic);
  can::packFd(p, c, base, fd);
  std::vector<can::Frame> all(classic.begin(), classic.end());
  all.insert(all.end(), fd.begin(), fd.end());
  return all;
}

// Both hands' message blocks (can_messages.h: hand 1 at base + kHandIdStride).
void checkAgainstDbc(TrackedPose pose, const can::Counters& c) {
  pose.hand = HandSide::kLeft;
  auto db = loadDbc();
  std::erase_if(db, [](const auto& m) { return m.second.name.rfind("CHROMOCAP_BODY_", 0) == 0; });  // below
  ASSERT_EQ(db.size(), static_cast<std::size_t>(2 * can::kOffsetCount));
  std::set<std::uint32_t> seen;
  std::array<TrackedPose, 2> hands{pose, pose};
  hands[1].hand = HandSide::kRight;
  for (const TrackedPose& p : hands)
  for (const can::Frame& f : packAll(p, c, can::kDefaultBaseId)) {
    const HandSide hand = p.hand;
    EXPECT_EQ(db.at(f.id).name.rfind("CHROMOCAP_R_", 0) == 0, hand == HandSide::kRight) << f.id;
    SCOPED_TRACE("frame 0x" + std::to_string(f.id));
    ASSERT_TRUE(db.count(f.id)) << "packed frame missing from the DBC";
    seen.insert(f.id);
    const DbcMessage& m = db.at(f.id);
    EXPECT_EQ(m.dlc, f.length) << m.name;
    EXPECT_EQ(m.fd, f.fd) << m.name;
    std::vector<bool> used(static_cast<std::size_t>(m.dlc) * 8, false);
    for (const DbcSignal& s : m.signals) {
      EXPECT_TRUE(s.intel) << s.name;
      ASSERT_LE(s.start + s.length, m.dlc * 8) << s.name;
      for (int b = s.start; b < s.start + s.length; ++b) {
        EXPECT_FALSE(used[static_cast<std::size_t>(b)]) << s.name << " overlaps at bit " << b;
        used[static_cast<std::size_t>(b)] = true;
      }
      const auto want = expected(m.name, s.name, p, c);
      ASSERT_TRUE(want.has_value()) << "no documented meaning for " << m.name << "." << s.name;
      EXPECT_NEAR(decode(s, f), *want, s.factor / 2 + 1e-9) << m.name << "." << s.name;
    }
  }
  EXPECT_EQ(seen.size(), db.size()) << "a DBC message is never sent";
}

TEST(CanDbc, EveryPackedSignalDecodesToItsValue) {
  checkAgainstDbc(test::samplePose(), can::Counters{42, 7});
}

TEST(CanDbc, NegativeAnglesAndCountersNearWrap) {
  TrackedPose p = test::samplePose(0xFFFFFFFFull + 5);  // frame wraps to its low 32 bits
  for (int i = 6; i < kDofCount; ++i) p.pose[i] = -1.5f + 0.13f * static_cast<float>(i - 6);
  p.pose[4] = -3.1f;
  checkAgainstDbc(p, can::Counters{255, 255});
}

TEST(CanDbc, LostGloveSendsZerosWithFoundClear) {
  TrackedPose p = test::samplePose();
  p.found = false;
  checkAgainstDbc(p, can::Counters{1, 0});
  for (const can::Frame& f : packAll(p, {}, can::kDefaultBaseId)) {
    if (f.id == can::kDefaultBaseId + can::kPosition) {
      for (int i = 0; i < 6; ++i) EXPECT_EQ(f.data[static_cast<std::size_t>(i)], 0);
    }
  }
}

TEST(CanDbc, BaseIdShiftsEveryMessage) {
  const auto frames = packAll(test::samplePose(), {}, 0x120);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].id, 0x120u + static_cast<std::uint32_t>(i));
  }
}

TEST(CanDbc, TheRightHandSendsItsOwnBlockWithTheHandBitSet) {
  TrackedPose p = test::samplePose();
  p.hand = HandSide::kRight;
  const auto frames = packAll(p, {}, can::kDefaultBaseId);
  for (std::size_t i = 0; i < frames.size(); ++i)
    EXPECT_EQ(frames[i].id, can::kDefaultBaseId + can::kHandIdStride + static_cast<std::uint32_t>(i));
  EXPECT_EQ(can::getBits(std::span<const std::uint8_t>(frames[0].data.data(), 8), 1, 1), 1u);
  p.hand = HandSide::kLeft;  // single-hand set-ups: unchanged IDs, Hand = 0
  const auto left = packAll(p, {}, can::kDefaultBaseId);
  EXPECT_EQ(left[0].id, can::kDefaultBaseId);
  EXPECT_EQ(can::getBits(std::span<const std::uint8_t>(left[0].data.data(), 8), 1, 1), 0u);
}

// The body's message set (body_can.h) against the DBC's CHROMOCAP_BODY_* messages.
std::optional<double> expectedBody(const std::string& msg, const std::string& sig, const TrackedBody& b,
                                   const can::Counters& c) {
  using namespace body_dof;
  const BodyPose q = b.found ? b.pose : BodyPose::Zero();
  if (sig == "Found") return b.found ? 1 : 0;
  if (sig == "AliveCounter") return c.alive;
  if (sig == "Dropped") return c.dropped;
  if (sig == "Frame") return static_cast<double>(b.frame & 0xFFFFFFFFu);
  for (int a = 0; a < 3; ++a) {
    if (sig == std::string("Pelvis") + "XYZ"[a]) return q[a];
    if (sig == std::string("Rot") + "XYZ"[a]) return q[3 + a];
  }
  const std::map<std::string, int> torso = {{"NeckTurn", kNeckTurn}, {"SpineFlex", kSpineFlex},
                                            {"SpineLateral", kSpineLateral}, {"SpineTwist", kSpineTwist},
                                            {"NeckFlex", kNeckFlex}};
  if (torso.count(sig)) return q[torso.at(sig)];
  const std::map<std::string, int> arm = {{"ShoulderFlex", kShoulderFlex}, {"ShoulderAbduction", kShoulderAbduction},
                                          {"ShoulderTwist", kShoulderTwist}, {"ElbowFlex", kElbow}};
  if (arm.count(sig)) {
    if (msg == "CHROMOCAP_BODY_RightArm") return q[body_dof::arm(0, arm.at(sig))];
    if (msg == "CHROMOCAP_BODY_LeftArm") return q[body_dof::arm(1, arm.at(sig))];
  }
  return std::nullopt;
}

TrackedBody sampleBody() {
  TrackedBody b;
  b.frame = 0x1234567890ull;
  b.timestampNs = 3'000'000'000ull;
  b.found = true;
  b.pose[0] = -412.6f;
  b.pose[1] = 95.2f;
  b.pose[2] = 3012.4f;  // metres away: beyond the hands' 0.1 mm int16
  b.pose[3] = 0.12f;
  b.pose[4] = -2.9f;
  b.pose[5] = 0.33f;
  for (int i = 6; i < body_dof::kUsed; ++i) b.pose[i] = -1.2f + 0.17f * static_cast<float>(i - 6);
  return b;
}

void checkBodyAgainstDbc(const TrackedBody& b, const can::Counters& c) {
  auto db = loadDbc();
  std::erase_if(db, [](const auto& m) { return m.second.name.rfind("CHROMOCAP_BODY_", 0) != 0; });
  ASSERT_EQ(db.size(), static_cast<std::size_t>(can::kBodyFrameCount));
  std::array<can::Frame, can::kBodyFrameCount> frames;
  can::packBody(b, c, can::kDefaultBaseId, frames);
  for (const can::Frame& f : frames) {
    ASSERT_TRUE(db.count(f.id)) << "body frame 0x" << std::hex << f.id << " missing from the DBC";
    const DbcMessage& m = db.at(f.id);
    EXPECT_EQ(m.dlc, f.length) << m.name;
    EXPECT_FALSE(f.fd) << m.name;
    std::vector<bool> used(static_cast<std::size_t>(m.dlc) * 8, false);
    for (const DbcSignal& s : m.signals) {
      for (int bit = s.start; bit < s.start + s.length; ++bit) {
        EXPECT_FALSE(used[static_cast<std::size_t>(bit)]) << s.name << " overlaps at bit " << bit;
        used[static_cast<std::size_t>(bit)] = true;
      }
      const auto want = expectedBody(m.name, s.name, b, c);
      ASSERT_TRUE(want.has_value()) << "no documented meaning for " << m.name << "." << s.name;
      EXPECT_NEAR(decode(s, f), *want, s.factor / 2 + 1e-6) << m.name << "." << s.name;
    }
  }
}

TEST(CanBodyDbc, EveryPackedBodySignalDecodesToItsValue) { checkBodyAgainstDbc(sampleBody(), can::Counters{200, 3}); }

TEST(CanBodyDbc, ABodyNotFoundSendsZerosWithFoundClear) {
  TrackedBody b = sampleBody();
  b.found = false;
  checkBodyAgainstDbc(b, can::Counters{1, 0});
  std::array<can::Frame, can::kBodyFrameCount> frames;
  can::packBody(b, {}, can::kDefaultBaseId, frames);
  for (int i = 1; i < can::kBodyFrameCount; ++i)  // every signal but the counters: zero
    for (int byte = 0; byte < 7; ++byte) EXPECT_EQ(frames[static_cast<std::size_t>(i)].data[static_cast<std::size_t>(byte)], 0) << i;
}

TEST(CanBodyDbc, TheBodyBlockFollowsTheHandsAndTheBaseId) {
  std::array<can::Frame, can::kBodyFrameCount> frames;
  can::packBody(sampleBody(), {}, 0x120, frames);
  for (int i = 0; i < can::kBodyFrameCount; ++i)
    EXPECT_EQ(frames[static_cast<std::size_t>(i)].id, 0x120u + can::kBodyBlock + static_cast<std::uint32_t>(i));
  EXPECT_GE(can::kBodyBlock, can::kIdSpan);  // after both hands' blocks
  EXPECT_EQ(can::kMaxBodyBaseId + can::kBodyBlock + can::kBodyFrameCount - 1, can::kMaxStandardId);
}

TEST(CanBits, SignedFieldsRoundTripAtOddOffsets) {
  std::array<std::uint8_t, 8> d{};
  can::putBits(d, 14, 14, static_cast<std::uint64_t>(-1234) & 0x3FFF);
  can::putBits(d, 28, 14, 4321);
  EXPECT_EQ(can::getBits(d, 14, 14), static_cast<std::uint64_t>(-1234) & 0x3FFF);
  EXPECT_EQ(can::getBits(d, 28, 14), 4321u);
  EXPECT_EQ(can::getBits(d, 0, 14), 0u);  // neighbours untouched
}

}  // namespace
}  // namespace chromocap
