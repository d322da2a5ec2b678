#include "coverage.h"

#include "entry_renderer.h"
#include "natural_poses.h"
#include "orientation_sampler.h"

#include "chromocap/distance_field.h"
#include "chromocap/pose_math.h"
#include "chromocap/tiny_distance.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

namespace chromocap::eval {

namespace {

float rms(const std::vector<float>& a, const std::vector<float>& b) {
  float sum = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<float>(a.size() / 3));
}

template <typename Work>
void parallelFor(std::size_t n, int threads, Work work) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < n; i = next++) work(i);
    });
  for (auto& thread : pool) thread.join();
}

}  // namespace

std::vector<CoveragePoint> databaseCoverage(
    const HandModel& model, const Garment& garment, const DatabaseView& database,
    const CoverageOptions& options,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  const int threads = options.threads > 0 ? options.threads
                                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::size_t n = std::min(database.size(), options.sizes.empty() ? 0 : options.sizes.back());
  // Vertex signatures (with rotation) of every entry, once.
  std::vector<std::vector<float>> entrySignature(n);
  parallelFor(n, threads, [&](std::size_t i) {
    PosedMesh scratch;
    entrySignature[i] = dbbuild::vertexSignature(model, database.pose(i), true, scratch);
  });

  // Queries: natural poses beyond the library's own, at orientations of the same envelope.
  const std::vector<HandPose> collection = dbbuild::naturalPoseCollection(
      model, dbbuild::libraryPoseCount() + static_cast<std::size_t>(options.queries), options.seed);
  const dbbuild::OrientationEnvelope envelope;
  std::vector<CoveragePoint> points(options.sizes.size());
  for (std::size_t s = 0; s < points.size(); ++s) points[s].size = options.sizes[s];
  dbbuild::EntryRenderer renderer(model, garment, database.metadata().renderCamera,
                                  database.metadata().referenceDepthMm);
  std::vector<float> imageDistance(n), poseDistance(n);
  int rendered = 0;
  for (int q = 0; q < options.queries; ++q) {
    HandPose pose = collection[dbbuild::libraryPoseCount() + static_cast<std::size_t>(q)];
    setPoseRotation(pose, dbbuild::sampleOrientation(envelope, 0x9E3779B9ull * (options.seed + 1) + static_cast<std::uint64_t>(q)));
    Result<DatabaseEntry> query = renderer.render(pose);
    if (!query) continue;
    ++rendered;
    PosedMesh scratch;
    const std::vector<float> querySignature = dbbuild::vertexSignature(model, pose, true, scratch);
    TinyDistanceField queryField;
    computeDistanceField(query->tiny, queryField);
    parallelFor(n, threads, [&](std::size_t i) {
      thread_local TinyImage entry;
      thread_local TinyDistanceField entryField;
      database.tinyImage(i, entry);
      computeDistanceField(entry, entryField);
      imageDistance[i] = tinyDistanceToPixels(tinyDistance(query->tiny, queryField, entry, entryField));
      poseDistance[i] = rms(querySignature, entrySignature[i]);
    });
    // Running nearest neighbours over growing prefixes.
    float bestPose = std::numeric_limits<float>::infinity(), bestImage = bestPose, imageNnPose = 0;
    std::size_t s = 0;
    for (std::size_t i = 0; i < n && s < points.size(); ++i) {
      bestPose = std::min(bestPose, poseDistance[i]);
      if (imageDistance[i] < bestImage) {
        bestImage = imageDistance[i];
        imageNnPose = poseDistance[i];
      }
      while (s < points.size() && i + 1 == points[s].size) {
        points[s].poseNnMm += bestPose;
        points[s].imageNnMm += imageNnPose;
        points[s].imageNnPx += bestImage;
        ++s;
      }
    }
    if (progress) progress(static_cast<std::size_t>(q + 1), static_cast<std::size_t>(options.queries));
  }
  for (CoveragePoint& p : points) {
    p.poseNnMm /= std::max(1, rendered);
    p.imageNnMm /= std::max(1, rendered);
    p.imageNnPx /= std::max(1, rendered);
  }
  return points;
}

}  // namespace chromocap::eval
