// chromocapd as systemd runs it (issue 10 points 2 and 8): the real program on the synthetic
// source and on recordings, with a NOTIFY_SOCKET this test listens on. READY=1 after start-up,
// WATCHDOG=1 at half the watchdog period, SIGHUP reloads (an invalid file is refused and the
// old configuration keeps running), SIGTERM stops cleanly with a neutral last pose and a
// finished recording that replays bit for bit. Faults (issue 10 point 7): the database
// truncated or replaced while mapped, a full disk while recording.
#include "daemon_harness.h"
#include "rotating_recorder.h"

#include "chromocap/platform/capture/recording.h"
#include "chromocap/platform/png_file.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>


namespace chromocap::firmware {
namespace {

using namespace daemon_test;

std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const std::size_t nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

std::string baseConfig(const std::string& sink, int neighbours) {
  return "database = " + env("CHROMOCAP_TEST_DB") +
         "\nsource = sim:rigid\npace = 30\nstats = 1\nneighbours = " + std::to_string(neighbours) +
         "\nsink = json:" + sink + "\n";
}

constexpr int kStartMs = 120'000;  // opening the session fits the colour model on simulated frames

TEST(ChromocapdService, NotifiesReadyPingsTheWatchdogReloadsOnSighupAndStopsOnSigterm) {
  ASSERT_FALSE(env("CHROMOCAP_TEST_DB").empty());
  TempDir dir;
  NotifySocket notify(dir.file("notify"));
  const std::string config = dir.file("chromocapd.conf"), log = dir.file("log");
  const std::string poses = dir.file("poses.jsonl"), poses2 = dir.file("poses2.jsonl");
  writeText(config, baseConfig(poses, 10));
  Daemon daemon({"--config", config}, notify.path(), log, 300'000);  // WatchdogSec=0.3

  ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(log);
  // WATCHDOG=1 every 150 ms: at least three within a second.
  const auto t0 = Clock::now();
  int pings = 0;
  while (Clock::now() - t0 < std::chrono::seconds(1)) pings += notify.next(100).find("WATCHDOG=1") != std::string::npos;
  EXPECT_GE(pings, 3) << readAll(log);

  // An invalid file: refused with the reason, the old configuration keeps running.
  writeText(config, baseConfig(poses2, 10) + "neighbours = 99\n");
  daemon.signal(SIGHUP);
  std::vector<std::string> seen;
  ASSERT_TRUE(notify.waitFor("STATUS=reload refused", 10'000, &seen)) << readAll(log);
  // The reason names the file, the line and the field (line 7: the second 'neighbours').
  EXPECT_NE(seen.back().find(config + ":7: duplicate key 'neighbours'"), std::string::npos) << seen.back();
  EXPECT_TRUE(notify.waitFor("WATCHDOG=1", 2'000));
  EXPECT_TRUE(daemon.alive());
  EXPECT_FALSE(fs::exists(poses2));
  const std::size_t before = readAll(poses).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_GT(readAll(poses).size(), before) << "still tracking on the old configuration";
  EXPECT_NE(readAll(log).find("reload refused, still running the previous configuration: " + config + ":7:"),
            std::string::npos) << readAll(log);
  // A value out of range: the same, naming the field.
  writeText(config, baseConfig(poses2, 99));
  daemon.signal(SIGHUP);
  seen.clear();
  ASSERT_TRUE(notify.waitFor("STATUS=reload refused", 10'000, &seen)) << readAll(log);
  EXPECT_NE(seen.back().find(config + ":5:"), std::string::npos) << seen.back();
  EXPECT_NE(seen.back().find("neighbours"), std::string::npos) << seen.back();
  EXPECT_TRUE(daemon.alive());
  EXPECT_FALSE(fs::exists(poses2));

  // A valid one: a second sink opens next to the first, which stays.
  writeText(config, baseConfig(poses, 5) + "sink = json:" + poses2 + "\n");
  daemon.signal(SIGHUP);
  ASSERT_TRUE(notify.waitFor("STATUS=reloaded", kStartMs)) << readAll(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_FALSE(readAll(poses2).empty()) << readAll(log);

  // SIGTERM: STOPPING=1, exit 0, and the last pose every sink got is the neutral one.
  daemon.signal(SIGTERM);
  EXPECT_TRUE(notify.waitFor("STOPPING=1", 5'000));
  EXPECT_EQ(daemon.wait(10'000), 0) << readAll(log);
  for (const std::string& out : {poses, poses2}) {
    const std::string last = lastLine(readAll(out));
    EXPECT_NE(last.find("\"found\":false"), std::string::npos) << out << ": " << last;
  }
  EXPECT_NE(readAll(log).find("chromocapd: stats:"), std::string::npos) << readAll(log);
}

std::vector<RgbImage> noiseClip(int n) {
  std::vector<RgbImage> v;
  std::mt19937 rng(11);
  for (int i = 0; i < n; ++i) {
    RgbImage img(64, 48);
    for (int k = 0; k < 64 * 48 * 3; ++k) img.data()[k] = static_cast<std::uint8_t>(rng() & (i % 2 ? 0xff : 0x0f));
    v.push_back(std::move(img));
  }
  return v;
}

struct Replayed {
  std::vector<std::vector<std::uint8_t>> pixels;
  std::vector<std::uint64_t> sequences, timestamps;
};

Replayed replay(const std::string& path) {
  Replayed r;
  auto source = platform::RecordingSource::open(path);
  EXPECT_TRUE(source) << source.message();
  if (!source) return r;
  Frame f;
  while ((*source)->next(f, 0) == 0) {
    std::vector<std::uint8_t> px;
    for (int y = 0; y < f.image.height; ++y) px.insert(px.end(), f.image.row(y), f.image.row(y) + 3 * f.image.width);
    r.pixels.push_back(std::move(px));
    r.sequences.push_back(f.sequence);
    r.timestamps.push_back(f.timestampNs);
  }
  return r;
}

TEST(ChromocapdService, SigtermMidRecordingLeavesARecordingThatReplaysBitForBit) {
  ASSERT_FALSE(env("CHROMOCAP_TEST_DB").empty());
  TempDir dir;
  const auto clip = noiseClip(12);
  {
    auto writer = platform::RecordingWriter::create(dir.file("camera.ccrec"), {64, 48, platform::RecordingCodec::Raw, "{}"});
    ASSERT_TRUE(writer);
    for (std::size_t i = 0; i < clip.size(); ++i)
      ASSERT_TRUE((*writer)->append(Frame{clip[i].view(), 1000 + 2 * i, 77'000'000 + 33'000'000 * i}));
    ASSERT_TRUE((*writer)->finish());
  }
  // 1. The appliance records a looping "camera" until SIGTERM arrives mid-stream.
  NotifySocket notify(dir.file("notify"));
  const std::string recorded = dir.file("appliance.ccrec");
  {
    Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--source", "recording:" + dir.file("camera.ccrec") + "?loop=1",
                   "--record", recorded, "--sink", "json:" + dir.file("poses.jsonl")},
                  notify.path(), dir.file("log"), 0);
    ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(dir.file("log"));
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    daemon.signal(SIGTERM);
    ASSERT_EQ(daemon.wait(10'000), 0) << readAll(dir.file("log"));
  }
  EXPECT_FALSE(fs::exists(recorded + ".partial"));
  const Replayed first = replay(recorded);
  ASSERT_GT(first.pixels.size(), clip.size()) << "at least one loop recorded";
  for (std::size_t i = 0; i < first.pixels.size(); ++i) {
    const std::size_t k = i % clip.size();
    EXPECT_EQ(first.sequences[i], 1000 + 2 * k);
    EXPECT_EQ(first.timestamps[i], 77'000'000 + 33'000'000 * k);
    ASSERT_EQ(0, std::memcmp(first.pixels[i].data(), clip[k].data(), first.pixels[i].size())) << "frame " << i;
  }
  // 2. Replaying that recording through the appliance, recording again (uncompressed this
  // time, --record-codec raw): the same frames.
  {
    auto source = platform::RecordingSource::open(recorded);
    ASSERT_TRUE(source);
    EXPECT_EQ((*source)->info().codec, platform::RecordingCodec::Deflate) << "the default";
  }
  const std::string again = dir.file("again.ccrec");
  {
    NotifySocket notify2(dir.file("notify2"));
    Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--source", "recording:" + recorded, "--record", again,
                   "--record-codec", "raw"},
                  notify2.path(), dir.file("log2"), 0);
    EXPECT_EQ(daemon.wait(kStartMs), 0) << readAll(dir.file("log2"));
  }
  {
    auto source = platform::RecordingSource::open(again);
    ASSERT_TRUE(source);
    EXPECT_EQ((*source)->info().codec, platform::RecordingCodec::Raw);
  }
  const Replayed second = replay(again);
  EXPECT_EQ(second.sequences, first.sequences);
  EXPECT_EQ(second.timestamps, first.timestamps);
  EXPECT_TRUE(second.pixels == first.pixels);
}


// Frames that deflate well (smooth ramps, one per frame), at the simulated profile's 640x480.
std::vector<RgbImage> rampClip(int n, int seed) {
  std::vector<RgbImage> v;
  for (int i = 0; i < n; ++i) {
    RgbImage img(640, 480);
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x) {
        std::uint8_t* px = img.pixel(x, y);
        px[0] = static_cast<std::uint8_t>(x / 3 + 17 * i + seed);
        px[1] = static_cast<std::uint8_t>(y / 2 + 29 * i);
        px[2] = static_cast<std::uint8_t>((x + y) / 5 + 41 * seed);
      }
    v.push_back(std::move(img));
  }
  return v;
}

void writeClip(const std::string& path, const std::vector<RgbImage>& clip, std::uint64_t firstSequence,
               std::uint64_t firstNs) {
  auto writer = platform::RecordingWriter::create(path, {640, 480, platform::RecordingCodec::Deflate, "{}"});
  ASSERT_TRUE(writer) << writer.message();
  for (std::size_t i = 0; i < clip.size(); ++i)
    ASSERT_TRUE((*writer)->append(Frame{clip[i].view(), firstSequence + i, firstNs + 33'000'000 * i}));
  ASSERT_TRUE((*writer)->finish());
}

// Every segment of a rotated recording (rec.ccrec, rec.1.ccrec, ...) in order, as one.
Replayed replaySegments(const std::string& path, int& segments) {
  Replayed all;
  segments = 0;
  for (std::uint64_t i = 0; fs::exists(recordingSegmentPath(path, i)); ++i, ++segments) {
    const Replayed r = replay(recordingSegmentPath(path, i));
    all.pixels.insert(all.pixels.end(), r.pixels.begin(), r.pixels.end());
    all.sequences.insert(all.sequences.end(), r.sequences.begin(), r.sequences.end());
    all.timestamps.insert(all.timestamps.end(), r.timestamps.begin(), r.timestamps.end());
  }
  return all;
}

// The frames of `clip` (looped) with `firstSequence` and `firstNs` as writeClip numbered them.
void expectLoopedClip(const Replayed& r, const std::vector<RgbImage>& clip, std::uint64_t firstSequence,
                      std::uint64_t firstNs) {
  for (std::size_t i = 0; i < r.pixels.size(); ++i) {
    const std::size_t k = i % clip.size();
    EXPECT_EQ(r.sequences[i], firstSequence + k) << "frame " << i;
    EXPECT_EQ(r.timestamps[i], firstNs + 33'000'000 * k) << "frame " << i;
    ASSERT_EQ(0, std::memcmp(r.pixels[i].data(), clip[k].data(), r.pixels[i].size())) << "frame " << i;
  }
}

// The first n frames of `a` are `b`'s first n, to the bit.
void expectPrefix(const Replayed& prefix, const Replayed& of) {
  ASSERT_LE(prefix.pixels.size(), of.pixels.size());
  for (std::size_t i = 0; i < prefix.pixels.size(); ++i) {
    EXPECT_EQ(prefix.sequences[i], of.sequences[i]) << "frame " << i;
    EXPECT_EQ(prefix.timestamps[i], of.timestamps[i]) << "frame " << i;
    ASSERT_TRUE(prefix.pixels[i] == of.pixels[i]) << "frame " << i;
  }
}

// Two cameras (one glove in two cameras, the profile's stereo statement): --record records
// both, camera 2 to FILE-camera2 (or --record2), each a recording of its own that replays bit
// for bit, and the pair replays through the appliance with --source / --source2 recording:,
// rotated at the same size limit for both.
TEST(ChromocapdService, TwoCamerasAreBothRecordedAndReplayAsAPair) {
  ASSERT_FALSE(env("CHROMOCAP_TEST_DB").empty());
  TempDir dir;
  const auto clip1 = rampClip(3, 1), clip2 = rampClip(3, 2);
  writeClip(dir.file("camera1.ccrec"), clip1, 100, 50'000'000);
  writeClip(dir.file("camera2.ccrec"), clip2, 300, 58'000'000);  // 8 ms after camera 1
  const std::string profile = dir.file("stereo.profile");
  {
    std::string text = readAll(env("CHROMOCAP_SOURCE_DIR") + "/fuzz/corpus/profile/simulated.profile");
    const std::size_t end = text.rfind("end");
    ASSERT_NE(end, std::string::npos);
    text.insert(end,
                "camera2 width 640 height 480 fx 600 fy 600 cx 320 cy 240\n"
                "distortion2 k1 0 k2 0 p1 0 p2 0 k3 0\n"
                "stereo rotation 0.9510565163 0 -0.3090169944 0 1 0 0.3090169944 0 0.9510565163 translation -300 0 60 rms 0.3\n");
    writeText(profile, text);
  }
  // 1. Both "cameras" looping until SIGTERM arrives mid-stream; camera 2 to the derived path.
  const std::string recorded = dir.file("pair.ccrec"), recorded2 = dir.file("pair-camera2.ccrec");
  {
    NotifySocket notify(dir.file("notify"));
    Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--profile", profile, "--scale-hand", "--source",
                   "recording:" + dir.file("camera1.ccrec") + "?loop=1", "--source2",
                   "recording:" + dir.file("camera2.ccrec") + "?loop=1", "--record", recorded},
                  notify.path(), dir.file("log"), 0);
    ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(dir.file("log"));
    EXPECT_NE(readAll(dir.file("log")).find("recording to " + recorded + " + " + recorded2), std::string::npos)
        << readAll(dir.file("log"));
    // A few loops: a 640x480 deflate frame costs milliseconds to read and to write again.
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    daemon.signal(SIGTERM);
    ASSERT_EQ(daemon.wait(10'000), 0) << readAll(dir.file("log"));
  }
  EXPECT_FALSE(fs::exists(recorded + ".partial"));
  EXPECT_FALSE(fs::exists(recorded2 + ".partial"));
  const Replayed first1 = replay(recorded), first2 = replay(recorded2);
  ASSERT_GT(first1.pixels.size(), clip1.size()) << "at least one loop recorded";
  ASSERT_GT(first2.pixels.size(), clip2.size()) << "at least one loop recorded";
  expectLoopedClip(first1, clip1, 100, 50'000'000);
  expectLoopedClip(first2, clip2, 300, 58'000'000);

  // 2. The pair replayed through the appliance and recorded again, raw, in segments of 1 MiB
  // (a 640x480 frame is 0.9 MiB: two a segment), camera 2 to --record2. The run ends when
  // the first camera's recording does, so each new recording is a prefix of its original.
  const std::string again = dir.file("again.ccrec"), again2 = dir.file("again-second.ccrec");
  {
    NotifySocket notify(dir.file("notify2"));
    Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--profile", profile, "--scale-hand", "--source", "recording:" + recorded,
                   "--source2", "recording:" + recorded2, "--record", again, "--record2", again2, "--record-codec",
                   "raw", "--record-max-mb", "1"},
                  notify.path(), dir.file("log2"), 0);
    EXPECT_EQ(daemon.wait(kStartMs), 0) << readAll(dir.file("log2"));
  }
  EXPECT_NE(readAll(dir.file("log2")).find("tracking one hand, two cameras"), std::string::npos)
      << readAll(dir.file("log2"));
  int segments1 = 0, segments2 = 0;
  const Replayed second1 = replaySegments(again, segments1), second2 = replaySegments(again2, segments2);
  EXPECT_FALSE(fs::exists(dir.file("again-camera2.ccrec"))) << "record2 names camera 2's file";
  ASSERT_GE(second1.pixels.size(), 3u) << readAll(dir.file("log2"));
  ASSERT_GE(second2.pixels.size(), 3u) << readAll(dir.file("log2"));
  EXPECT_EQ(segments1, static_cast<int>((second1.pixels.size() + 1) / 2));  // the size limit, for both
  EXPECT_EQ(segments2, static_cast<int>((second2.pixels.size() + 1) / 2));
  expectPrefix(second1, first1);
  expectPrefix(second2, first2);
}

// The database truncated in place while chromocapd has it mapped: no crash (the SIGBUS guard),
// the journal names the file, every report is 'no glove' while it is so, and a new database
// renamed over the path is reopened as SIGHUP would, and tracking comes back.
TEST(ChromocapdFaults, ADatabaseTruncatedWhileMappedIsRefusedThenAReplacementIsReopened) {
  ASSERT_FALSE(env("CHROMOCAP_TEST_DB").empty());
  TempDir dir;
  NotifySocket notify(dir.file("notify"));
  const std::string db = dir.file("live.chromodb"), poses = dir.file("poses.jsonl"), log = dir.file("log");
  fs::copy_file(env("CHROMOCAP_TEST_DB"), db);
  Daemon daemon({"--db", db, "--source", "sim:rigid", "--pace", "30", "--sink", "json:" + poses}, notify.path(),
                log, 300'000);
  ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ASSERT_NE(readAll(poses).find("\"found\":true"), std::string::npos) << "tracks before the fault";

  fs::resize_file(db, 1000);  // as a `cp` over it or a half-finished write would
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < until && readAll(log).find("not tracking on it") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::string text = readAll(log);
  EXPECT_NE(text.find("chromocapd: database " + db + ": truncated while mapped"), std::string::npos) << text;
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // a refused reopen of the cut file too
  EXPECT_NE(readAll(log).find("cannot be reopened yet"), std::string::npos) << readAll(log);
  const std::size_t mark = readAll(poses).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::string during = readAll(poses).substr(mark);
  EXPECT_FALSE(during.empty()) << "still reporting while the database is unusable";
  EXPECT_EQ(during.find("\"found\":true"), std::string::npos) << during;
  EXPECT_TRUE(daemon.alive());
  EXPECT_TRUE(notify.waitFor("WATCHDOG=1", 2'000)) << "the service is not stuck, only refusing";

  // A valid database renamed over the path: reopened, tracking again.
  fs::copy_file(env("CHROMOCAP_TEST_DB"), db + ".new");
  fs::rename(db + ".new", db);
  ASSERT_TRUE(notify.waitFor("STATUS=database reopened", kStartMs)) << readAll(log);
  const std::size_t mark2 = readAll(poses).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_NE(readAll(poses).substr(mark2).find("\"found\":true"), std::string::npos) << readAll(log);
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait(10'000), 0) << readAll(log);
}

// A full disk while recording (RLIMIT_FSIZE, as a small filesystem would refuse the write):
// the recording stops with a message naming the file, tracking goes on, and the recording is
// finished at its last complete frame and replays as it is.
TEST(ChromocapdFaults, ADiskFullWhileRecordingStopsTheRecordingNotTheTracking) {
  ASSERT_FALSE(env("CHROMOCAP_TEST_DB").empty());
  TempDir dir;
  const auto clip = noiseClip(12);
  {
    auto writer = platform::RecordingWriter::create(dir.file("camera.ccrec"), {64, 48, platform::RecordingCodec::Raw, "{}"});
    ASSERT_TRUE(writer);
    for (std::size_t i = 0; i < clip.size(); ++i)
      ASSERT_TRUE((*writer)->append(Frame{clip[i].view(), 1000 + 2 * i, 77'000'000 + 33'000'000 * i}));
    ASSERT_TRUE((*writer)->finish());
  }
  NotifySocket notify(dir.file("notify"));
  const std::string recorded = dir.file("appliance.ccrec"), poses = dir.file("poses.jsonl"), log = dir.file("log");
  // The limit and SIGXFSZ ignored are inherited by the child; the test restores its own at once.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 400'000;  // ~43 raw 64x48 frames; the log and the poses stay far below it
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGXFSZ, &ignore, &previous);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--source", "recording:" + dir.file("camera.ccrec") + "?loop=1",
                 "--pace", "30", "--record", recorded, "--sink", "json:" + poses},
                notify.path(), log, 0);
  setrlimit(RLIMIT_FSIZE, &old);
  ::sigaction(SIGXFSZ, &previous, nullptr);
  // The raw codec is not the appliance's (deflate), so: how many frames fitted is what we read back.
  ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(log);
  const auto until = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < until && readAll(log).find("recording stopped") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string text = readAll(log);
  ASSERT_NE(text.find("chromocapd: recording stopped (tracking goes on): " + recorded + ".partial: write failed: File too large"),
            std::string::npos) << text;
  EXPECT_NE(text.find(recorded + " keeps its first "), std::string::npos) << text;
  const std::size_t mark = readAll(poses).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_GT(readAll(poses).size(), mark) << "tracking goes on";
  EXPECT_TRUE(daemon.alive());
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait(10'000), 0) << readAll(log);
  EXPECT_FALSE(fs::exists(recorded + ".partial"));
  const Replayed kept = replay(recorded);
  ASSERT_GT(kept.pixels.size(), 2u);
  EXPECT_LE(fs::file_size(recorded), small.rlim_cur);
  for (std::size_t i = 0; i < kept.pixels.size(); ++i) {
    const std::size_t k = i % clip.size();
    EXPECT_EQ(kept.sequences[i], 1000 + 2 * k);
    ASSERT_EQ(0, std::memcmp(kept.pixels[i].data(), clip[k].data(), kept.pixels[i].size())) << "frame " << i;
  }
}

// A USB host that stops reading HID: the gadget node's writes fail with EAGAIN (a FIFO nobody
// reads, filled beforehand, behaves the same). The tracking thread is not held up: poses keep
// going to the other sink, the watchdog keeps being answered, and the drops are counted.
TEST(ChromocapdFaults, AHostThatStopsReadingHidDoesNotStallTracking) {
  ASSERT_FALSE(env("CHROMOCAP_TEST_DB").empty());
  TempDir dir;
  const std::string fifo = dir.file("hidg_pose"), poses = dir.file("poses.jsonl"), log = dir.file("log");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // opened, never read
  ASSERT_GE(reader, 0);
  ::fcntl(reader, F_SETPIPE_SZ, 4096);
  {
    const int filler = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    ASSERT_GE(filler, 0);
    const char junk[512] = {};
    while (::write(filler, junk, sizeof junk) > 0) {
    }
    ASSERT_EQ(errno, EAGAIN);
    ::close(filler);
  }
  NotifySocket notify(dir.file("notify"));
  Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--source", "sim:rigid", "--pace", "30", "--stats-every", "1",
                 "--sink", "hidraw:" + fifo + "?report=pose", "--sink", "json:" + poses},
                notify.path(), log, 1'000'000);
  ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(log);
  auto lines = [&] {
    const std::string t = readAll(poses);
    return std::count(t.begin(), t.end(), '\n');
  };
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto n0 = lines();
  const auto t0 = Clock::now();
  int pings = 0;
  while (Clock::now() - t0 < std::chrono::milliseconds(2600)) pings += notify.next(100).find("WATCHDOG=1") != std::string::npos;
  const auto n1 = lines();
  EXPECT_GE(pings, 3) << readAll(log);  // every 0.5 s
  EXPECT_GE(n1 - n0, 5) << "the tracker kept going while every HID write failed";
  EXPECT_NE(readAll(log).find("poses dropped by a sink"), std::string::npos) << readAll(log);
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait(10'000), 0) << readAll(log);
  // Every pose was dropped by the HID sink (the pipe stayed full): as many as were tracked.
  const std::string text = readAll(log);
  const std::size_t at = text.find("chromocapd: stopped after ");
  ASSERT_NE(at, std::string::npos) << text;
  unsigned long long tracked = 0, lost = 0, dropped = 0, sinkDropped = 0;
  ASSERT_EQ(std::sscanf(text.c_str() + at, "chromocapd: stopped after %llu frames (glove lost in %llu, %llu dropped; %llu",
                        &tracked, &lost, &dropped, &sinkDropped), 4) << text.substr(at);
  EXPECT_GE(sinkDropped, tracked) << text.substr(at);  // + the neutral poses of the shutdown
  ::close(reader);
}

// A stuck capture thread (the source blocks in a read that never returns: here an image in a
// folder that is a FIFO with no writer) stops the WATCHDOG=1 pings, so systemd restarts the
// service; the journal says which thread.
TEST(ChromocapdFaults, AStuckCaptureThreadStopsTheWatchdogPings) {
  ASSERT_FALSE(env("CHROMOCAP_TEST_DB").empty());
  TempDir dir;
  const std::string frames = dir.file("frames"), log = dir.file("log");
  fs::create_directories(frames);
  const auto clip = noiseClip(1);
  ASSERT_TRUE(platform::writePng(frames + "/a.png", clip[0].view()));
  const std::string blocking = frames + "/b.png";
  ASSERT_EQ(::mkfifo(blocking.c_str(), 0600), 0);
  NotifySocket notify(dir.file("notify"));
  Daemon daemon({"--db", env("CHROMOCAP_TEST_DB"), "--source", "folder:" + frames, "--sink",
                 "json:" + dir.file("poses.jsonl")},
                notify.path(), log, 300'000);
  ASSERT_TRUE(notify.waitFor("READY=1", kStartMs)) << readAll(log);
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < until && readAll(log).find("thread is stuck") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_NE(readAll(log).find("the capture thread is stuck; not answering the watchdog"), std::string::npos)
      << readAll(log);
  // The pings stop: none for 1.5 s (five watchdog periods), within 10 s (a loaded machine may
  // have been slow to start a thread before, and a ping then resumed).
  auto lastPing = Clock::now();
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() - lastPing < std::chrono::milliseconds(1500) && Clock::now() < deadline)
    if (notify.next(100).find("WATCHDOG=1") != std::string::npos) lastPing = Clock::now();
  EXPECT_GE(Clock::now() - lastPing, std::chrono::milliseconds(1500)) << "a stuck thread must not be covered by the pings";
  EXPECT_TRUE(daemon.alive());
  // Unblock the read (a writer that closes at once: the image is empty), then stop it.
  const int w = ::open(blocking.c_str(), O_WRONLY);
  ASSERT_GE(w, 0);
  ::close(w);
  daemon.signal(SIGTERM);
  EXPECT_NE(daemon.wait(10'000), -1) << readAll(log);
}

}  // namespace
}  // namespace chromocap::firmware
