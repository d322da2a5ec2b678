// The database builder (§4.1): natural poses -> low-dispersion articulations -> orientations
// -> rendered, normalised entries, in parallel and deterministically (the same options give
// the same file bytes, whatever the thread count).
#pragma once

#include "natural_poses.h"
#include "orientation_sampler.h"

#include "chromocap/camera.h"
#include "chromocap/database_writer.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/status.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace chromocap::dbbuild {

struct BuildOptions {
  std::size_t entries = 5000;
  int orientationsPerArticulation = 25;
  std::size_t candidatesPerArticulation = 6;  // natural-pose collection = this x articulations
  float referenceDepthMm = 700.0f;            // the desk workspace's centre (§6.1.1)
  CameraIntrinsics camera;                     // render camera (640x480 default)
  OrientationEnvelope orientations;
  std::uint64_t seed = 1;
  int threads = 0;                             // 0: all hardware threads
  std::string description;
  // §4.2 learned code length (code_trainer.h), trained after the entries are rendered;
  // 0 = no codes (the tracker then needs the brute-force lookup).
  int codeBits = 192;

  Status validate() const;
};

// Builds the entries of a database for `model` wearing `garment`. `progress` is called from
// the calling thread only.
Result<DatabaseWriter> buildDatabase(const HandModel& model, const Garment& garment,
                                     const BuildOptions& options, const Progress& progress = {});

}  // namespace chromocap::dbbuild
