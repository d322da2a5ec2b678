// chromocap colours fit (colours_command.cpp registers it).
#pragma once

#include "chromocap/image.h"
#include "chromocap/status.h"

#include <string>
#include <vector>

namespace chromocap::cli {

struct ColoursFitArgs {
  std::vector<std::string> photos;
  std::string source;               // or one photograph from this camera (colours_capture.h)
  int countdown = 90;               // --source: frames before the photograph
  std::string preview;              // --source: the frame with the box, during the countdown
  std::string savePhoto;            // --source: the photograph taken
  std::vector<std::string> labels;  // one per photo, or none with --box
  std::string box;                  // X,Y,W,H around the open hand (first photo)
  std::string whitePatch;           // X,Y,W,H of a grey card (first photo)
  std::string reference;            // reference colour model: nominal colours and the W target
  std::string garment;
  std::string output;
  std::string profile;
  std::string overlay;
};

int runColoursFit(const ColoursFitArgs& args);

// "X,Y,W,H" -> [X, X+W) x [Y, Y+H); errors name the option.
Result<ImageRegion> parseRegion(const std::string& option, const std::string& text);

}  // namespace chromocap::cli
