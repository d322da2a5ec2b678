// Upper-body test motions for the shirt (ch. 6, §6.3): keyframed natural movements in the
// stage frame (body_rig.h), 30 fps, smoothly interpolated (eased angles, slerped rotation).
//   "reach"          arms raised forward and sideways, a torso twist and bend, and each forearm
//                    brought across the chest (occlusion: the arm in front of the torso)
//   "jumping-jacks"  both arms swung from the hips to above the head and back, 1.1 cycles a
//                    second, with the body bobbing (fast motion, §6.3 Figure 6-14)
//   "medley"         the two in turn, with the subject stepping and turning (the default)
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/status.h"

#include <string>
#include <string_view>
#include <vector>

namespace chromocap::sim {

class BodySequence {
 public:
  // frames <= 0: the motion's natural length. Seed varies the subject's position and timing.
  static Result<BodySequence> make(std::string_view name, int frames = 0, std::uint64_t seed = 1);
  static const std::vector<std::string>& names();

  BodyPose at(double seconds) const;
  double fps() const { return 30.0; }
  int frameCount() const { return frames_; }
  const std::string& name() const { return name_; }

 private:
  struct Key {
    double time;
    BodyPose pose;
  };
  std::string name_;
  int frames_ = 0;
  std::vector<Key> keys_;
};

}  // namespace chromocap::sim
