#include "patch_study.h"

#include "entry_renderer.h"
#include "natural_poses.h"

#include "chromocap/distance_field.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/patch_layout.h"
#include "chromocap/pose_math.h"
#include "chromocap/rasterizer.h"
#include "chromocap/tiny_distance.h"
#include "chromocap/tiny_normalise.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace chromocap::garment {
namespace {

// One rendered view: its patch ids in the full frame (kept only inside the crop), its crop.
struct View {
  HandPose pose;
  std::vector<float> signature;
  Crop crop;
  Image<std::uint8_t> patchIds;
};

Result<std::vector<View>> renderViews(const HandModel& model, int count, std::uint64_t seed,
                                      const dbbuild::OrientationEnvelope& envelope,
                                      const StudyProgress& progress, const char* stage) {
  const CameraIntrinsics camera;
  dbbuild::EntryRenderer renderer(model, defaultGlove(), camera, 700.0f);
  const std::vector<HandPose> poses = dbbuild::naturalPoseCollection(model, static_cast<std::size_t>(count), seed);
  std::vector<View> views;
  PosedMesh scratch;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    HandPose q = poses[i];
    setPoseRotation(q, dbbuild::sampleOrientation(envelope, seed * 1000003u + i));
    Result<DatabaseEntry> e = renderer.render(q);
    if (!e) continue;
    View v;
    v.pose = e->pose;
    if (!meanShiftCrop(renderer.colourIds().view(), MeanShiftParams{}, v.crop)) continue;
    // Keep only the crop's square (plus a margin): the frame outside it never reaches the
    // tiny image, and 3000 full frames would not fit in memory.
    const Image<std::uint8_t>& ids = renderer.patchIds();
    const ImageRegion region =
        ImageRegion{static_cast<int>(std::floor(v.crop.centreX - v.crop.halfSize)) - 2,
                    static_cast<int>(std::floor(v.crop.centreY - v.crop.halfSize)) - 2,
                    static_cast<int>(std::ceil(v.crop.centreX + v.crop.halfSize)) + 3,
                    static_cast<int>(std::ceil(v.crop.centreY + v.crop.halfSize)) + 3}
            .clippedTo(ids.width(), ids.height());
    if (region.empty()) continue;
    v.patchIds = Image<std::uint8_t>(region.width(), region.height());
    for (int y = 0; y < region.height(); ++y)
      std::memcpy(&v.patchIds.at(0, y), &ids.at(region.x0, region.y0 + y), static_cast<std::size_t>(region.width()));
    v.crop.centreX -= static_cast<float>(region.x0);
    v.crop.centreY -= static_cast<float>(region.y0);
    v.signature = dbbuild::vertexSignature(model, v.pose, /*withRotation=*/true, scratch);
    views.push_back(std::move(v));
    if (progress && (i + 1) % 200 == 0) progress(stage, static_cast<int>(i + 1), count);
  }
  if (views.empty()) return Result<std::vector<View>>::error("no view could be rendered");
  return views;
}

void tinyOf(const View& v, const std::array<std::uint8_t, kPatchCount + 1>& table, TinyImage& out) {
  Image<std::uint8_t> scratch(v.patchIds.width(), v.patchIds.height());
  std::memcpy(scratch.data(), v.patchIds.data(), static_cast<std::size_t>(v.patchIds.width()) * v.patchIds.height());
  remapIds(scratch.view(), table);
  normaliseToTiny(scratch.view(), v.crop, out);
}

double rms(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += double(a[i] - b[i]) * double(a[i] - b[i]);
  return std::sqrt(s / (static_cast<double>(a.size()) / 3.0));
}

}  // namespace

std::vector<int> studyPatchCounts() { return {1, 2, 3, 5, 7, 9, 20}; }

