#include "body_evaluation.h"

#include "colour_calibration.h"
#include "overlay.h"
#include "sim/body_sequences.h"

#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <memory>

namespace chromocap::bodyeval {
namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), p * static_cast<double>(v.size())));
  return v[i];
}

// CPU time of this thread: the cost of a frame on one core, whatever else the machine runs.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double jointError2(const BodyJoints3& a, const BodyJoints3& b) {
  double s = 0;
  for (int j = 0; j < kBodyJointCount; ++j)
    s += (a[static_cast<std::size_t>(j)] - b[static_cast<std::size_t>(j)]).cast<double>().squaredNorm();
  return s / kBodyJointCount;
}

}  // namespace

std::vector<NamedConfig> priorComparison() {
  BodyTrackerConfig ours, neither;
  neither.posePrior = false;
  neither.whiteBalance = false;
  return {{"prior+wb", ours}, {"no prior, no wb", neither}};
}

Result<std::vector<SequenceScore>> evaluate(const BodyModel& model, const Garment& garment,
                                            const ColourModel& colours, const DatabaseView& database,
                                            const std::vector<NamedConfig>& configs,
                                            const EvaluationOptions& options, const FrameCallback& onFrame) {
  sim::BodySimulationConfig simConfig;
  simConfig.lamp = options.lamp;
  simConfig.view1DelaySeconds = options.view1DelaySeconds;
  simConfig.seed = options.seed;
  std::vector<std::unique_ptr<BodyTracker>> trackers;
  for (const NamedConfig& c : configs) {
    BodyTrackerConfig config = c.config;
    // The frame pairing knows the offset; it enters the IK as a lead in frame periods.
    if (options.modelDelay) config.view1Lead = static_cast<float>(options.view1DelaySeconds * 30.0);
    Result<std::unique_ptr<BodyTracker>> t =
        BodyTracker::create(model, garment, colours, Mat3f::Identity(), database, simConfig.rig, config);
    if (!t) return Status::error("tracker '" + c.name + "': " + t.message());
    trackers.push_back(std::move(*t));
  }
  std::vector<SequenceScore> scores;
  for (const std::string& name : options.sequences) {
    Result<sim::BodySequence> seq = sim::BodySequence::make(name, options.frames, options.seed);
    if (!seq) return seq.status();
    sim::BodySimulator simulator(model, garment, simConfig);
    std::vector<double> sum2(configs.size(), 0.0), prior2(configs.size(), 0.0);
    std::vector<std::vector<double>> times(configs.size());
    SequenceScore score{name, {}};
    for (const NamedConfig& c : configs) score.configs.push_back({c.name});
    for (auto& t : trackers) t->reset();
    for (int i = 0; i < seq->frameCount(); ++i) {
      const sim::BodyFrame frame = simulator.render(*seq, i);
      const std::array<RgbImageView, kBodyViews> views{frame.images[0].view(), frame.images[1].view()};
      for (std::size_t c = 0; c < configs.size(); ++c) {
        const double start = threadCpuMs();
        FrameRecord rec;
        rec.result = trackers[c]->track(views);
        rec.trackMs = threadCpuMs() - start;
        rec.frame = i;
        rec.seconds = frame.timeSeconds;
        rec.found = rec.result.found;
        ConfigScore& s = score.configs[c];
        ++s.frames;
        times[c].push_back(rec.trackMs);
        if (rec.found) {
          const double e2 = jointError2(rec.result.joints3, frame.joints3);
          rec.errorMm = std::sqrt(e2);
          sum2[c] += e2;
          BodyJoints3 priorJoints;
          model.forwardKinematics(rec.result.prior, priorJoints);
          const double p2 = jointError2(priorJoints, frame.joints3);
          rec.priorErrorMm = std::sqrt(p2);
          prior2[c] += p2;
          ++s.found;
        }
        if (onFrame) onFrame(name, configs[c].name, frame, rec);
      }
    }
    for (std::size_t c = 0; c < configs.size(); ++c) {
      ConfigScore& s = score.configs[c];
      s.rmsJointMm = s.found > 0 ? std::sqrt(sum2[c] / s.found) : 0.0;
      s.rmsPriorMm = s.found > 0 ? std::sqrt(prior2[c] / s.found) : 0.0;
      s.medianMs = percentile(times[c], 0.5);
      s.p90Ms = percentile(times[c], 0.9);
    }
    scores.push_back(std::move(score));
  }
  return scores;
}

double overallRms(const std::vector<SequenceScore>& scores, std::size_t config) {
  double sum2 = 0;
  int n = 0;
  for (const SequenceScore& s : scores) {
    const ConfigScore& c = s.configs[config];
    sum2 += c.rmsJointMm * c.rmsJointMm * c.found;
    n += c.found;
  }
  return n > 0 ? std::sqrt(sum2 / n) : 0.0;
}

std::string jointsJsonLine(int frame, double seconds, const BodyTrackResult& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "{\"frame\": %d, \"time\": %.4f, \"found\": %s, \"joints\": {", frame, seconds,
                r.found ? "true" : "false");
  std::string out = buf;
  for (int j = 0; j < kBodyJointCount; ++j) {
    const Vec3f p = r.found ? r.joints3[static_cast<std::size_t>(j)] : Vec3f::Zero();
    std::snprintf(buf, sizeof buf, "%s\"%s\": [%.1f, %.1f, %.1f]", j ? ", " : "", kBodyJointNames[static_cast<std::size_t>(j)],
                  p.x(), p.y(), p.z());
    out += buf;
  }
  out += "}, \"views\": [";
  for (int v = 0; v < kBodyViews; ++v) {
    const BodyViewResult& view = r.views[static_cast<std::size_t>(v)];
    out += v ? ", [" : "[";
    for (int j = 0; j < kBodyJointCount; ++j) {
      const Vec2f p = r.found ? view.joints2[static_cast<std::size_t>(j)] : Vec2f::Zero();
      std::snprintf(buf, sizeof buf, "%s[%.1f, %.1f]", j ? ", " : "", p.x(), p.y());
      out += buf;
    }
    out += "]";
  }
  return out + "]}";
}

RgbImage sideBySide(const sim::BodyFrame& frame, const BodyTrackResult& r) {
  const int w = frame.images[0].width(), h = frame.images[0].height();
  RgbImage out(2 * w, h);
  for (int v = 0; v < kBodyViews; ++v) {
    RgbImage view = frame.images[static_cast<std::size_t>(v)];
    const auto draw = [&](const BodyJoints2& j, eval::Rgb colour) {
      for (int k = 1; k < kBodyJointCount; ++k)
        eval::drawLine(view, j[static_cast<std::size_t>(kBodyJointParent[static_cast<std::size_t>(k)])],
                       j[static_cast<std::size_t>(k)], colour, 3.0f);
      for (const Vec2f& p : j) eval::drawDisc(view, p, 4.0f, colour);
    };
    draw(frame.views[static_cast<std::size_t>(v)].joints2, {255, 255, 255});
    if (r.found) draw(r.views[static_cast<std::size_t>(v)].joints2, {40, 255, 40});
    for (int y = 0; y < h; ++y)
      std::copy(view.pixel(0, y), view.pixel(0, y) + 3 * w, out.pixel(v * w, y));
  }
  return out;
}

}  // namespace chromocap::bodyeval
