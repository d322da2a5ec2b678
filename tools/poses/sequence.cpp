#include "sequence.h"

#include "chromocap/hand_model.h"
#include "chromocap/pose_math.h"
#include "pose_library.h"
#include "sequence_keys.h"

#include <array>
#include <cmath>

namespace chromocap::poses {
namespace {

using detail::Random;
using detail::SequenceStyle;

const HandPose& libraryPose(std::string_view name) { return findPose(name)->pose; }

// The joint limits do not depend on the hand size; one model serves every sequence.
const HandModel& limitsModel() {
  static const HandModel model = HandModel::create();
  return model;
}

// "rigid": one hand shape, fast global motion with full roll and palm/back flips.
void rigid(int keys, Random&, std::vector<HandPose>& shapes, SequenceStyle& s) {
  s = {1.0, 140, 30, 20, 35, -60, 240, 50, -1, true};
  shapes.assign(static_cast<std::size_t>(keys), libraryPose("open"));
}

// "open-close": fist <-> open, each held for three knots, with slow drift.
void openClose(int keys, Random& r, std::vector<HandPose>& shapes, SequenceStyle& s) {
  const float facing = r.uniform() < 0.5 ? 0.0f : 180.0f;
  s = {0.35, 30, 10, 8, 8, facing - 30, facing + 30, 25, 25};
  for (int k = 0; k < keys; ++k) shapes.push_back(libraryPose((k / 3) % 2 ? "fist" : "open"));
}

// "jiggle": every finger DOF wanders at random in the lower part of its range around "open".
void jiggle(int keys, Random& r, std::vector<HandPose>& shapes, SequenceStyle& s) {
  const float facing = r.uniform() < 0.5 ? 0.0f : 180.0f;
  s = {0.4, 30, 10, 8, 8, facing - 30, facing + 30, 25, 25};
  const HandModel& model = limitsModel();
  for (int k = 0; k < keys; ++k) {
    HandPose q = libraryPose("open");
    for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
      const auto d = static_cast<std::size_t>(i);
      const float lo = model.lowerLimits()[d], hi = model.upperLimits()[d];
      q[i] = std::clamp(q[i] + r.uniform(0.3f * lo, 0.55f * hi), lo, hi);
    }
    shapes.push_back(q);
  }
}

// "alphabet": a..z in order (then again), each letter held for three knots, palm to camera.
void alphabet(int keys, Random&, std::vector<HandPose>& shapes, SequenceStyle& s) {
  s = {0.35, 15, 6, 5, 5, -25, 25, 20, 20};
  for (int k = 0; k < keys; ++k) {
    const char letter[2] = {static_cast<char>('a' + (k / 3) % 26), 0};
    shapes.push_back(libraryPose(letter));
  }
}

// "medley": random library shapes (some held, some jiggled) with moderate global motion,
// palm or back (by seed) toward the camera.
void medley(int keys, Random& r, std::vector<HandPose>& shapes, SequenceStyle& s) {
  const float facing = r.uniform() < 0.5 ? 0.0f : 180.0f;
  s = {0.6, 90, 30, 25, 30, facing - 45, facing + 45, 40, 60};
  const auto& lib = poseLibrary();
  const HandModel& model = limitsModel();
  HandPose current = libraryPose("open");
  for (int k = 0; k < keys; ++k) {
    const double u = r.uniform();
    if (u < 0.6) {
      current = lib[static_cast<std::size_t>(r.below(static_cast<int>(lib.size())))].pose;
    } else if (u < 0.8) {
      for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
        const auto d = static_cast<std::size_t>(i);
        current[i] = std::clamp(current[i] + r.uniform(-0.3f, 0.3f), model.lowerLimits()[d],
                                model.upperLimits()[d]);
      }
    }  // else: hold the previous shape for another knot
    shapes.push_back(current);
  }
}

using Generator = void (*)(int, Random&, std::vector<HandPose>&, SequenceStyle&);
struct Entry {
  const char* name;
  Generator generate;
};
constexpr std::array<Entry, 5> kSequences = {{{"rigid", rigid},
                                              {"open-close", openClose},
                                              {"jiggle", jiggle},
                                              {"alphabet", alphabet},
                                              {"medley", medley}}};

