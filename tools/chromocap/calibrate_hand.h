// chromocap calibrate hand (calibrate_command.cpp registers it): the hand length measured
// (--length) or found automatically (§6.1.1, --auto; tools/calib/hand_size.h).
#pragma once

#include "session.h"

#include <string>

namespace chromocap::cli {

struct HandArgs {
  std::string profile;
  float lengthMm = 0;
  bool automatic = false;
  eval::SessionOptions session;  // --auto: the database, garment, colours, IK covariances
  std::string source;            // --auto: frames of the hand lying flat on the desk
  int frames = 8;                // --auto: how many of them to use
  int timeoutMs = 5000;          // --auto: a camera that delivers nothing for this long has vanished
};

int runHand(const HandArgs& args);

}  // namespace chromocap::cli