Result<std::array<std::uint8_t, kPatchCount>> mergedPatchColours(int n, const Garment& glove) {
  std::array<std::uint8_t, kPatchCount> out{};
  for (int p = 1; p <= kPatchCount; ++p) {
    const int finger = p <= 10 ? (p - 1) / 2 : -1;
    const bool back = patch::isBackOfHand(p);
    const bool distal = p == patch::kBackRadialDistal || p == patch::kBackUlnarDistal ||
                        p == patch::kPalmRadialDistal || p == patch::kPalmUlnarDistal;
    int group = 0;
    switch (n) {
      case 1: group = 1; break;
      case 2: group = finger >= 0 ? 1 : 2; break;
      case 3: group = finger >= 0 ? 1 : back ? 2 : 3; break;
      case 5: group = finger == 0 ? 1 : finger == 1 || finger == 2 ? 2 : finger >= 3 ? 3 : back ? 4 : 5; break;
      case 7: group = finger >= 0 ? finger + 1 : back ? 6 : 7; break;
      case 9: group = finger >= 0 ? finger + 1 : back ? (distal ? 6 : 7) : (distal ? 8 : 9); break;
      case kPatchCount: group = glove.patchColour[static_cast<std::size_t>(p - 1)]; break;
      default:
        return Result<std::array<std::uint8_t, kPatchCount>>::error(
            "no merged glove of " + std::to_string(n) + " patches (1, 2, 3, 5, 7, 9 or 20)");
    }
    out[static_cast<std::size_t>(p - 1)] = static_cast<std::uint8_t>(group);
  }
  return out;
}

Result<std::vector<PatchStudyPoint>> runPatchStudy(const HandModel& model, const Garment& glove,
                                                   const PatchStudyOptions& o,
                                                   const StudyProgress& progress) {
  using R = Result<std::vector<PatchStudyPoint>>;
  if (o.databaseSize < 1 || o.queries < 1) return R::error("the study needs a database and queries");
  if (Status s = o.orientations.validate(); !s) return s;
  for (int n : o.patchCounts)
    if (!mergedPatchColours(n, glove)) return mergedPatchColours(n, glove).status();
  Result<std::vector<View>> database = renderViews(model, o.databaseSize, o.seed, o.orientations, progress, "database");
  if (!database) return database.status();
  Result<std::vector<View>> queries = renderViews(model, o.queries, o.seed + 7777, o.orientations, progress, "queries");
  if (!queries) return queries.status();

  std::vector<PatchStudyPoint> points;
  auto fields = std::make_unique<TinyDistanceField>();
  std::vector<TinyImage> dbTiny(database->size());
  std::vector<TinyDistanceField> dbFields(database->size());
  for (int n : o.patchCounts) {
    const auto colours = *mergedPatchColours(n, glove);
    std::array<std::uint8_t, kPatchCount + 1> table{};
    for (int p = 1; p <= kPatchCount; ++p) table[static_cast<std::size_t>(p)] = colours[static_cast<std::size_t>(p - 1)];
    for (std::size_t i = 0; i < database->size(); ++i) {
      tinyOf((*database)[i], table, dbTiny[i]);
      computeDistanceField(dbTiny[i], dbFields[i]);
    }
    std::vector<double> errors;
    for (const View& q : *queries) {
      TinyImage tiny;
      tinyOf(q, table, tiny);
      computeDistanceField(tiny, *fields);
      std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
      std::size_t bestIndex = 0;
      for (std::size_t i = 0; i < dbTiny.size(); ++i) {
        const std::uint32_t d = tinyDistance(tiny, *fields, dbTiny[i], dbFields[i]);
        if (d < best) {
          best = d;
          bestIndex = i;
        }
      }
      errors.push_back(rms(q.signature, (*database)[bestIndex].signature));
    }
    PatchStudyPoint point;
    point.patches = n;
    point.colours = *std::max_element(colours.begin(), colours.end());
    double sum = 0;
    for (double e : errors) sum += e;
    point.meanErrorMm = sum / static_cast<double>(errors.size());
    std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2), errors.end());
    point.medianErrorMm = errors[errors.size() / 2];
    points.push_back(point);
    if (progress) progress("gloves", static_cast<int>(points.size()), static_cast<int>(o.patchCounts.size()));
  }
  return points;
}

}  // namespace chromocap::garment
