#include "pipeline_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace chromocap::firmware {

void SampleWindow::add(std::uint64_t ns) {
  samples_[next_] = ns;
  next_ = (next_ + 1) % kCapacity;
  count_ = std::min(count_ + 1, kCapacity);
}

std::uint64_t SampleWindow::percentile(double p) const {
  if (count_ == 0) return 0;
  std::copy_n(samples_.begin(), count_, scratch_.begin());
  const double clamped = std::clamp(p, 0.0, 1.0);
  // Nearest rank: the smallest sample with at least p of the samples at or below it.
  std::size_t rank = static_cast<std::size_t>(std::ceil(clamped * static_cast<double>(count_)));
  rank = std::clamp<std::size_t>(rank, 1, count_) - 1;
  std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(rank),
                   scratch_.begin() + static_cast<std::ptrdiff_t>(count_));
  return scratch_[rank];
}

std::string PipelineSnapshot::describe() const {
  auto ms = [](std::uint64_t ns) { return static_cast<double>(ns) * 1e-6; };
  char line[400];
  std::snprintf(line, sizeof line,
                "%.1f fps, %llu dropped (%llu total, %llu skipped by the source), latency p50 %.2f ms "
                "p99 %.2f ms max %.2f ms, stages",
                fps, static_cast<unsigned long long>(droppedInWindow),
                static_cast<unsigned long long>(total.dropped),
                static_cast<unsigned long long>(total.sourceGaps), ms(latencyP50), ms(latencyP99),
                ms(latencyMax));
  std::string out = line;
  for (const StageTimeField& f : kStageTimeFields) {  // every stage of Tracker::track(), in order
    std::snprintf(line, sizeof line, " %s %.2f", f.name, ms(medianStages.*f.field));
    out += line;
  }
  std::snprintf(line, sizeof line, " ms, %llu frames tracked", static_cast<unsigned long long>(total.tracked));
  out += line;
  if (total.lostSecond > 0 || total.lost > 0) {
    out += ", " + std::to_string(total.lost) + " without the garment";
    if (total.lostSecond > 0) out += " (hand 0), " + std::to_string(total.lostSecond) + " without hand 1";
  }
  if (total.cameras == 2) {  // --stats per camera
    for (int c = 0; c < 2; ++c) {
      const CameraCounters& k = total.camera[static_cast<std::size_t>(c)];
      std::snprintf(line, sizeof line, "; camera %d: %llu captured, %llu dropped, %llu skipped by the source, %llu unpaired",
                    c + 1, static_cast<unsigned long long>(k.captured), static_cast<unsigned long long>(k.dropped),
                    static_cast<unsigned long long>(k.sourceGaps), static_cast<unsigned long long>(k.unpaired));
      out += line;
    }
    std::snprintf(line, sizeof line, "; pair offset p50 %.2f ms", ms(pairOffsetP50));
    out += line;
  }
  if (total.sinkDropped > 0)
    out += ", " + std::to_string(total.sinkDropped) + " poses dropped by a sink (its reader is not reading)";
  if (total.refused > 0)
    out += ", " + std::to_string(total.refused) + " refused (the database changed on disk)";
  return out;
}

}  // namespace chromocap::firmware
