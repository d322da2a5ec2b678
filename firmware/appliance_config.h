// The appliance's configuration: a small key = value file (/etc/chromocap/chromocapd.conf on
// the device) that the command line can override. Every key is validated up front; an error
// names the file, the line and the key.
#pragma once

#include "chromocap/status.h"

#include <string>
#include <string_view>
#include <vector>

namespace chromocap::firmware {

struct ApplianceConfig {
  std::string database;                 // pose database file (required)
  std::string garment;                  // empty: the default glove
  std::string colours;                  // empty: fitted on simulated calibration frames
  std::string source = "auto";          // auto: first V4L2 camera, else the synthetic sequence
  std::vector<std::string> sinks;       // pose outputs (platform::openPoseSink URIs)
  std::string sequence = "medley";      // synthetic sequence when there is no camera
  int frames = 0;                       // stop after this many frames (0: run until stopped)
  int neighbours = 10;
  std::string strip;                    // synthetic mode: PNG strip of truth vs estimate
};

// Parses `text` (from `sourceName`) over `config`, keeping values the text does not set.
// Syntax: one `key = value` per line, '#' comments; `sink` may repeat.
Status parseApplianceConfig(std::string_view text, std::string_view sourceName, ApplianceConfig& config);

}  // namespace chromocap::firmware
