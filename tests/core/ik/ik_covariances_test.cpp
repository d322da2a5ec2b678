// §4.3 / §5.3.4 covariances: learning on synthetic data with a known spread, the floors and
// shrinkage, the local-average reference, defaults, and the text format.
#include "chromocap/ik_covariances.h"

#include "chromocap/ik_kinematics.h"
#include "ik_test_scene.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace chromocap {
namespace {

// Standard deviations in tangent order (tx ty tz mm, rotation rad, finger angles rad).
PoseTangent spread(double t, double tz, double r, double f) {
  PoseTangent s = PoseTangent::Constant(f);
  s[0] = s[1] = t;
  s[2] = tz;
  s.segment<3>(3).setConstant(r);
  return s;
}

struct Training {
  std::vector<IkTrainingFrame> frames;
  std::vector<std::vector<IkConstraint>> constraints;  // owned here, viewed by the frames
};

// References random; priors and previous poses the reference (+) Gaussian noise of the given
// spread, with tz correlated to tx (rho) in the prior; constraints at the reference's
// projection plus isotropic pixel noise.
Training makeTraining(const HandModel& m, const CameraIntrinsics& cam, int n,
                      const PoseTangent& priorSd, const PoseTangent& temporalSd, double pixelSd,
                      double rho, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::vector<int> vertices = iktest::verticesOnEveryBone(m, 1);
  Training t;
  t.constraints.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    IkTrainingFrame f;
    f.reference = iktest::frontalPose(m, rng);
    PoseTangent dp, dh;
    for (int k = 0; k < kDofCount; ++k) dp[k] = priorSd[k] * g(rng), dh[k] = temporalSd[k] * g(rng);
    if (priorSd[0] > 0.0) dp[2] = rho * priorSd[2] / priorSd[0] * dp[0] + std::sqrt(1.0 - rho * rho) * dp[2];
    f.prior = applyTangent(f.reference, dp);
    if (i % 10 != 0) f.previous = applyTangent(f.reference, dh);  // every tenth: after a loss
    std::vector<IkConstraint>& cs = t.constraints[static_cast<std::size_t>(i)];
    cs = iktest::syntheticConstraints(m, cam, f.reference, vertices);
    for (IkConstraint& c : cs)
      c.observed += Vec2f(static_cast<float>(pixelSd * g(rng)), static_cast<float>(pixelSd * g(rng)));
    f.constraints = cs;
    t.frames.push_back(f);
  }
  return t;
}

TEST(IkCovariances, LearningRecoversAKnownSpread) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::distortedCamera();
  const PoseTangent priorSd = spread(12.0, 30.0, 0.08, 0.12);
  const PoseTangent temporalSd = spread(4.0, 6.0, 0.03, 0.05);
  const Training t = makeTraining(m, cam, 3000, priorSd, temporalSd, 2.0, 0.6, 51);
  IkLearningOptions options;
  options.shrinkage = 0.0;
  Result<IkCovariances> c = learnIkCovariances(t.frames, m, cam, options);
  ASSERT_TRUE(c.isOk()) << c.message();
  EXPECT_NEAR(c->constraint(0, 0), 4.0, 0.2);
  EXPECT_NEAR(c->constraint(1, 1), 4.0, 0.2);
  EXPECT_NEAR(c->constraint(0, 1), 0.0, 0.2);
  for (int k = 0; k < kDofCount; ++k) {
    EXPECT_NEAR(c->prior(k, k), priorSd[k] * priorSd[k], 0.1 * priorSd[k] * priorSd[k]) << k;
    EXPECT_NEAR(c->temporal(k, k), temporalSd[k] * temporalSd[k], 0.1 * temporalSd[k] * temporalSd[k]) << k;
  }
  // The correlation of wrist depth with x survives; an uncorrelated pair is near zero.
  EXPECT_NEAR(c->prior(0, 2) / std::sqrt(c->prior(0, 0) * c->prior(2, 2)), 0.6, 0.05);
  EXPECT_NEAR(c->prior(0, 1) / std::sqrt(c->prior(0, 0) * c->prior(1, 1)), 0.0, 0.06);
  // Shrinkage scales the off-diagonal and keeps the diagonal.
  options.shrinkage = 0.5;
  Result<IkCovariances> s = learnIkCovariances(t.frames, m, cam, options);
  ASSERT_TRUE(s.isOk()) << s.message();
  EXPECT_NEAR(s->prior(0, 2), 0.5 * c->prior(0, 2), 1e-9 * std::abs(c->prior(0, 2)));
  EXPECT_DOUBLE_EQ(s->prior(5, 5), c->prior(5, 5));
}

