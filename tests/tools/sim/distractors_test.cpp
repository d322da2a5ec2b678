// Distractor placement (tools/sim/scene_2d.h): static distractors stay where the first frame put
// them whatever the hand does, so a hand can move against or over them; the old placement moves
// them out of the hand's way every frame.
#include "sim/scene_2d.h"

#include <gtest/gtest.h>

#include <vector>

namespace chromocap::sim {
namespace {

constexpr int kWidth = 640, kHeight = 480;

bool same(const PixelRect& a, const PixelRect& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

// A hand box sweeping across the frame.
PixelRect handAt(int step) {
  const float x = 40.0f + 25.0f * static_cast<float>(step);
  return {x, 160.0f, x + 160.0f, 330.0f};
}

TEST(Distractors, StaticOnesStayPutWhileTheHandMoves) {
  const std::vector<Vec3f> palette{{0.6f, 0.1f, 0.1f}, {0.1f, 0.5f, 0.1f}, {0.1f, 0.1f, 0.6f}};
  Distractors fixed(kWidth, kHeight, 7, palette, DistractorPlacement::kStatic);
  Distractors follow(kWidth, kHeight, 7, palette, DistractorPlacement::kFollowHand);
  LinearImage image(kWidth, kHeight);
  Image<std::uint8_t> mask(kWidth, kHeight);
  const std::array<PixelRect, 2> first = fixed.paint(image, handAt(0), &mask);
  int moved = 0, overlapping = 0;
  std::array<PixelRect, 2> last = follow.paint(image, handAt(0));
  for (int step = 1; step < 18; ++step) {
    const std::array<PixelRect, 2> now = fixed.paint(image, handAt(step));
    EXPECT_TRUE(same(now[0], first[0]) && same(now[1], first[1])) << "step " << step;
    overlapping += now[0].overlapArea(handAt(step)) > 0.0f || now[1].overlapArea(handAt(step)) > 0.0f;
    const std::array<PixelRect, 2> f = follow.paint(image, handAt(step));
    moved += !same(f[0], last[0]) || !same(f[1], last[1]);
    last = f;
  }
  EXPECT_GT(overlapping, 0) << "the sweeping hand never reaches a static distractor";
  EXPECT_GT(moved, 0) << "the old placement no longer moves out of the hand's way";
  int marked = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) marked += mask.at(x, y) != 0;
  EXPECT_GT(marked, 1000);  // the painted pixels are marked for the contact count
}

}  // namespace
}  // namespace chromocap::sim
