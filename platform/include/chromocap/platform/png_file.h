// PNG images on disk (libpng), for overlays, strips and the simulator's frames.
#pragma once

#include "chromocap/image.h"
#include "chromocap/status.h"

#include <string>

namespace chromocap::platform {

// Writes 8-bit RGB. The file appears complete or not at all (temp file + rename).
Status writePng(const std::string& path, const RgbImageView& image);
// Reads any PNG as 8-bit RGB (palette, grey and alpha are converted).
Result<RgbImage> readPng(const std::string& path);

}  // namespace chromocap::platform
