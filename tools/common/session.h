// Everything one tracking session holds: the mapped database, the garment, the hand model sized
// as the database was built, the colour model and the tracker over them.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/platform/mapped_file.h"
#include "chromocap/platform/steady_clock.h"
#include "chromocap/tracker.h"

#include <memory>
#include <optional>
#include <string>

namespace chromocap::eval {

struct SessionOptions {
  std::string database;  // required
  std::string garment;   // empty: the default glove file
  std::string colours;   // empty: the profile's, else fit on simulated calibration frames (colour_calibration.h)
  std::string profile;   // empty: none; else camera, colours and white balance come from it (profile.h)
  std::string ikCovariances;  // empty: the shipped file if there is one, else the defaults
  TrackerConfig tracker;
  CameraIntrinsics camera;  // replaced by the profile's camera when there is a profile
  // The hand model takes the profile's hand length even when the database was built for
  // another: the tracker then scales its depth placement by model / database length
  // (Tracker::create, §6.1.1). Off, such a profile is refused (more than kHandLengthToleranceMm
  // apart): a database built for the user's hand is the better match, so scaling is asked for.
  bool scaleHand = false;
};

struct Session {
  platform::DatabaseFile database;
  Garment garment;
  HandModel model;
  ColourModel colours;
  platform::SteadyClock clock;
  std::unique_ptr<Tracker> tracker;
  std::optional<Mat3f> whiteBalance;  // the profile's W (§5.2), applied to every tracker built
  bool cameraMatched = false;  // matchCameraToSource has seen the source's first frame
};

// Replaces the session's tracker by a new one with `config` and `camera` (the ablations of
// `chromocap evaluate`, or a source whose negotiated size differs from the camera model).
Status rebuildTracker(Session& session, const TrackerConfig& config, const CameraIntrinsics& camera);

// The tracker's camera follows the source's negotiated format: call with every frame before
// tracking it. The first frame of another size than the camera model rescales the model to it
// (CameraIntrinsics::scaled) and rebuilds the tracker, saying so on stderr; a later change of
// size is an error naming the source, the frame and both sizes (the tracker would otherwise
// answer 'no glove' for every frame).
Status matchCameraToSource(Session& session, const Frame& frame, const std::string& sourceName);

// Opens and cross-checks everything (the database must have been built for this garment's
// colouring); errors name the file or field at fault.
Result<std::unique_ptr<Session>> openSession(const SessionOptions& options);

}  // namespace chromocap::eval
