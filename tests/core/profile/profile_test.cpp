#include "chromocap/profile.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <string>

namespace chromocap {
namespace {

CalibrationProfile fullProfile() {
  CalibrationProfile p;
  p.camera.width = 1280;
  p.camera.height = 720;
  p.camera.fx = 1012.345678901;
  p.camera.fy = 1010.1;
  p.camera.cx = 641.25;
  p.camera.cy = 359.75;
  p.camera.distortion = {0.11, -0.25, 0.001, -0.0005, 0.07};
  p.reprojectionRms = 0.213;
  DeskPlane desk;
  desk.rotation = Eigen::AngleAxisd(2.1, Vec3d(1, 0.2, -0.3).normalized()).toRotationMatrix();
  desk.translation = Vec3d(-12.5, 80.25, 612.0);
  p.desk = desk;
  p.handLengthMm = 187.5f;
  Mat3f w;
  w << 1.1f, 0.01f, -0.02f, 0.03f, 0.97f, 0.0f, -0.01f, 0.05f, 1.4f;
  p.whiteBalance = w;
  ColourModel m;
  for (int c = 0; c < kColourCount; ++c) {
    m.colours[static_cast<std::size_t>(c)].mean = Vec3f(10.0f * c + 0.1f, 200.0f - 7.3f * c, 33.3f);
    Mat3f s;
    s << 30.0f + c, 2.5f, -1.0f, 2.5f, 20.0f, 0.5f, -1.0f, 0.5f, 12.0f;
    m.colours[static_cast<std::size_t>(c)].covariance = s;
  }
  p.colours = m;
  StereoCamera st;
  st.camera = p.camera;
  st.camera.fx = 990.5;
  st.rotation = Eigen::AngleAxisd(0.2, Vec3d(0, 1, 0)).toRotationMatrix();
  st.translation = Vec3d(-120.0, 0.5, 3.0);
  st.rmsError = 0.31;
  p.stereo = st;
  return p;
}

void expectSame(const CalibrationProfile& a, const CalibrationProfile& b) {
  EXPECT_EQ(a.camera.width, b.camera.width);
  EXPECT_EQ(a.camera.height, b.camera.height);
  EXPECT_EQ(a.camera.fx, b.camera.fx);
  EXPECT_EQ(a.camera.fy, b.camera.fy);
  EXPECT_EQ(a.camera.cx, b.camera.cx);
  EXPECT_EQ(a.camera.cy, b.camera.cy);
  EXPECT_EQ(a.camera.distortion, b.camera.distortion);
  EXPECT_EQ(a.reprojectionRms, b.reprojectionRms);
  ASSERT_EQ(a.desk.has_value(), b.desk.has_value());
  if (a.desk) {
    EXPECT_EQ(a.desk->rotation, b.desk->rotation);
    EXPECT_EQ(a.desk->translation, b.desk->translation);
  }
  EXPECT_EQ(a.handLengthMm, b.handLengthMm);
  ASSERT_EQ(a.whiteBalance.has_value(), b.whiteBalance.has_value());
  if (a.whiteBalance) {
    EXPECT_EQ(*a.whiteBalance, *b.whiteBalance);
  }
  ASSERT_EQ(a.colours.has_value(), b.colours.has_value());
  if (a.colours) {
    for (int c = 0; c < kColourCount; ++c) {
      EXPECT_EQ(a.colours->colours[c].mean, b.colours->colours[c].mean);
      EXPECT_EQ(a.colours->colours[c].covariance, b.colours->colours[c].covariance);
    }
  }
  EXPECT_EQ(a.colourModelPath, b.colourModelPath);
  ASSERT_EQ(a.stereo.has_value(), b.stereo.has_value());
  if (a.stereo) {
    EXPECT_EQ(a.stereo->camera.fx, b.stereo->camera.fx);
    EXPECT_EQ(a.stereo->rotation, b.stereo->rotation);
    EXPECT_EQ(a.stereo->translation, b.stereo->translation);
    EXPECT_EQ(a.stereo->rmsError, b.stereo->rmsError);
  }
}

TEST(Profile, RoundTripsEveryFieldExactly) {
  const CalibrationProfile p = fullProfile();
  const std::string text = formatProfile(p);
  Result<CalibrationProfile> back = parseProfile(text, "p.profile");
  ASSERT_TRUE(back) << back.message() << "\n" << text;
  expectSame(p, *back);
  EXPECT_EQ(formatProfile(*back), text);
}

TEST(Profile, RoundTripsTheMinimalProfileAndAColourModelPath) {
  CalibrationProfile p;
  p.colourModelPath = "glove.colours";
  Result<CalibrationProfile> back = parseProfile(formatProfile(p), "p.profile");
  ASSERT_TRUE(back) << back.message();
  expectSame(p, *back);
  EXPECT_FALSE(back->desk);
  EXPECT_FALSE(back->stereo);
}

// Replaces the first occurrence of `from` in the formatted full profile by `to`, parses, and
// returns the error ("" when it parsed).
std::string errorAfter(const std::string& from, const std::string& to) {
  std::string text = formatProfile(fullProfile());
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  Result<CalibrationProfile> r = parseProfile(text, "user.profile");
  return r ? std::string() : r.message();
}

TEST(Profile, NamesTheLineAndFieldOfABadNumber) {
  EXPECT_EQ(errorAfter("fy 1010.1", "fy 1O10.1"), "user.profile:3: field 'fy': '1O10.1' is not a number");
  EXPECT_EQ(errorAfter("fy 1010.1", "fy -3"), "user.profile:3: field 'fy': must be > 0");
  EXPECT_EQ(errorAfter("width 1280", "width 12.5"),
            "user.profile:3: field 'width': must be a whole number of pixels 1..65535");
  EXPECT_EQ(errorAfter("k3 0.07", "k3 nan"), "user.profile:4: field 'k3': 'nan' is not a number");
  EXPECT_NE(errorAfter("length 187.5", "length 1875").find("field 'length': must be 100"), std::string::npos);
}

TEST(Profile, NamesAMissingField) {
  EXPECT_EQ(errorAfter(" cx 641.25", ""), "user.profile:3: field 'cx': missing (expected 'cx', got 'cy')");
  EXPECT_EQ(errorAfter(" k3 0.07", ""), "user.profile:4: field 'k3': missing (expected 'k3', got end of line)");
  std::string text = formatProfile(fullProfile());
  const std::size_t d = text.find("distortion k1");
  text.erase(d, text.find('\n', d) + 1 - d);
  Result<CalibrationProfile> r = parseProfile(text, "user.profile");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.message(), "user.profile: field 'distortion': missing");
  EXPECT_NE(errorAfter("colour 7 mean", "# colour 7 mean").find("field 'colour': id 7 is missing"),
            std::string::npos);
  EXPECT_NE(errorAfter("stereo rotation", "# stereo rotation").find("go together (found 2 of 3)"),
            std::string::npos);
}

TEST(Profile, RefusesAnotherVersionAndOtherFiles) {
  EXPECT_EQ(errorAfter("chromocap-profile 1", "chromocap-profile 2"),
            "user.profile:1: field 'header': unsupported version 2 (this build reads version 1)");
  EXPECT_EQ(errorAfter("chromocap-profile 1", "chromocap-colour-model 1"),
            "user.profile:1: field 'header': expected 'chromocap-profile 1'");
  Result<CalibrationProfile> empty = parseProfile("# nothing\n\n", "e.profile");
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.message(), "e.profile: empty, expected 'chromocap-profile 1'");
}

