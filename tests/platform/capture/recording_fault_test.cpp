// Recording under faults (issue 10 point 7): the recording process killed mid-recording
// (SIGTERM with no handler, SIGKILL) and a full disk (RLIMIT_FSIZE) leave a .partial file
// from which recoverRecording() rebuilds a recording of every frame that reached the file.
#include "chromocap/platform/capture/recording.h"

#include "test_dir.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace chromocap::platform {
namespace {

using testing::TestDir;

constexpr int kW = 32, kH = 24;

RgbImage frameImage(int i) {
  RgbImage img(kW, kH);
  for (int k = 0; k < kW * kH * 3; ++k) img.data()[k] = static_cast<std::uint8_t>(k * 13 + i * 71);
  return img;
}

// In a child: records `frames` frames, then dies by `signal` before finish().
void recordAndDie(const std::string& path, RecordingCodec codec, int frames, int signal) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    auto w = RecordingWriter::create(path, {kW, kH, codec, "{}"});
    if (!w) _exit(10);
    for (int i = 0; i < frames; ++i) {
      const RgbImage img = frameImage(i);
      if (!(*w)->append(Frame{img.view(), std::uint64_t(10 + i), std::uint64_t(1000 * i)})) _exit(11);
    }
    std::raise(signal);
    _exit(12);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), signal);
}

void expectFrames(const std::string& path, int frames) {
  auto r = RecordingSource::open(path);
  ASSERT_TRUE(r) << r.message();
  Frame f;
  for (int i = 0; i < frames; ++i) {
    ASSERT_EQ((*r)->next(f, 0), 0) << (*r)->lastError();
    EXPECT_EQ(f.sequence, std::uint64_t(10 + i));
    EXPECT_EQ(f.timestampNs, std::uint64_t(1000 * i));
    const RgbImage want = frameImage(i);
    ASSERT_EQ(0, std::memcmp(f.image.row(0), want.data(), std::size_t{kW} * kH * 3)) << "frame " << i;
  }
  EXPECT_EQ((*r)->next(f, 0), kErrEndOfStream);
}

TEST(RecordingFaults, SigtermOrSigkillMidRecordingLeavesARecoverableRecording) {
  TestDir dir;
  for (int signal : {SIGTERM, SIGKILL}) {
    for (RecordingCodec codec : {RecordingCodec::Raw, RecordingCodec::Deflate}) {
      SCOPED_TRACE(std::to_string(signal) + (codec == RecordingCodec::Raw ? " raw" : " deflate"));
      const std::string path = dir.file("killed.ccrec");
      recordAndDie(path, codec, 7, signal);
      EXPECT_FALSE(std::filesystem::exists(path));  // never renamed: not complete
      EXPECT_FALSE(RecordingSource::open(path + ".partial"));  // the reader refuses the partial file
      auto n = recoverRecording(path + ".partial", dir.file("recovered.ccrec"));
      ASSERT_TRUE(n) << n.message();
      EXPECT_EQ(*n, 7u);
      expectFrames(dir.file("recovered.ccrec"), 7);
    }
  }
}

TEST(RecordingFaults, AFrameCutByTheCrashIsDroppedNotHalfRead) {
  TestDir dir;
  const std::string path = dir.file("cut.ccrec");
  recordAndDie(path, RecordingCodec::Raw, 4, SIGKILL);
  const auto size = std::filesystem::file_size(path + ".partial");
  {
    std::ofstream out(path + ".partial", std::ios::binary | std::ios::app);
    const std::string half = std::string("FRAM") + std::string(500, '\x07');  // a record cut mid-write
    out.write(half.data(), static_cast<std::streamsize>(half.size()));
  }
  ASSERT_GT(std::filesystem::file_size(path + ".partial"), size);
  auto n = recoverRecording(path + ".partial", dir.file("recovered.ccrec"));
  ASSERT_TRUE(n) << n.message();
  EXPECT_EQ(*n, 4u);
  expectFrames(dir.file("recovered.ccrec"), 4);
  // A corrupted payload ends the recovery at that frame.
  {
    std::fstream f(path + ".partial", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(32 + 2 + 2 * (32 + kW * kH * 3) + 32 + 5));  // frame 2's pixels
    f.put('\x7f');
  }
  n = recoverRecording(path + ".partial", dir.file("recovered2.ccrec"));
  ASSERT_TRUE(n) << n.message();
  EXPECT_EQ(*n, 2u);
}

