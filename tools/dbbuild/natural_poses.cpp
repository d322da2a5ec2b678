#include "natural_poses.h"

#include "pose_library.h"
#include "prng.h"
#include "chromocap/pose_math.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

namespace chromocap::dbbuild {

namespace {

// Vertices used for the RMS distance: every k-th mesh vertex, about 240 in all, which is
// within 1% of the full-mesh distance and 20x cheaper.
constexpr std::size_t kVertexSamples = 240;

}  // namespace

std::vector<float> vertexSignature(const HandModel& model, const HandPose& pose,
                                   bool withRotation, PosedMesh& scratch) {
  HandPose q = pose;
  q.head<3>().setZero();
  if (!withRotation) q.segment<3>(3).setZero();
  model.pose(q, scratch);
  const std::size_t step = std::max<std::size_t>(1, scratch.vertices.size() / kVertexSamples);
  std::vector<float> out;
  out.reserve(3 * (scratch.vertices.size() / step + 1));
  for (std::size_t i = 0; i < scratch.vertices.size(); i += step)
    for (int c = 0; c < 3; ++c) out.push_back(scratch.vertices[i][c]);
  return out;
}

namespace {

float squaredDistance(const std::vector<float>& a, const std::vector<float>& b) {
  float sum = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return sum;
}

}  // namespace

std::vector<HandPose> naturalPoseCollection(const HandModel& model, std::size_t count,
                                            std::uint64_t seed) {
  const auto& library = poses::poseLibrary();
  std::vector<HandPose> out;
  out.reserve(std::max(count, library.size()));
  for (const auto& named : library) out.push_back(model.clampToLimits(named.pose));
  // SplitMix64 with 24-bit float draws (prng.h): the standard distributions differ between
  // libraries, and the database promises the same file from the same seed.
  prng::SplitMix64 rng(seed);
  while (out.size() < count) {
    const auto& a = library[rng.below(library.size())].pose;
    HandPose q;
    if (rng.uniform24() < 0.5f) {  // a transition between two gestures
      const auto& b = library[rng.below(library.size())].pose;
      q = interpolatePoses(a, b, rng.uniform24());
    } else {  // jiggling around a gesture
      q = a;
      const float sigma = 0.05f + 0.2f * rng.uniform24();
      for (int i = dof::kFirstFinger; i < kDofCount; ++i) q[i] += sigma * rng.gaussian24();
    }
    q.head<6>().setZero();
    out.push_back(model.clampToLimits(q));
  }
  return out;
}

std::size_t libraryPoseCount() { return poses::poseLibrary().size(); }

float rmsVertexDistance(const HandModel& model, const HandPose& a, const HandPose& b) {
  PosedMesh scratch;
  const auto sa = vertexSignature(model, a, false, scratch);
  const auto sb = vertexSignature(model, b, false, scratch);
  return std::sqrt(squaredDistance(sa, sb) / static_cast<float>(sa.size() / 3));
}

std::vector<std::size_t> lowDispersionSample(const HandModel& model,
                                             const std::vector<HandPose>& candidates,
                                             std::size_t count, std::size_t seeded, int threads,
                                             const Progress& progress) {
  count = std::min(count, candidates.size());
  std::vector<std::vector<float>> signatures(candidates.size());
  {
    PosedMesh scratch;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      signatures[i] = vertexSignature(model, candidates[i], false, scratch);
  }
  std::vector<float> nearest(candidates.size(), std::numeric_limits<float>::infinity());
  std::vector<std::size_t> chosen;
  chosen.reserve(count);
  std::size_t next = 0;
  const std::size_t n = candidates.size();
  const std::size_t workers = static_cast<std::size_t>(std::max(1, threads));
  while (chosen.size() < count) {
    if (chosen.size() < std::min(seeded, n)) next = chosen.size();
    chosen.push_back(next);
    const std::vector<float>& s = signatures[next];
    // Update every candidate's distance to the chosen set, in parallel slices; then pick the
    // farthest (lowest index on ties, so the result does not depend on the thread count).
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w) {
      pool.emplace_back([&, w] {
        for (std::size_t i = w * n / workers; i < (w + 1) * n / workers; ++i)
          nearest[i] = std::min(nearest[i], squaredDistance(signatures[i], s));
      });
    }
    for (auto& t : pool) t.join();
    next = static_cast<std::size_t>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    if (progress && (chosen.size() % 64 == 0 || chosen.size() == count))
      progress("sampling poses", chosen.size(), count);
  }
  return chosen;
}

}  // namespace chromocap::dbbuild