// Uniform cubic B-spline basis at fraction f of a knot interval.
std::array<float, 4> bsplineWeights(float f) {
  const float f2 = f * f, f3 = f2 * f;
  return {(1 - f) * (1 - f) * (1 - f) / 6.0f, (3 * f3 - 6 * f2 + 4) / 6.0f,
          (-3 * f3 + 3 * f2 + 3 * f + 1) / 6.0f, f3 / 6.0f};
}

}  // namespace

const std::vector<std::string>& Sequence::names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Entry& e : kSequences) n.emplace_back(e.name);
    return n;
  }();
  return names;
}

Result<Sequence> Sequence::make(std::string_view name, int frameCount, std::uint64_t seed,
                                float fps, const Workspace& workspace) {
  const Entry* entry = nullptr;
  for (const Entry& e : kSequences) {
    if (name == e.name) entry = &e;
  }
  if (entry == nullptr) {
    std::string valid;
    for (const std::string& n : names()) valid += (valid.empty() ? "" : ", ") + n;
    return Result<Sequence>::error("unknown sequence '" + std::string(name) +
                                   "' (valid: " + valid + ")");
  }
  if (frameCount < 1) return Result<Sequence>::error("sequence frame count must be >= 1");
  if (!(fps > 0.0f)) return Result<Sequence>::error("sequence fps must be > 0");

  Sequence s;
  s.name_ = entry->name;
  s.frameCount_ = frameCount;
  s.fps_ = fps;
  Random random(seed);
  std::vector<HandPose> shapes;
  SequenceStyle style;
  // Styles fix the knot interval; generate enough knots for the duration plus the spline's
  // support (four control points per segment).
  Random probe = random;  // the style probe must not advance the real generator
  entry->generate(0, probe, shapes, style);
  const int keys = static_cast<int>(s.durationSeconds() / style.keyInterval) + 4;
  shapes.clear();
  entry->generate(keys, random, shapes, style);
  s.keyInterval_ = style.keyInterval;
  detail::makeControls(shapes, style, workspace, random, s.controls_);
  return s;
}

Sequence Sequence::fromPoses(std::string name, const PoseFile& file, std::uint64_t seed,
                             const Workspace& workspace) {
  const int frames = static_cast<int>(file.poses.size());
  Sequence s = file.hasGlobal ? Sequence() : make("medley", frames, seed, file.fps, workspace).value();
  s.name_ = std::move(name);
  s.frameCount_ = frames;
  s.fps_ = file.fps;
  s.frames_ = file.poses;
  s.framesHaveGlobal_ = file.hasGlobal;
  return s;
}

HandPose Sequence::at(double timeSeconds) const {
  const double t = std::clamp(timeSeconds, 0.0, durationSeconds());
  if (!frames_.empty()) {
    const double u = std::min(t * fps_, static_cast<double>(frames_.size() - 1));
    const auto i = static_cast<std::size_t>(u);
    const std::size_t j = std::min(i + 1, frames_.size() - 1);
    const HandPose fingers = interpolatePoses(frames_[i], frames_[j], static_cast<float>(u - static_cast<double>(i)));
    if (framesHaveGlobal_) return fingers;
    HandPose q = splineAt(t);
    q.tail<kDofCount - dof::kFirstFinger>() = fingers.tail<kDofCount - dof::kFirstFinger>();
    return q;
  }
  return splineAt(t);
}

HandPose Sequence::splineAt(double t) const {
  const double u = t / keyInterval_;
  const auto last = static_cast<double>(controls_.size() - 4);
  const double segment = std::min(std::floor(u), last);
  const auto first = static_cast<std::size_t>(segment);
  const std::array<float, 4> w = bsplineWeights(static_cast<float>(u - segment));
  HandPose q = blendPoses(std::span<const HandPose>(controls_.data() + first, 4), w);
  // The spline carries the hand centre; the pose wants the wrist.
  q.segment<3>(dof::kTx) -= poseRotation(q) * detail::handCentre();
  return q;
}

}  // namespace chromocap::poses