TEST(IkCovariances, FloorsBoundEveryWeight) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  // No noise at all: every learned variance would be zero, an infinite weight.
  const Training t = makeTraining(m, cam, 40, PoseTangent::Zero(), PoseTangent::Zero(), 0.0, 0.0, 53);
  const IkLearningOptions o;
  Result<IkCovariances> c = learnIkCovariances(t.frames, m, cam, o);
  ASSERT_TRUE(c.isOk()) << c.message();
  EXPECT_NEAR(c->constraint(0, 0), o.constraintFloorPx2, 1e-6);
  for (int k = 0; k < kDofCount; ++k) {
    const double floor = k < 3 ? o.translationFloorMm2 : k < 6 ? o.rotationFloorRad2 : o.fingerFloorRad2;
    EXPECT_NEAR(c->prior(k, k), floor, 1e-3 * floor) << k;
    EXPECT_NEAR(c->temporal(k, k), floor, 1e-3 * floor) << k;
  }
  EXPECT_TRUE(validateIkCovariances(*c).isOk());
}

TEST(IkCovariances, LearningNamesWhatIsMissing) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  Training t = makeTraining(m, cam, 12, spread(1, 1, 0.1, 0.1), spread(1, 1, 0.1, 0.1), 1.0, 0.0, 55);
  Result<IkCovariances> c = learnIkCovariances(t.frames, m, cam);
  ASSERT_TRUE(c.isOk()) << c.message();  // 12 frames, 10 of them with a previous pose
  t.frames.resize(9);
  c = learnIkCovariances(t.frames, m, cam);
  ASSERT_FALSE(c.isOk());
  EXPECT_NE(c.message().find("prior: 9 frames"), std::string::npos) << c.message();
  t = makeTraining(m, cam, 12, spread(1, 1, 0.1, 0.1), spread(1, 1, 0.1, 0.1), 1.0, 0.0, 55);
  for (IkTrainingFrame& f : t.frames) f.previous.reset();
  c = learnIkCovariances(t.frames, m, cam);
  ASSERT_FALSE(c.isOk());
  EXPECT_NE(c.message().find("temporal"), std::string::npos) << c.message();
  std::vector<IkConstraint> bad(1);
  bad[0].vertex = -1;
  t.frames[3].constraints = bad;
  c = learnIkCovariances(t.frames, m, cam);
  ASSERT_FALSE(c.isOk());
  EXPECT_NE(c.message().find("frame 3"), std::string::npos) << c.message();
}

TEST(IkCovariances, ReferenceIsTheFiveFrameAverageAcrossTheWrap) {
  // Uniform rotation about a fixed axis through pi, and linear finger and wrist motion: the
  // window average of each interior frame is that frame, even where the rotation vectors flip.
  std::vector<HandPose> poses;
  const Vec3f axis = Vec3f(0.1f, -0.2f, 1.0f).normalized();
  for (int i = 0; i < 12; ++i) {
    HandPose q = HandModel::neutralPose();
    setPoseRotation(q, Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float> - 0.2f + 0.04f * i, axis)));
    q[dof::kTx] = 2.0f * i;
    q[dof::finger(2, 0)] = 0.05f * i;
    poses.push_back(q);
  }
  std::vector<HandPose> ref(poses.size());
  ikReferencePoses(poses, ref);
  for (std::size_t i = 2; i + 2 < poses.size(); ++i) {
    EXPECT_LT(poseDifference(ref[i], poses[i]).norm(), 1e-4) << i;
  }
  // The ends average a truncated window: frame 0 is the mean of frames 0..2, i.e. frame 1.
  EXPECT_LT(poseDifference(ref[0], poses[1]).norm(), 1e-4);
  EXPECT_LT(poseDifference(ref.back(), poses[poses.size() - 2]).norm(), 1e-4);
  // A jittered frame is pulled back toward its neighbours.
  poses[6][dof::kTz] += 10.0f;
  ikReferencePoses(poses, ref);
  EXPECT_NEAR(ref[6][dof::kTz], poses[5][dof::kTz] + 2.0f, 1e-3);
}