TEST(Profile, RefusesATruncatedFileAtEveryCut) {
  const std::string text = formatProfile(fullProfile());
  // Every prefix that loses the final "end" line is refused, wherever the cut falls (mid-number
  // cuts included); none is accepted as a shorter valid profile.
  const std::size_t endAt = text.rfind("end\n");
  for (std::size_t cut = 0; cut < endAt + 2; cut += 7) {
    Result<CalibrationProfile> r = parseProfile(std::string_view(text).substr(0, cut), "cut.profile");
    EXPECT_FALSE(r) << "accepted a file cut at " << cut;
  }
  Result<CalibrationProfile> r = parseProfile(std::string_view(text).substr(0, endAt), "cut.profile");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.message(), "cut.profile: truncated: no 'end' statement (the file was cut short or not finished)");
}

TEST(Profile, RefusesDuplicatesUnknownStatementsAndBadRotations) {
  const std::string text = formatProfile(fullProfile());
  const auto lines = std::count(text.begin(), text.end(), '\n');  // the added line takes 'end''s place
  EXPECT_EQ(errorAfter("end\n", "hand length 190\nend\n"),
            "user.profile:" + std::to_string(lines) + ": field 'hand': appears twice");
  EXPECT_NE(errorAfter("end\n", "focus 3\nend\n").find("field 'focus': unknown statement"), std::string::npos);
  EXPECT_NE(errorAfter("end\n", "end\ncamera width 1\n").find("text after 'end'"), std::string::npos);
  EXPECT_NE(errorAfter("desk rotation ", "desk rotation 2 0 0 0 1 0 0 0 1 # ").find("field 'rotation': not a rotation"),
            std::string::npos);
  EXPECT_NE(errorAfter("colour 3 mean", "colour 2 mean").find("field 'colour': id 2 appears twice"),
            std::string::npos);
  EXPECT_NE(errorAfter("end\n", "colour-model g.colours\nend\n").find("exclusive"), std::string::npos);
}

TEST(Profile, DeskHeightIsMeasuredAlongTheDeskNormal) {
  DeskPlane desk;
  desk.rotation = Eigen::AngleAxisd(0.7, Vec3d(1, 0, 0)).toRotationMatrix();
  desk.translation = Vec3d(5, -20, 600);
  const Vec3d above = desk.rotation * Vec3d(30, 40, 12) + desk.translation;
  EXPECT_NEAR(desk.height(above), 12.0, 1e-9);
  EXPECT_NEAR(desk.height(desk.translation), 0.0, 1e-9);
}

TEST(Profile, CameraForSourceScalesAndRefusesAnotherAspect) {
  CameraIntrinsics c;
  c.fx = 610;
  c.fy = 605;
  Result<CameraIntrinsics> same = cameraForSource(c, 640, 480);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->fx, 610);
  Result<CameraIntrinsics> big = cameraForSource(c, 1280, 960);
  ASSERT_TRUE(big);
  EXPECT_DOUBLE_EQ(big->fx, 1220);
  EXPECT_DOUBLE_EQ(big->cx, (319.5 + 0.5) * 2 - 0.5);
  Result<CameraIntrinsics> vimc = cameraForSource(c, 636, 480);
  ASSERT_TRUE(vimc) << vimc.message();
  EXPECT_EQ(vimc->width, 636);
  Result<CameraIntrinsics> wide = cameraForSource(c, 1280, 720);
  ASSERT_FALSE(wide);
  EXPECT_NE(wide.message().find("1280x720"), std::string::npos);
  EXPECT_NE(wide.message().find("640x480"), std::string::npos);
}

}  // namespace
}  // namespace chromocap
