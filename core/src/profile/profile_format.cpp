// formatProfile: writes the text format of profile.h (shortest round-trip numbers).
#include "chromocap/profile.h"

#include <array>
#include <charconv>

namespace chromocap {
namespace {

class Writer {
 public:
  Writer& word(std::string_view w) {
    if (!lineStart_) out_ += ' ';
    out_ += w;
    lineStart_ = false;
    return *this;
  }
  Writer& number(double v) {
    std::array<char, 32> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return word(std::string_view(buf.data(), ec == std::errc() ? ptr : buf.data()));
  }
  Writer& field(std::string_view name, double v) { return word(name).number(v); }
  Writer& matrix(const Mat3d& m) {
    for (int i = 0; i < 9; ++i) number(m(i / 3, i % 3));
    return *this;
  }
  void endLine() {
    out_ += '\n';
    lineStart_ = true;
  }
  void comment(std::string_view text) {
    out_ += "# ";
    out_ += text;
    endLine();
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
  bool lineStart_ = true;
};

void camera(Writer& w, const CameraIntrinsics& c, std::string_view suffix) {
  w.word(std::string("camera") + std::string(suffix)).field("width", c.width).field("height", c.height);
  w.field("fx", c.fx).field("fy", c.fy).field("cx", c.cx).field("cy", c.cy).endLine();
  w.word(std::string("distortion") + std::string(suffix));
  static constexpr std::array<std::string_view, 5> kNames{"k1", "k2", "p1", "p2", "k3"};
  for (std::size_t i = 0; i < kNames.size(); ++i) w.field(kNames[i], c.distortion[i]);
  w.endLine();
}

}  // namespace

std::string formatProfile(const CalibrationProfile& p) {
  Writer w;
  w.word(kProfileMagic).number(kProfileVersion).endLine();
  w.comment("chromocap calibration profile (format: core/include/chromocap/profile.h, docs/CALIBRATION.md)");
  camera(w, p.camera, "");
  if (p.reprojectionRms) w.word("reprojection-rms").number(*p.reprojectionRms).endLine();
  if (p.desk) {
    w.comment("desk frame in the camera frame, mm: X_cam = R X_desk + t; the desk is z = 0");
    w.word("desk").word("rotation").matrix(p.desk->rotation).word("translation");
    for (int i = 0; i < 3; ++i) w.number(p.desk->translation[i]);
    w.endLine();
  }
  if (p.handLengthMm) w.word("hand").field("length", *p.handLengthMm).endLine();
  if (p.whiteBalance) {
    w.word("white-balance").matrix(p.whiteBalance->cast<double>());
    w.endLine();
  }
  if (!p.colourModelPath.empty()) w.word("colour-model").word(p.colourModelPath).endLine();
  if (p.colours) {
    w.comment("colour <id> mean <r> <g> <b> covariance <rr> <rg> <rb> <gg> <gb> <bb> (RGB 0..255)");
    for (int c = 0; c < kColourCount; ++c) {
      const ColourGaussian& g = p.colours->colours[static_cast<std::size_t>(c)];
      w.word("colour").number(c + 1).word("mean");
      for (int i = 0; i < 3; ++i) w.number(g.mean[i]);
      const Mat3f& s = g.covariance;
      w.word("covariance");
      for (const float v : {s(0, 0), s(0, 1), s(0, 2), s(1, 1), s(1, 2), s(2, 2)}) w.number(v);
      w.endLine();
    }
  }
  if (p.stereo) {
    w.comment("second camera; X_2 = R X_1 + t (mm)");
    camera(w, p.stereo->camera, "2");
    w.word("stereo").word("rotation").matrix(p.stereo->rotation).word("translation");
    for (int i = 0; i < 3; ++i) w.number(p.stereo->translation[i]);
    w.field("rms", p.stereo->rmsError).endLine();
  }
  w.word("end").endLine();
  return w.take();
}

}  // namespace chromocap
