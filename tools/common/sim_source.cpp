#include "sim_source.h"

namespace chromocap::eval {

SimulatedFrameSource::SimulatedFrameSource(const HandModel& model, const Garment& garment,
                                           sim::SimulationConfig config,
                                           poses::Sequence sequence, bool loop)
    : simulator_(model, garment, std::move(config)), sequence_(std::move(sequence)), loop_(loop) {}

int SimulatedFrameSource::next(Frame& out, int /*timeoutMs*/) {
  if (index_ >= sequence_.frameCount()) {
    if (!loop_) {
      lastError_ = name() + ": end of sequence";
      return kErrEndOfStream;
    }
    index_ = 0;
  }
  current_ = simulator_.render(sequence_, index_);
  out.image = current_.image.view();
  out.sequence = emitted_++;
  // Time runs on across loops: frame n of the stream was captured at n / fps.
  out.timestampNs = static_cast<std::uint64_t>(static_cast<double>(out.sequence) * 1e9 /
                                               static_cast<double>(sequence_.fps()));
  ++index_;
  return 0;
}

}  // namespace chromocap::eval
