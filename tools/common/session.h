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
#include <string>

namespace chromocap::eval {

struct SessionOptions {
  std::string database;  // required
  std::string garment;   // empty: the default glove file
  std::string colours;   // empty: the profile's, else fit on simulated calibration frames (colour_calibration.h)
  std::string profile;   // empty: none; else camera, colours and white balance come from it (profile.h)
  TrackerConfig tracker;
  CameraIntrinsics camera;  // replaced by the profile's camera when there is a profile
};

struct Session {
  platform::DatabaseFile database;
  Garment garment;
  HandModel model;
  ColourModel colours;
  platform::SteadyClock clock;
  std::unique_ptr<Tracker> tracker;
};

// Opens and cross-checks everything (the database must have been built for this garment's
// colouring); errors name the file or field at fault.
Result<std::unique_ptr<Session>> openSession(const SessionOptions& options);

}  // namespace chromocap::eval
