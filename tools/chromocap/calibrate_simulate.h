// chromocap calibrate simulate (calibrate_command.cpp registers it).
#pragma once

#include "chromocap/camera.h"

#include <string>

namespace chromocap::cli {

// The camera the simulated board and desk views are rendered through.
CameraIntrinsics simulatedWebcam();
int runCalibrateSimulate(const std::string& outputFolder);

}  // namespace chromocap::cli
