// The built-in simulators as the live seam's cameras (live_session.h): `chromocap track
// sim:NAME` and chromocapd's `source = sim:NAME` in every mode. The one-glove mode keeps
// SimulatedFrameSource (sim_source.h); two gloves render through TwoHandSimulator, one glove
// in two cameras through StereoFrameSimulator, the shirt through BodySimulator. The two-camera
// simulators render both views of a frame at once: the two sources share one renderer, each
// holding its own copy of its view, so each can be read from its own capture thread (the
// appliance's) and its frame stays valid until that source's next next(), as a camera's does.
// Camera 2's frames are stamped `offsetMs` after camera 1's, and rendered at that instant.
#pragma once

#include "live_session.h"
#include "sequence.h"
#include "sim/frame_simulator.h"

#include "chromocap/io.h"

#include <array>
#include <memory>
#include <optional>
#include <string>

namespace chromocap::eval {

struct SimSourceOptions {
  std::string sequence;          // a built-in sequence of the mode's kind (hand, two-hand, body)
  std::optional<poses::Sequence> handSequence;  // one glove: this one instead (a --poses file)
  sim::SimulationConfig config;  // the glove simulators' (the camera is the session's)
  int frames = 90;               // hand modes; the body's sequences have their own length (0)
  int bodyFrames = 0;            // 0: the body sequence's natural length
  std::uint64_t seed = 1;        // the motion's seed
  bool loop = false;
  double offsetMs = 0.0;         // camera 2 this much after camera 1 (0..30; the pairing's offset)
  bool lamp = false;             // the body: §6.3's tungsten lamp
  // Two-camera and two-glove simulators: release camera 1's frames in real time at this rate
  // (camera 2's follow each render, their stamps `offsetMs` later); 0: as fast as asked. The
  // one-glove source is paced by the caller (firmware/paced_source.h).
  double paceFps = 0.0;
};

// Sources for scene.mode: [0] camera 1, [1] camera 2 (null with one camera). Errors name the
// sequence (an unknown name lists the mode's names).
Result<std::array<std::unique_ptr<FrameSource>, 2>> openSimulatedSources(const LiveScene& scene,
                                                                        const SimSourceOptions& options);

}  // namespace chromocap::eval
