// §4.3 IK per frame: correspondences between a rendered prediction and an observed patch-id
// map (in the hand's region of interest, and the whole frame), Gauss-Newton with prior and
// temporal terms (5 iterations), and both together; plus the
// predicted render the tracker needs first (pose the mesh, rasterize ids, triangles, depth).
//
// usage: ik_bench [Google Benchmark flags], e.g. --benchmark_repetitions=5
#include "chromocap/hand_model.h"
#include "chromocap/ik_correspondences.h"
#include "chromocap/ik_kinematics.h"
#include "chromocap/ik_solver.h"
#include "chromocap/pose_math.h"
#include "chromocap/rasterizer.h"

#include <benchmark/benchmark.h>

#include <numbers>

namespace chromocap::bench {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

struct Maps {
  explicit Maps(const CameraIntrinsics& c)
      : ids(c.width, c.height), triangles(c.width, c.height), depth(c.width, c.height) {}
  Image<std::uint8_t> ids;
  Image<std::int32_t> triangles;
  Image<float> depth;
  PosedMesh posed;
  RenderTargets targets() { return {ids.view(), triangles.view(), depth.view()}; }
  PredictedRender predicted() const { return {&posed, ids.view(), triangles.view(), depth.view()}; }
};

// A palm-side hand 500 mm away, fingers half curled; the prediction 10 degrees, 15 mm and
// 8 degrees per finger angle off.
struct Scene {
  HandModel model = HandModel::create();
  CameraIntrinsics camera;
  Rasterizer rasterizer{camera.width, camera.height};
  Maps observed{camera}, predicted{camera};
  HandPose truth = HandModel::neutralPose(), prior;

  Scene() {
    camera.distortion = {-0.28, 0.09, 0.0012, -0.0009, -0.012};
    truth[dof::kTy] = 60.0f;
    truth[dof::kTz] = 500.0f;
    for (int i = dof::kFirstFinger; i < kDofCount; ++i) {
      const auto k = static_cast<std::size_t>(i);
      truth[i] = 0.35f * model.lowerLimits()[k] + 0.65f * model.upperLimits()[k] * 0.5f;
    }
    truth = model.clampToLimits(truth);
    prior = truth;
    setPoseRotation(prior, Eigen::Quaternionf(Eigen::AngleAxisf(10.0f * kDeg, Vec3f(1, 1, 0).normalized())) *
                               poseRotation(truth));
    prior[dof::kTx] += 15.0f;
    for (int i = dof::kFirstFinger; i < kDofCount; ++i) prior[i] += (i % 2 ? 8.0f : -8.0f) * kDeg;
    prior = model.clampToLimits(prior);
    render(observed, truth);
    render(predicted, prior);
    region = boundingBox();
  }
  // The tracker's region of interest: both maps' glove pixels and an 8-pixel margin.
  ImageRegion boundingBox() const {
    ImageRegion r{camera.width, camera.height, 0, 0};
    for (const Maps* m : {&observed, &predicted})
      for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
          if (m->ids.at(x, y) != kBackground)
            r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x + 1), std::max(r.y1, y + 1)};
    return ImageRegion{r.x0 - 8, r.y0 - 8, r.x1 + 8, r.y1 + 8}.clippedTo(camera.width, camera.height);
  }
  ImageRegion region;
  void render(Maps& m, const HandPose& q) {
    model.pose(q, m.posed);
    rasterizer.render(model.mesh(), m.posed, camera, m.targets());
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void predictedRender(benchmark::State& state) {
  Scene& s = scene();
  Maps maps(s.camera);
  for (auto _ : state) {
    s.render(maps, s.prior);
    benchmark::DoNotOptimize(maps.ids.data());
  }
}

void correspondences(benchmark::State& state) {
  Scene& s = scene();
  Result<CorrespondenceBuilder> b = CorrespondenceBuilder::create(s.model.mesh(), s.camera);
  const ImageRegion all = ImageRegion::whole(s.camera.width, s.camera.height);
  const ImageRegion region = state.range(0) ? s.region : all;
  IkConstraintSet set;
  for (auto _ : state) {
    b->build(s.predicted.predicted(), s.observed.ids.view(), region, set);
    benchmark::DoNotOptimize(set);
  }
  state.counters["constraints"] = set.count;
  state.counters["region_px"] = region.width() * region.height();
}

// 20 constraints: one vertex per patch-sized spread over the bones, observed at the truth.
void solve20(benchmark::State& state) {
  Scene& s = scene();
  Result<IkSolver> solver = IkSolver::create(s.model, s.camera, defaultIkCovariances());
  IkKinematics k(s.model);
  k.setPose(s.truth);
  std::array<IkConstraint, kPatchCount> cs{};
  const int stride = k.vertexCount() / kPatchCount;
  for (int i = 0; i < kPatchCount; ++i) {
    IkConstraint& c = cs[static_cast<std::size_t>(i)];
    c.vertex = i * stride + stride / 2;
    c.observed = s.camera.project(k.vertex(c.vertex)).cast<float>();
  }
  IkProblem p;
  p.prior = s.prior;
  p.previous = s.truth;
  p.constraints = cs;
  double rms = 0.0;
  for (auto _ : state) {
    const IkResult r = solver->solve(p);
    rms = r.finalRmsPx;
    benchmark::DoNotOptimize(r);
  }
  state.counters["final_rms_px"] = rms;
}

void correspondencesAndSolve(benchmark::State& state) {
  Scene& s = scene();
  Result<CorrespondenceBuilder> b = CorrespondenceBuilder::create(s.model.mesh(), s.camera);
  Result<IkSolver> solver = IkSolver::create(s.model, s.camera, defaultIkCovariances());
  IkConstraintSet set;
  IkProblem p;
  p.prior = s.prior;
  p.previous = s.truth;
  for (auto _ : state) {
    b->build(s.predicted.predicted(), s.observed.ids.view(), s.region, set);
    p.constraints = set.view();
    const IkResult r = solver->solve(p);
    benchmark::DoNotOptimize(r);
  }
  state.counters["constraints"] = set.count;
}

BENCHMARK(predictedRender)->Unit(benchmark::kMicrosecond);
// Argument: 0 the whole 640x480 frame, 1 the hand's region of interest.
BENCHMARK(correspondences)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(solve20)->Unit(benchmark::kMicrosecond);
BENCHMARK(correspondencesAndSolve)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace chromocap::bench

BENCHMARK_MAIN();
