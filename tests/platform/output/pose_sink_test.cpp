// openPoseSink(): URIs are parsed strictly with errors that name the field, the json: sink
// writes one parseable line per pose, and a HID report sink never blocks: when the reader
// stops, reports are dropped and counted and the newest pose goes out once it reads again.
#include "chromocap/platform/output/hid_report_sink.h"
#include "chromocap/platform/output/pose_report_codec.h"
#include "chromocap/platform/output/pose_sink_factory.h"
#include "chromocap/platform/output/sink_uri.h"
#include "test_poses.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace chromocap {
namespace {

using namespace platform;

std::string errorOf(std::string_view uri) {
  auto r = openPoseSink(uri);
  return r.isOk() ? std::string("(opened)") : r.message();
}

std::filesystem::path tempDir() {
  auto d = std::filesystem::temp_directory_path() /
           ("chromocap_output_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

TEST(SinkUri, ParsesSchemePathAndTypedParameters) {
  auto u = SinkUri::parse("can:vcan0?fd=1&base=0x310&rate=50");
  ASSERT_TRUE(u.isOk()) << u.message();
  EXPECT_EQ(u->scheme(), "can");
  EXPECT_EQ(u->path(), "vcan0");
  EXPECT_EQ(*u->getBool("fd", false), true);
  EXPECT_EQ(*u->getInt("base", 0, 0, 0x7FF), 0x310);
  EXPECT_DOUBLE_EQ(*u->getDouble("rate", 0, 0, 1000), 50.0);
  EXPECT_EQ(*u->getInt("missing", 9, 0, 10), 9);
  EXPECT_FALSE(SinkUri::parse("novalue").isOk());
}

TEST(SinkUri, ErrorsNameTheField) {
  EXPECT_NE(errorOf("can:vcan0?rate=fast").find("rate"), std::string::npos);
  EXPECT_NE(errorOf("can:vcan0?base=0x7FF").find("base"), std::string::npos);
  EXPECT_NE(errorOf("can:vcan0?fd=maybe").find("fd"), std::string::npos);
  EXPECT_NE(errorOf("can:vcan0?baud=5").find("baud"), std::string::npos);  // typo: not ignored
  EXPECT_NE(errorOf("can:").find("interface"), std::string::npos);
  EXPECT_NE(errorOf("uinput:joystick").find("joystick"), std::string::npos);
  EXPECT_NE(errorOf("hidraw:/dev/hidg0?report=tablet").find("report"), std::string::npos);
  EXPECT_NE(errorOf("hid:?vid=0x10000").find("vid"), std::string::npos);
  EXPECT_NE(errorOf("hid:?name=a/b").find("name"), std::string::npos);
  EXPECT_NE(errorOf("serial:/dev/ttyS0").find("scheme"), std::string::npos);
  EXPECT_NE(errorOf("json:").find("path"), std::string::npos);
  EXPECT_NE(errorOf("can:nosuchif0").find("can"), std::string::npos);
}

TEST(JsonSink, WritesOneLinePerPose) {
  const auto path = tempDir() / "poses.jsonl";
  {
    auto sink = openPoseSink("json:" + path.string());
    ASSERT_TRUE(sink.isOk()) << sink.message();
    for (int i = 0; i < 3; ++i) ASSERT_EQ((*sink)->publish(test::samplePose(i)), 0);
  }
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(nlohmann::json::parse(line).at("frame").get<int>(), n);
    ++n;
  }
  EXPECT_EQ(n, 3);
  std::filesystem::remove_all(path.parent_path());
}

// A FIFO has the same non-blocking write semantics as /dev/hidgN (EAGAIN when full); the real
// gadget node is exercised in the VM (tests/vm/output).
TEST(HidReportSink, StalledReaderNeverBlocksAndNewestPoseGoesOutAfter) {
  const auto fifo = tempDir() / "hidg_pose";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  ::fcntl(reader, F_SETPIPE_SZ, 4096);
  auto sink = openPoseSink("hidraw:" + fifo.string() + "?report=pose");
  ASSERT_TRUE(sink.isOk()) << sink.message();
  auto* hid = dynamic_cast<HidReportSink*>(sink->get());
  ASSERT_NE(hid, nullptr);
  const int n = 100;  // far more than the 4 KiB pipe holds
  for (int i = 0; i < n; ++i) (*sink)->publish(test::samplePose(static_cast<std::uint64_t>(i)));
  const auto s = hid->stats();
  EXPECT_GT(s.pose.dropped, 0u);
  EXPECT_EQ(s.pose.sent + s.pose.dropped, static_cast<std::uint64_t>(n));
  EXPECT_EQ(s.pose.errors, 0u);

  // The reader catches up: everything it reads is whole reports, in order.
  std::vector<std::uint8_t> buf(sizeof(hid::VendorPoseReport));
  std::uint32_t lastSeq = 0;
  std::uint64_t got = 0;
  while (::read(reader, buf.data(), buf.size()) == static_cast<ssize_t>(buf.size())) {
    auto r = hid::parsePoseReport(buf);
    ASSERT_TRUE(r.isOk()) << r.message();
    if (got) {
      EXPECT_GT(r->sequence, lastSeq);
    }
    lastSeq = r->sequence;
    ++got;
  }
  EXPECT_EQ(got, s.pose.sent);
  // After the stall, the next pose published is the next one read: no stale backlog.
  ASSERT_EQ((*sink)->publish(test::samplePose(999)), 0);
  ASSERT_EQ(::read(reader, buf.data(), buf.size()), static_cast<ssize_t>(buf.size()));
  EXPECT_EQ(hid::parsePoseReport(buf)->frame, 999u);
  ::close(reader);
  std::filesystem::remove_all(fifo.parent_path());
}

}  // namespace
}  // namespace chromocap