TEST(IkCovariances, DefaultsAreValid) {
  const IkCovariances c = defaultIkCovariances();
  EXPECT_TRUE(validateIkCovariances(c).isOk());
  EXPECT_DOUBLE_EQ(c.constraint(0, 0), 9.0);
  EXPECT_DOUBLE_EQ(c.prior(2, 2), 1600.0);
}

TEST(IkCovariances, TextRoundTripIsExact) {
  const HandModel m = HandModel::create();
  const CameraIntrinsics cam = iktest::pinholeCamera();
  const Training t = makeTraining(m, cam, 60, spread(12, 30, 0.08, 0.12), spread(4, 6, 0.03, 0.05), 2.0, 0.5, 57);
  Result<IkCovariances> c = learnIkCovariances(t.frames, m, cam);
  ASSERT_TRUE(c.isOk()) << c.message();
  const std::string text = formatIkCovariances(*c);
  EXPECT_EQ(text.rfind("chromocap-ik-covariances 1\n", 0), 0u);
  Result<IkCovariances> back = parseIkCovariances(text, "learned.ikcov");
  ASSERT_TRUE(back.isOk()) << back.message();
  EXPECT_EQ(back->constraint, c->constraint);
  EXPECT_EQ(back->prior, c->prior);
  EXPECT_EQ(back->temporal, c->temporal);
  EXPECT_EQ(formatIkCovariances(*back), text);
}

std::string replaceLine(const std::string& text, int line, const std::string& with) {
  std::string out;
  std::size_t start = 0;
  for (int i = 1; start <= text.size(); ++i) {
    const std::size_t nl = text.find('\n', start);
    const std::string current = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    if (i == line) {
      out += with;
    } else {
      out += current;
    }
    if (nl == std::string::npos) break;
    out += '\n';
    start = nl + 1;
  }
  return out;
}

void expectError(const std::string& text, const std::string& part) {
  Result<IkCovariances> r = parseIkCovariances(text, "cov.txt");
  ASSERT_FALSE(r.isOk()) << "expected an error containing '" << part << "'";
  EXPECT_NE(r.message().find(part), std::string::npos) << r.message();
  EXPECT_EQ(r.message().rfind("cov.txt", 0), 0u) << r.message();
}

TEST(IkCovariances, TextErrorsNameSourceLineAndField) {
  const std::string good = formatIkCovariances(defaultIkCovariances());
  // Line 1 header, 2 comment, 3 constraint, 4 comment, 5..30 prior rows, 31..56 temporal rows.
  ASSERT_TRUE(parseIkCovariances(good, "cov.txt").isOk());
  expectError("", "empty");
  expectError(replaceLine(good, 1, "chromocap-ik-covariances 2"), "cov.txt:1: field 'header': unsupported version 2");
  expectError(replaceLine(good, 1, "chromocap-colour-model 1"), "cov.txt:1: field 'header'");
  expectError(replaceLine(good, 3, "constraint 9 0"), "cov.txt:3: field 'constraint': expected 3 numbers");
  expectError(replaceLine(good, 3, "constraint 9 x 9"), "cov.txt:3: field 'constraint': 'x' is not a number");
  expectError(replaceLine(good, 3, ""), "field 'constraint': missing");
  expectError(replaceLine(good, 8, "prior 3 1 2 3"), "cov.txt:8: field 'prior row 3': expected 26 numbers, found 3");
  expectError(replaceLine(good, 8, "prior 27 1"), "cov.txt:8: field 'prior': expected a row 0..25");
  const std::size_t line7 = good.find("prior 2 ");
  expectError(replaceLine(good, 8, good.substr(line7, good.find('\n', line7) - line7)),
              "cov.txt:8: field 'prior row 2': appears twice");
  expectError(replaceLine(good, 40, ""), "field 'temporal': row 9 is missing");
  expectError(replaceLine(good, 20, "bogus 1 2"), "cov.txt:20: field 'bogus': unknown keyword");
  // Structurally fine but not positive definite (a negative variance).
  std::string negative = good;
  const std::size_t row0 = negative.find("prior 0 ");
  negative.replace(row0, std::string("prior 0 225").size(), "prior 0 -225");
  expectError(negative, "field 'prior': not positive definite");
  // Not symmetric.
  std::string skewed = good;
  const std::size_t row1 = skewed.find("prior 1 ");
  skewed.replace(row1, std::string("prior 1 0").size(), "prior 1 5");
  expectError(skewed, "field 'prior': not symmetric at (0, 1)");
}

}  // namespace
}  // namespace chromocap
