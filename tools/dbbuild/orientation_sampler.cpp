#include "orientation_sampler.h"

#include <cmath>

namespace chromocap::dbbuild {

namespace {
constexpr double kPi = 3.14159265358979323846;
double fraction(double x) { return x - std::floor(x); }
}  // namespace

Status OrientationEnvelope::validate() const {
  if (!(maxTiltDeg >= 0.0f && maxTiltDeg <= 90.0f))
    return Status::error("orientation.max_tilt_deg: must be within 0..90");
  if (!(maxRollDeg >= 0.0f && maxRollDeg <= 180.0f))
    return Status::error("orientation.max_roll_deg: must be within 0..180");
  return Status::ok();
}

Eigen::Quaternionf canonicalOrientation() {
  // Hand +Y (toward the fingers) -> camera -y (up in the image); hand +Z (dorsal) -> camera +z
  // (away from the camera), so the palm faces the camera: a half turn about the optical axis.
  return Eigen::Quaternionf(Eigen::AngleAxisf(static_cast<float>(kPi), Vec3f::UnitZ()));
}

Eigen::Quaternionf sampleOrientation(const OrientationEnvelope& envelope, std::uint64_t index) {
  // R3: the plastic-number generalisation of the golden-ratio sequence to three dimensions.
  constexpr double g = 1.22074408460575947536;
  const double n = static_cast<double>(index) + 1.0;
  const double u1 = fraction(0.5 + n / g), u2 = fraction(0.5 + n / (g * g)),
               u3 = fraction(0.5 + n / (g * g * g));
  const double deg = kPi / 180.0;
  const float roll = static_cast<float>((2.0 * u1 - 1.0) * envelope.maxRollDeg * deg);
  const float tiltX = static_cast<float>((2.0 * u2 - 1.0) * envelope.maxTiltDeg * deg);
  const float tiltY = static_cast<float>((2.0 * u3 - 1.0) * envelope.maxTiltDeg * deg);
  Eigen::Quaternionf q = Eigen::AngleAxisf(roll, Vec3f::UnitZ()) *
                         Eigen::AngleAxisf(tiltX, Vec3f::UnitX()) *
                         Eigen::AngleAxisf(tiltY, Vec3f::UnitY());
  if (envelope.backOfHand && (index % 2 == 1))
    q = q * Eigen::Quaternionf(Eigen::AngleAxisf(static_cast<float>(kPi), Vec3f::UnitY()));
  return (q * canonicalOrientation()).normalized();
}

}  // namespace chromocap::dbbuild
