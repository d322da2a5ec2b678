// Extrinsics of a second camera (§6.1.2 uses two cameras for the upper body): pairs of images of
// one board taken at the same moment; each camera's intrinsics fixed from its own calibration.
#pragma once

#include "camera_calibration.h"

#include "chromocap/profile.h"

namespace chromocap::calib {

// first[i] and second[i] show the board at the same moment. Pairs where either camera misses
// the board (or a ChArUco corner set differs) use only the corners both see; at least
// kMinCalibrationViews pairs must remain. Returns camera 2 with X_2 = R X_1 + t (mm).
Result<StereoCamera> calibrateStereo(const std::vector<NamedImage>& first, const std::vector<NamedImage>& second,
                                     const BoardSpec& board, const CameraIntrinsics& camera1,
                                     const CameraIntrinsics& camera2);

}  // namespace chromocap::calib
