// parseProfile: the text format of profile.h, statement by statement.
#include "chromocap/profile.h"

#include "text/statement_reader.h"
#include "vision/colour_statement.h"

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <set>

namespace chromocap {
namespace {

using text::StatementReader;

std::string readCamera(StatementReader& r, CameraIntrinsics& c) {
  std::array<double, 6> v{};
  static constexpr std::array<std::string_view, 6> kFields{"width", "height", "fx", "fy", "cx", "cy"};
  for (std::size_t i = 0; i < kFields.size(); ++i) {
    if (std::string e = r.named(kFields[i], std::span<double>(&v[i], 1)); !e.empty()) return e;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (v[i] != std::floor(v[i]) || v[i] < 1 || v[i] > 65535) {
      return r.where(kFields[i]) + "must be a whole number of pixels 1..65535";
    }
  }
  for (std::size_t i = 2; i < 4; ++i) {
    if (!(v[i] > 0)) return r.where(kFields[i]) + "must be > 0";
  }
  c.width = static_cast<int>(v[0]);
  c.height = static_cast<int>(v[1]);
  c.fx = v[2];
  c.fy = v[3];
  c.cx = v[4];
  c.cy = v[5];
  return r.finished("cy");
}

std::string readDistortion(StatementReader& r, CameraIntrinsics& c) {
  static constexpr std::array<std::string_view, 5> kFields{"k1", "k2", "p1", "p2", "k3"};
  for (std::size_t i = 0; i < kFields.size(); ++i) {
    if (std::string e = r.named(kFields[i], std::span<double>(&c.distortion[i], 1)); !e.empty()) return e;
  }
  return r.finished("k3");
}

std::string readRotation(StatementReader& r, Mat3d& rotation) {
  std::array<double, 9> m{};
  if (std::string e = r.named("rotation", std::span(m)); !e.empty()) return e;
  for (int i = 0; i < 9; ++i) rotation(i / 3, i % 3) = m[static_cast<std::size_t>(i)];
  if ((rotation.transpose() * rotation - Mat3d::Identity()).norm() > 1e-6 || rotation.determinant() < 0) {
    return r.where("rotation") + "not a rotation (orthonormal, determinant +1)";
  }
  return {};
}

std::string readTranslation(StatementReader& r, Vec3d& t) {
  std::array<double, 3> v{};
  if (std::string e = r.named("translation", std::span(v)); !e.empty()) return e;
  t = Vec3d(v[0], v[1], v[2]);
  return {};
}

std::string readDesk(StatementReader& r, DeskPlane& desk) {
  if (std::string e = readRotation(r, desk.rotation); !e.empty()) return e;
  if (std::string e = readTranslation(r, desk.translation); !e.empty()) return e;
  return r.finished("translation");
}

std::string readStereo(StatementReader& r, StereoCamera& s) {
  if (std::string e = readRotation(r, s.rotation); !e.empty()) return e;
  if (std::string e = readTranslation(r, s.translation); !e.empty()) return e;
  if (std::string e = r.named("rms", std::span(&s.rmsError, 1)); !e.empty()) return e;
  if (s.rmsError < 0) return r.where("rms") + "must be >= 0";
  return r.finished("rms");
}

std::string readScalar(StatementReader& r, std::string_view field, double lo, double hi, double& out) {
  if (std::string e = field.empty() ? r.unnamed("value", std::span(&out, 1)) : r.named(field, std::span(&out, 1));
      !e.empty()) {
    return e;
  }
  if (out < lo || out > hi) {
    return r.where(field.empty() ? "value" : field) + "must be " + std::to_string(lo) + ".." + std::to_string(hi);
  }
  return r.finished(field.empty() ? "value" : field);
}

std::string readWhiteBalance(StatementReader& r, Mat3f& w) {
  std::array<double, 9> m{};
  if (std::string e = r.unnamed("white-balance", std::span(m)); !e.empty()) return e;
  for (int i = 0; i < 9; ++i) w(i / 3, i % 3) = static_cast<float>(m[static_cast<std::size_t>(i)]);
  return r.finished("white-balance");
}

// What the statements read so far hold.
struct ParseState {
  CalibrationProfile profile;
  std::set<std::string, std::less<>> seen;
  ColourModel colours;
  std::array<bool, kColourCount> colourSeen{};
  bool anyColour = false;
  StereoCamera stereo;
  bool ended = false;
};

std::string statement(StatementReader& r, ParseState& s) {
  const std::string_view key = r.tokens()[0];
  if (key != "colour") {
    if (s.seen.contains(key)) return r.where(key) + "appears twice";
    s.seen.emplace(key);
  }
  CalibrationProfile& p = s.profile;
  if (key == "camera") return readCamera(r, p.camera);
  if (key == "distortion") return readDistortion(r, p.camera);
  if (key == "camera2") return readCamera(r, s.stereo.camera);
  if (key == "distortion2") return readDistortion(r, s.stereo.camera);
  if (key == "stereo") return readStereo(r, s.stereo);
  if (key == "reprojection-rms") {
    double v = 0;
    std::string e = readScalar(r, "", 0.0, 1e6, v);
    p.reprojectionRms = v;
    return e;
  }
  if (key == "desk") return readDesk(r, p.desk.emplace());
  if (key == "hand") {
    double v = 0;
    std::string e = readScalar(r, "length", kMinHandLengthMm, kMaxHandLengthMm, v);
    p.handLengthMm = static_cast<float>(v);
    return e;
  }
  if (key == "white-balance") return readWhiteBalance(r, p.whiteBalance.emplace());
  if (key == "colour") {
    s.anyColour = true;
    return colour_text::readColour(r, s.colours, s.colourSeen);
  }
  if (key == "colour-model") {
    if (r.tokens().size() != 2) return r.where("colour-model") + "expected one path";
    p.colourModelPath = std::string(r.tokens()[1]);
    return {};
  }
  if (key == "end") {
    s.ended = true;
    return r.tokens().size() == 1 ? std::string() : r.where("end") + "takes no value";
  }
  return r.where(key) + "unknown statement";
}

// Checks of the file as a whole, after the last line.
std::string wholeFile(std::string_view source, ParseState& s) {
  const std::string src(source);
  if (!s.ended) return src + ": truncated: no 'end' statement (the file was cut short or not finished)";
  for (const char* required : {"camera", "distortion"}) {
    if (!s.seen.contains(std::string_view(required))) return src + ": field '" + required + "': missing";
  }
  const int stereoParts = static_cast<int>(s.seen.contains(std::string_view("camera2"))) +
                          static_cast<int>(s.seen.contains(std::string_view("distortion2"))) +
                          static_cast<int>(s.seen.contains(std::string_view("stereo")));
  if (stereoParts != 0 && stereoParts != 3) {
    return src + ": field 'stereo': camera2, distortion2 and stereo go together (found " +
           std::to_string(stereoParts) + " of 3)";
  }
  if (stereoParts == 3) s.profile.stereo = s.stereo;
  if (s.anyColour) {
    if (std::string e = colour_text::missingColour(source, s.colourSeen); !e.empty()) return e;
    s.profile.colours = s.colours;
  }
  if (Status v = validateProfile(s.profile); !v) return src + ": " + v.message();
  return {};
}

}  // namespace

Result<CalibrationProfile> parseProfile(std::string_view text, std::string_view sourceName) {
  ParseState state;
  std::string error = text::readStatements(text, sourceName, kProfileMagic, kProfileVersion, [&state](StatementReader& r) {
    return state.ended ? r.where(r.keyword()) + "text after 'end'" : statement(r, state);
  });
  if (error.empty()) error = wholeFile(sourceName, state);
  if (!error.empty()) return Result<CalibrationProfile>::error(error);
  return state.profile;
}

}  // namespace chromocap
