// Recordings replay bit-identically (pixels, sequence numbers, timestamps, settings), and a
// file that is unfinished, truncated or corrupt is refused rather than half-read.
#include "chromocap/platform/capture/recording.h"

#include "chromocap/platform/capture/frame_source_factory.h"
#include "test_dir.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>

namespace chromocap::platform {
namespace {

using testing::TestDir;

struct Clip {
  std::vector<RgbImage> images;
  std::vector<std::uint64_t> sequences, timestamps;
};

Clip makeClip(int frames, int w, int h, unsigned seed) {
  Clip c;
  std::mt19937 rng(seed);
  for (int i = 0; i < frames; ++i) {
    RgbImage img(w, h);
    // Half noise (incompressible), half flat: exercises deflate both ways.
    for (int k = 0; k < w * h * 3; ++k) img.data()[k] = k < w * h * 3 / 2 ? std::uint8_t(rng()) : std::uint8_t(i);
    c.images.push_back(std::move(img));
    c.sequences.push_back(100 + 2 * i);  // with gaps, as a camera that drops frames
    c.timestamps.push_back(5'000'000'000ull + 33'333'333ull * i + (rng() % 1000));
  }
  return c;
}

void writeClip(const std::string& path, const Clip& clip, RecordingCodec codec, bool finish = true) {
  RecordingInfo info{clip.images[0].width(), clip.images[0].height(), codec, R"({"source":"test"})"};
  auto writer = RecordingWriter::create(path, info);
  ASSERT_TRUE(writer) << writer.message();
  for (std::size_t i = 0; i < clip.images.size(); ++i) {
    Frame f{clip.images[i].view(), clip.sequences[i], clip.timestamps[i]};
    ASSERT_TRUE((*writer)->append(f));
  }
  if (finish) {
    ASSERT_TRUE((*writer)->finish());
  }
}

void expectReplay(FrameSource& source, const Clip& clip) {
  Frame f;
  for (std::size_t i = 0; i < clip.images.size(); ++i) {
    ASSERT_EQ(source.next(f, 0), 0) << source.lastError();
    EXPECT_EQ(f.sequence, clip.sequences[i]);
    EXPECT_EQ(f.timestampNs, clip.timestamps[i]);
    ASSERT_EQ(f.image.width, clip.images[i].width());
    ASSERT_EQ(f.image.height, clip.images[i].height());
    for (int y = 0; y < f.image.height; ++y)
      ASSERT_EQ(0, std::memcmp(f.image.row(y), clip.images[i].view().row(y), 3 * f.image.width)) << "frame " << i;
  }
  EXPECT_EQ(source.next(f, 0), kErrEndOfStream);
}

TEST(Recording, RoundTripIsBitIdenticalForBothCodecs) {
  TestDir dir;
  const Clip clip = makeClip(5, 33, 17, 1);
  for (RecordingCodec codec : {RecordingCodec::Raw, RecordingCodec::Deflate}) {
    const std::string path = dir.file(codec == RecordingCodec::Raw ? "raw.ccrec" : "deflate.ccrec");
    writeClip(path, clip, codec);
    auto source = RecordingSource::open(path);
    ASSERT_TRUE(source) << source.message();
    EXPECT_EQ((*source)->frameCount(), 5u);
    EXPECT_EQ((*source)->info().settings, R"({"source":"test"})");
    expectReplay(**source, clip);
  }
}

TEST(Recording, FactoryOpensRecordingsAndLoops) {
  TestDir dir;
  const Clip clip = makeClip(2, 8, 8, 2);
  writeClip(dir.file("a.ccrec"), clip, RecordingCodec::Deflate);
  auto source = openFrameSource("recording:" + dir.file("a.ccrec") + "?loop=1");
  ASSERT_TRUE(source) << source.message();
  Frame f;
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ((*source)->next(f, 0), 0);
    EXPECT_EQ(f.sequence, clip.sequences[i % 2]);
  }
}

TEST(Recording, UnfinishedRecordingNeverAppearsComplete) {
  TestDir dir;
  const Clip clip = makeClip(3, 8, 8, 3);
  const std::string path = dir.file("crash.ccrec");
  {
    RecordingInfo info{8, 8, RecordingCodec::Raw, ""};
    auto writer = RecordingWriter::create(path, info);
    ASSERT_TRUE(writer);
    Frame f{clip.images[0].view(), 1, 2};
    ASSERT_TRUE((*writer)->append(f));
    EXPECT_FALSE(std::filesystem::exists(path));               // only the .partial exists
    EXPECT_TRUE(std::filesystem::exists(path + ".partial"));
    EXPECT_FALSE(RecordingSource::open(path + ".partial"));    // and it is refused
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Recording, TruncatedOrCorruptFilesAreRefused) {
  TestDir dir;
  const Clip clip = makeClip(3, 16, 16, 4);
  const std::string path = dir.file("good.ccrec");
  writeClip(path, clip, RecordingCodec::Raw);
  const auto size = std::filesystem::file_size(path);
  std::vector<char> bytes(size);
  std::ifstream(path, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
  auto write = [&](const std::string& name, const std::vector<char>& b) {
    std::ofstream(dir.file(name), std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
    return dir.file(name);
  };
  // Every truncation point is refused at open.
  for (std::size_t cut : {std::size_t{0}, std::size_t{31}, std::size_t{100}, size / 2, size - 1}) {
    auto r = RecordingSource::open(write("cut.ccrec", {bytes.begin(), bytes.begin() + static_cast<long>(cut)}));
    EXPECT_FALSE(r) << "cut at " << cut;
  }
  // A flipped pixel byte opens (the index is intact) but that frame fails its checksum.
  auto flipped = bytes;
  const std::size_t firstPixel = 32 + std::string(R"({"source":"test"})").size() + 32;  // header, settings, frame header
  flipped[firstPixel + 100] ^= 0x01;
  auto r = RecordingSource::open(write("flip.ccrec", flipped));
  ASSERT_TRUE(r) << r.message();
  Frame f;
  EXPECT_EQ((*r)->next(f, 0), kErrInvalid);
  EXPECT_NE((*r)->lastError().find("checksum"), std::string::npos);
  EXPECT_EQ((*r)->next(f, 0), 0);  // the following frames still replay
  // A damaged index is refused at open.
  auto badIndex = bytes;
  badIndex[size - 32 - 8] ^= 0x10;
  EXPECT_FALSE(RecordingSource::open(write("index.ccrec", badIndex)));
}

// A hand-made .ccrec (recording_format.h): header, settings "{}", the given frame records
// (offsets only, no payload checked at open), index and trailer with a valid index CRC.
std::vector<char> craftRecording(std::uint32_t width, std::uint32_t height, const std::vector<std::uint64_t>& offsets,
                                 std::size_t frameBytes) {
  std::vector<std::uint8_t> b(32 + 2 + frameBytes, 0);
  auto put32 = [&](std::size_t at, std::uint32_t v) { for (int i = 0; i < 4; ++i) b[at + i] = std::uint8_t(v >> (8 * i)); };
  auto put64 = [&](std::size_t at, std::uint64_t v) { for (int i = 0; i < 8; ++i) b[at + i] = std::uint8_t(v >> (8 * i)); };
  std::memcpy(b.data(), "CCREC\r\n\x1a", 8);
  put32(8, 1); put32(12, width); put32(16, height); put32(20, 0); put32(24, 2);
  b[32] = '{'; b[33] = '}';
  const std::uint64_t indexOffset = b.size();
  b.resize(b.size() + 8 + 8 * offsets.size() + 32, 0);
  std::memcpy(&b[indexOffset], "INDX", 4);
  for (std::size_t i = 0; i < offsets.size(); ++i) put64(indexOffset + 8 + 8 * i, offsets[i]);
  const std::size_t trailer = b.size() - 32;
  put64(trailer, indexOffset);
  put64(trailer + 8, offsets.size());
  put32(trailer + 16, static_cast<std::uint32_t>(crc32(0, &b[indexOffset + 8], static_cast<uInt>(8 * offsets.size()))));
  std::memcpy(&b[trailer + 24], "CCRECEND", 8);
  return {b.begin(), b.end()};
}

std::string writeBytes(const TestDir& dir, const std::string& name, const std::vector<char>& b) {
  std::ofstream(dir.file(name), std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  return dir.file(name);
}

// Issue 10 point 9: 16384 x 16384 passed the per-side limit and made open() allocate 768 MiB
// (the frame image and the payload reserve) before reading one frame.
TEST(Recording, AHugeFrameSizeIsRefusedAtOpen) {
  TestDir dir;
  for (auto [w, h] : {std::pair{16384u, 16384u}, std::pair{8192u, 4096u}, std::pair{4097u, 4096u}}) {
    auto r = RecordingSource::open(writeBytes(dir, "huge.ccrec", craftRecording(w, h, {}, 0)));
    ASSERT_FALSE(r) << w << "x" << h;
    EXPECT_NE(r.message().find("frame size " + std::to_string(w) + "x" + std::to_string(h)), std::string::npos)
        << r.message();
  }
  EXPECT_TRUE(RecordingSource::open(writeBytes(dir, "ok.ccrec", craftRecording(4096, 4096, {}, 0))));
}

// Issue 10 point 9: a frame offset near 2^64 wrapped `offset + header` into range and was
// accepted at open.
TEST(Recording, FrameOffsetsThatWrapAreRefusedAtOpen) {
  TestDir dir;
  for (std::uint64_t o : {UINT64_MAX - 15, UINT64_MAX, UINT64_MAX - 31}) {
    auto r = RecordingSource::open(writeBytes(dir, "wrap.ccrec", craftRecording(4, 4, {34, o}, 64)));
    ASSERT_FALSE(r) << o;
    EXPECT_NE(r.message().find("frame offset 1 out of range"), std::string::npos) << r.message();
  }
  // The same file with a sane second offset opens (so the refusal above is the offset's).
  EXPECT_TRUE(RecordingSource::open(writeBytes(dir, "sane.ccrec", craftRecording(4, 4, {34, 66}, 64))));
}

TEST(Recording, WriterRefusesFramesOfAnotherSize) {
  TestDir dir;
  auto writer = RecordingWriter::create(dir.file("x.ccrec"), {8, 8, RecordingCodec::Raw, ""});
  ASSERT_TRUE(writer);
  RgbImage other(9, 8);
  Frame f{other.view(), 0, 0};
  const Status s = (*writer)->append(f);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("9x8"), std::string::npos);
}

TEST(Recording, TeeRecordsWhatItDelivers) {
  TestDir dir;
  const Clip clip = makeClip(4, 10, 6, 5);
  writeClip(dir.file("in.ccrec"), clip, RecordingCodec::Raw);
  auto in = RecordingSource::open(dir.file("in.ccrec"));
  ASSERT_TRUE(in);
  auto writer = RecordingWriter::create(dir.file("out.ccrec"), {10, 6, RecordingCodec::Deflate, "tee"});
  ASSERT_TRUE(writer);
  RecordingTee tee(std::move(in.value()), std::move(writer.value()));
  Frame f;
  while (tee.next(f, 0) == 0) {
  }
  ASSERT_TRUE(tee.finish());
  auto out = RecordingSource::open(dir.file("out.ccrec"));
  ASSERT_TRUE(out) << out.message();
  expectReplay(**out, clip);
}

TEST(Recording, LazyTeeSizesTheRecordingFromTheFirstFrameAndNamesTheSource) {
  TestDir dir;
  const Clip clip = makeClip(3, 12, 4, 6);
  writeClip(dir.file("in.ccrec"), clip, RecordingCodec::Raw);
  auto in = RecordingSource::open(dir.file("in.ccrec"));
  ASSERT_TRUE(in);
  RecordingTee tee(std::move(in.value()), dir.file("lazy.ccrec"));
  EXPECT_FALSE(tee.finish());  // nothing recorded yet
  Frame f;
  while (tee.next(f, 0) == 0) {
  }
  ASSERT_EQ(tee.recordingError(), "");
  ASSERT_TRUE(tee.finish());
  auto out = RecordingSource::open(dir.file("lazy.ccrec"));
  ASSERT_TRUE(out) << out.message();
  EXPECT_EQ((*out)->info().width, 12);
  EXPECT_EQ((*out)->info().settings, "{\"source\":\"" + dir.file("in.ccrec") + "\",\"camera\":\"\"}");
  expectReplay(**out, clip);
}

}  // namespace
}  // namespace chromocap::platform
