// §6.1.1 automatic hand size: "by asking the user to hold his hand flat against the desk. We
// iteratively try twelve hand sizes of between 170 [mm] and 290 [mm] long. For each hand size,
// we estimate the height of the virtual hand using our IK solver and choose the size that best
// estimates the hand to be 1 cm (or resting) above the desk."
//
// One database serves every size: its tiny images are scale-normalised, so the articulation
// and orientation it gives hold for any hand, and the tracker scales only the depth placement
// by model / database length (core/src/tracker/place_in_camera.h). A model that is too small
// is placed too near the camera and floats above the desk; one too large sinks below it.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/colour_model.h"
#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/profile.h"
#include "chromocap/status.h"
#include "chromocap/tracker.h"
#include "chromocap/types.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace chromocap::calib {

struct HandSizeSearch {
  float minLengthMm = 170.0f;  // §6.1.1's range, wrist crease to middle fingertip
  float maxLengthMm = 290.0f;
  int sizes = 12;
  float targetHeightMm = 10.0f;  // "1 cm (or resting) above the desk"

  Status validate() const;  // names the offending field
};

// The sizes tried: `sizes` lengths evenly spaced from minLengthMm to maxLengthMm inclusive.
std::vector<float> handSizeCandidates(const HandSizeSearch& search);

// The palm's height above the desk: the mean signed height of the wrist and the four finger
// MCP joints (the palm's skeleton; a hand resting flat has it about half the palm's thickness
// above the surface).
double palmHeightMm(const Joints3& joints, const DeskPlane& desk);

// A hand lying flat on the desk, palm down (hand +z, dorsal, along the desk's normal; fingers
// along the desk's +y, away from the user), the wrist over `deskPointMm` and the palm
// (palmHeightMm) `heightMm` above the desk; finger angles zero. For simulated calibration
// frames and tests.
HandPose flatHandOnDesk(const HandModel& model, const DeskPlane& desk, const Vec2d& deskPointMm,
                        double heightMm = 10.0);

struct HandSizeTrial {
  float lengthMm = 0;
  int framesFound = 0;           // frames where the glove was tracked and the flat solve ran
  double palmHeightMm = 0;       // median over those frames, after solveFlatOnDesk (flat_hand_ik.h)
  double spreadMm = 0;           // median absolute deviation of those heights
  double trackerHeightMm = 0;    // median height of the tracker's own pose (its IK, no desk prior)
  bool usable = false;           // found in at least half the frames
};

struct HandSizeEstimate {
  float lengthMm = 0;  // the usable trial whose height is nearest the target
  std::vector<HandSizeTrial> trials;
};

// What a tracker needs besides the hand model; all must outlive the call.
struct HandSizeTracking {
  const DatabaseView* database = nullptr;
  const Garment* garment = nullptr;
  const ColourModel* colours = nullptr;
  CameraIntrinsics camera;
  TrackerConfig config;
  std::optional<Mat3f> whiteBalance;  // the profile's W (§5.2), if any
};

// Tracks `frames` (the flat hand on the desk, in order) once per candidate size, each with a
// fresh tracker, solves each tracked frame's IK again with the hand held flat on the desk
// (flat_hand_ik.h) and measures the palm's height above `desk`. Fails, naming `sourceName`,
// when no size tracks the glove in at least half the frames.
Result<HandSizeEstimate> estimateHandSize(std::span<const RgbImage> frames, const std::string& sourceName,
                                          const DeskPlane& desk, const HandSizeTracking& tracking,
                                          const HandSizeSearch& search = {});

}  // namespace chromocap::calib
