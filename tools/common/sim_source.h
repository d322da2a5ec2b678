// The built-in synthetic glove sequence as a frame source: what the appliance tracks when no
// camera is attached, and what `chromocap track sim:<sequence>` reads. Keeps each frame's
// ground truth for evaluation.
#pragma once

#include "chromocap/io.h"
#include "sequence.h"
#include "sim/frame_simulator.h"

#include <memory>
#include <string>

namespace chromocap::eval {

class SimulatedFrameSource final : public FrameSource {
 public:
  // Frames 0..frameCount-1 of `sequence`; with `loop`, starts over at the end.
  SimulatedFrameSource(const HandModel& model, const Garment& garment,
                       sim::SimulationConfig config, poses::Sequence sequence, bool loop = false);

  int next(Frame& out, int timeoutMs) override;
  std::string name() const override { return "sim:" + sequence_.name(); }
  std::string lastError() const override { return lastError_; }

  const sim::SimulatedFrame& current() const { return current_; }  // the frame next() returned
  int frameCount() const { return sequence_.frameCount(); }

 private:
  sim::FrameSimulator simulator_;
  poses::Sequence sequence_;
  bool loop_;
  int index_ = 0;
  std::uint64_t emitted_ = 0;
  sim::SimulatedFrame current_;
  std::string lastError_;
};

}  // namespace chromocap::eval
