// Loading what a tracking session needs — garment, colour model, database — with errors that
// name the file, and the default locations of the files that ship with chromocap.
#pragma once

#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/status.h"

#include <string>

namespace chromocap::eval {

// deploy/ in the source tree (or CHROMOCAP_DATA_DIR when set): garments/, colours/.
std::string dataDirectory();
std::string defaultGarmentPath();  // <data>/garments/glove20.garment
// <data>/tracker/ik.covariances (learned by `chromocap ik learn`), or empty when it is not
// installed: the tracker then uses defaultIkCovariances().
std::string defaultIkCovariancesPath();

Result<std::string> readTextFile(const std::string& path);
Result<Garment> loadGarment(const std::string& path);
Result<ColourModel> loadColourModel(const std::string& path);
// Writes the text atomically (temp file + rename).
Status writeTextFile(const std::string& path, const std::string& text);

}  // namespace chromocap::eval