TEST(RecordingFaults, NothingToRecoverIsAnError) {
  TestDir dir;
  std::ofstream(dir.file("junk.partial")) << "not a recording";
  auto n = recoverRecording(dir.file("junk.partial"), dir.file("out.ccrec"));
  ASSERT_FALSE(n);
  EXPECT_NE(n.message().find("junk.partial: cannot recover: "), std::string::npos) << n.message();
  auto missing = recoverRecording(dir.file("missing.partial"), dir.file("out.ccrec"));
  ASSERT_FALSE(missing);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.ccrec")));
}

// A full disk, as RLIMIT_FSIZE makes one: append() reports the failed write with errno text,
// every later append and finish() refuse, and the frames that fit are recoverable.
TEST(RecordingFaults, DiskFullIsReportedAndTheFramesThatFitAreRecoverable) {
  TestDir dir;
  const std::string path = dir.file("full.ccrec");
  const std::size_t frameBytes = 32 + std::size_t{kW} * kH * 3;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // then write() fails with EFBIG instead of killing
    const rlimit limit{32 + 2 + 3 * frameBytes + 100, RLIM_INFINITY};
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(20);
    auto w = RecordingWriter::create(path, {kW, kH, RecordingCodec::Raw, "{}"});
    if (!w) _exit(21);
    int appended = 0;
    Status last = Status::ok();
    for (int i = 0; i < 10 && last; ++i) {
      const RgbImage img = frameImage(i);
      last = (*w)->append(Frame{img.view(), std::uint64_t(10 + i), std::uint64_t(1000 * i)});
      if (last) ++appended;
    }
    if (last) _exit(22);  // never ran out of room
    if (last.message().find("write failed: File too large") == std::string::npos) _exit(23);
    const RgbImage img = frameImage(0);
    if ((*w)->append(Frame{img.view(), 0, 0})) _exit(24);
    const Status finished = (*w)->finish();
    if (finished || finished.message().find("an earlier write failed") == std::string::npos) _exit(25);
    _exit(appended == 3 ? 0 : 26);  // _exit: the writer's destructor would remove .partial
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "see the _exit codes in the child";
  auto n = recoverRecording(path + ".partial", dir.file("recovered.ccrec"));
  ASSERT_TRUE(n) << n.message();
  EXPECT_EQ(*n, 3u);
  expectFrames(dir.file("recovered.ccrec"), 3);
}

// salvage() after the full disk: the file is cut back to the last complete frame and finished
// in place (the index fits where the failed frame was), readable without a recovery step.
TEST(RecordingFaults, SalvageAfterADiskFullFinishesTheRecordingAtItsLastCompleteFrame) {
  TestDir dir;
  const std::string path = dir.file("salvaged.ccrec");
  const std::size_t frameBytes = 32 + std::size_t{kW} * kH * 3;
  const std::uintmax_t limitBytes = 32 + 2 + 3 * frameBytes + 100;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{limitBytes, RLIM_INFINITY};
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(20);
    auto w = RecordingWriter::create(path, {kW, kH, RecordingCodec::Raw, "{}"});
    if (!w) _exit(21);
    Status last = Status::ok();
    for (int i = 0; i < 10 && last; ++i) {
      const RgbImage img = frameImage(i);
      last = (*w)->append(Frame{img.view(), std::uint64_t(10 + i), std::uint64_t(1000 * i)});
    }
    if (last) _exit(22);
    if (!(*w)->salvage()) _exit(23);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "see the _exit codes in the child";
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_LE(std::filesystem::file_size(path), limitBytes);
  expectFrames(path, 3);
}

}  // namespace
}  // namespace chromocap::platform
