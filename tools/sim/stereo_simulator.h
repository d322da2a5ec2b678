// A stereo rig in the simulator (§8.2.1, §6.1.2): the same motion rendered by two cameras with a
// known relative pose (StereoCamera, the calibration profile's stereo extrinsics), ground truth
// in each camera's own frame. The cameras may be unsynchronised: camera 2's frame i shows the
// motion at frameIndex / fps + offsetSeconds (0..30 ms for §6.1.2's webcams), i.e. the pairing
// source's FramePair::offsetNs = t_2 - t_1 = offset.
//
// Camera 2 gets its own FrameSimulator: its intrinsics, the same lights turned into its frame
// (they are fixed in the room, so a light's direction is R d in camera 2), the same background
// kind and its own noise seed. The backgrounds are each camera's own flat scene, not one 3-D
// room: only the hand is a shared object.
#pragma once

#include "chromocap/profile.h"
#include "chromocap/stereo_rig.h"
#include "sim/frame_simulator.h"

namespace chromocap::sim {

struct StereoSimulatedFrame {
  SimulatedFrame first;   // camera 1 at frameIndex / fps; truth in camera 1's frame
  SimulatedFrame second;  // camera 2 at frameIndex / fps + offset; truth in camera 2's frame
  double offsetSeconds = 0.0;
};

// A sequence seen from camera 2, `offsetSeconds` later: the SequenceLike FrameSimulator takes.
template <typename SequenceLike>
class SecondCameraSequence {
 public:
  SecondCameraSequence(const SequenceLike& sequence, const StereoCamera& rig, double offsetSeconds)
      : sequence_(sequence), rig_(rig), offset_(offsetSeconds) {}
  HandPose at(double seconds) const { return poseInSecondCamera(rig_, sequence_.at(seconds + offset_)); }
  auto fps() const { return sequence_.fps(); }

 private:
  const SequenceLike& sequence_;
  StereoCamera rig_;
  double offset_;
};

// The second camera's simulation: `first` with camera 2's intrinsics, lights in its frame and
// another noise seed.
SimulationConfig secondCameraConfig(const SimulationConfig& first, const StereoCamera& rig);

class StereoFrameSimulator {
 public:
  // Offsets beyond +-0.1 s are clamped (validateStereoOffset names the value first).
  StereoFrameSimulator(const HandModel& model, const Garment& garment, const SimulationConfig& first,
                       const StereoCamera& rig, double offsetSeconds);

  template <typename SequenceLike>
  StereoSimulatedFrame render(const SequenceLike& sequence, int frameIndex) {
    StereoSimulatedFrame out;
    out.first = first_.render(sequence, frameIndex);
    out.second = second_.render(SecondCameraSequence<SequenceLike>(sequence, rig_, offset_), frameIndex);
    out.second.timeSeconds += offset_;
    out.offsetSeconds = offset_;
    return out;
  }

  const StereoCamera& rig() const { return rig_; }
  double offsetSeconds() const { return offset_; }

 private:
  FrameSimulator first_, second_;
  StereoCamera rig_;
  double offset_;
};

// "stereo offset: 45 ms is outside 0..30 ms (§6.1.2's unsynchronised webcams)" or ok.
inline constexpr double kMaxStereoOffsetMs = 30.0;
Status validateStereoOffset(double offsetMs);

}  // namespace chromocap::sim
