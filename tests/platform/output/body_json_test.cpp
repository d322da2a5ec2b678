// formatBodyJson() and openBodySink(): the body's JSON line reads back to the same floats under
// the joint names of `chromocap body evaluate --jsonl`; a body not found is neutral in every
// field; the HID outputs are refused for a body with the reason.
#include "chromocap/platform/output/body_json.h"
#include "chromocap/platform/output/body_sink.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace chromocap {
namespace {

platform::TrackedBody sample() {
  platform::TrackedBody b;
  b.frame = 17;
  b.timestampNs = 566'666'666;
  b.found = true;
  for (int i = 0; i < body_dof::kUsed; ++i) b.pose[i] = 0.1f * static_cast<float>(i) - 0.4f;
  b.pose[2] = 3012.5f;
  for (int j = 0; j < kBodyJointCount; ++j) {
    b.joints3[static_cast<std::size_t>(j)] = Vec3f(1.5f * j, -2.25f * j, 3000.0f + j);
    for (int v = 0; v < 2; ++v) b.joints2[static_cast<std::size_t>(v)][static_cast<std::size_t>(j)] = Vec2f(300.0f + j, 200.5f + v);
  }
  return b;
}

TEST(BodyJson, OneLineWithTheNamedJointsThatReadsBackExactly) {
  const platform::TrackedBody b = sample();
  const std::string line = platform::formatBodyJson(b);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto j = nlohmann::json::parse(line);
  EXPECT_EQ(j.at("frame").get<std::uint64_t>(), 17u);
  EXPECT_EQ(j.at("timestampNs").get<std::uint64_t>(), 566'666'666u);
  EXPECT_TRUE(j.at("found").get<bool>());
  ASSERT_EQ(j.at("joints").size(), static_cast<std::size_t>(kBodyJointCount));
  for (int k = 0; k < kBodyJointCount; ++k) {
    const auto& p = j.at("joints").at(kBodyJointNames[static_cast<std::size_t>(k)]);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(p.at(static_cast<std::size_t>(a)).get<float>(), b.joints3[static_cast<std::size_t>(k)][a]);
    EXPECT_EQ(j.at("views").at(1).at(static_cast<std::size_t>(k)).at(1).get<float>(), 201.5f);
  }
  ASSERT_EQ(j.at("dofs").size(), static_cast<std::size_t>(body_dof::kUsed));
  for (int i = 0; i < body_dof::kUsed; ++i) EXPECT_EQ(j.at("dofs").at(static_cast<std::size_t>(i)).get<float>(), b.pose[i]);
}

TEST(BodyJson, ABodyNotFoundIsZeroInEveryField) {
  platform::TrackedBody b = sample();
  b.found = false;  // stale values left in the struct must not leak out
  const auto j = nlohmann::json::parse(platform::formatBodyJson(b));
  EXPECT_FALSE(j.at("found").get<bool>());
  EXPECT_EQ(j.at("frame").get<std::uint64_t>(), 17u);
  for (const auto& [name, p] : j.at("joints").items())
    for (const auto& x : p) EXPECT_EQ(x.get<float>(), 0.0f) << name;
  for (const auto& view : j.at("views"))
    for (const auto& p : view)
      for (const auto& x : p) EXPECT_EQ(x.get<float>(), 0.0f);
  for (const auto& x : j.at("dofs")) EXPECT_EQ(x.get<float>(), 0.0f);
}

TEST(BodySink, JsonWritesOneLinePerBodyAndHidIsRefusedWithTheReason) {
  const std::string path = (std::filesystem::temp_directory_path() / "body_sink_test.jsonl").string();
  {
    auto sink = platform::openBodySink("json:" + path);
    ASSERT_TRUE(sink) << sink.message();
    EXPECT_EQ((*sink)->publishBody(sample()), 0);
    EXPECT_EQ((*sink)->publishBody(platform::TrackedBody{}), 0);
  }
  std::ifstream in(path);
  std::string a, b, c;
  ASSERT_TRUE(std::getline(in, a) && std::getline(in, b));
  EXPECT_FALSE(std::getline(in, c));
  EXPECT_TRUE(nlohmann::json::parse(a).at("found").get<bool>());
  EXPECT_FALSE(nlohmann::json::parse(b).at("found").get<bool>());
  std::remove(path.c_str());
  for (const char* uri : {"hid:", "hidraw:/dev/hidg0", "uinput:gamepad"}) {
    auto refused = platform::openBodySink(uri);
    ASSERT_FALSE(refused) << uri;
    EXPECT_NE(refused.message().find("no HID"), std::string::npos) << refused.message();
  }
  // The hands' CAN parameters, checked as strictly; the body block must fit the 11-bit IDs.
  for (auto [uri, field] : {std::pair{"can:vcan0?base=0x7F0", "base"}, {"can:vcan0?rate=fast", "rate"},
                            {"can:vcan0?fd=maybe", "fd"}, {"can:vcan0?baud=5", "baud"}, {"can:", "interface"}}) {
    auto refused = platform::openBodySink(uri);
    ASSERT_FALSE(refused) << uri;
    EXPECT_NE(refused.message().find(field), std::string::npos) << uri << ": " << refused.message();
  }
}

}  // namespace
}  // namespace chromocap
