#include "colour_fit.h"
#include "colour_fit_test_util.h"
#include "uniformity_locator.h"

#include "chromocap/colour_classifier.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace chromocap::calib {
namespace {

using testing::Illuminant;

std::vector<Vec3f> nominalColours() {
  std::vector<Vec3f> n;
  for (const auto& a : defaultGlove().albedo) n.emplace_back(a[0], a[1], a[2]);
  return n;
}

sim::SimulatedFrame photograph(const Illuminant& light, bool clutter, bool back = false, std::uint64_t seed = 5) {
  sim::FrameSimulator simulator(testing::handModel(), defaultGlove(),
                                testing::scene(light, sim::BackgroundKind::Desk, clutter, seed));
  return simulator.renderPose(testing::openHand(back), 0);
}

// The glove's bounding box in the truth, grown by a margin, as a user would draw it.
ImageRegion boxAround(const Image<std::uint8_t>& ids, int margin = 15) {
  ImageRegion r{ids.width(), ids.height(), 0, 0};
  for (int y = 0; y < ids.height(); ++y)
    for (int x = 0; x < ids.width(); ++x)
      if (ids.at(x, y) != kBackground) r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x + 1), std::max(r.y1, y + 1)};
  return ImageRegion{r.x0 - margin, r.y0 - margin, r.x1 + margin, r.y1 + margin}.clippedTo(ids.width(), ids.height());
}

struct Score {
  double correct = 0;      // of the glove's interior pixels (3x3 one colour in the truth), classified right
  double falseInBox = 0;   // of the box's non-glove pixels, classified as some glove colour
};

// §5.3.1 classification (T = 3) with the fitted model, against the simulator's truth.
Score score(const sim::SimulatedFrame& f, const ColourModel& model, const ImageRegion& box) {
  const ColourClassifier classifier(model);
  long interior = 0, right = 0, background = 0, falsePositive = 0;
  const Image<std::uint8_t>& truth = f.truth.colourIds;
  for (int y = 1; y + 1 < truth.height(); ++y) {
    for (int x = 1; x + 1 < truth.width(); ++x) {
      const std::uint8_t* p = f.image.view().pixel(x, y);
      const std::uint8_t got = classifier.classifyPixel(p[0], p[1], p[2]);
      const std::uint8_t id = truth.at(x, y);
      if (id == kBackground) {
        if (box.contains(x, y)) {
          ++background;
          falsePositive += got != kBackground;
        }
        continue;
      }
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside = inside && truth.at(x + dx, y + dy) == id;
      if (!inside) continue;
      ++interior;
      right += got == id;
    }
  }
  return {static_cast<double>(right) / static_cast<double>(interior),
          static_cast<double>(falsePositive) / static_cast<double>(std::max(1L, background))};
}

class BoxFitUnderIlluminant : public ::testing::TestWithParam<Illuminant> {};

// §5.2 automatic initialisation from a box around the open hand, under warm, neutral and cool
// light: every colour found, >= 95 % of the glove's interior pixels classified right.
TEST_P(BoxFitUnderIlluminant, ClassifiesAtLeast95PercentOfGlovePixels) {
  for (bool back : {false, true}) {
    const sim::SimulatedFrame f = photograph(GetParam(), false, back);
    const ImageRegion box = boxAround(f.truth.colourIds);
    Result<BoxFit> fit = fitFromBox(f.image.view(), box, nominalColours());
    ASSERT_TRUE(fit) << fit.message();
    EXPECT_EQ(fit->alignment.matched, kColourCount);
    const Score s = score(f, fit->model, box);
    EXPECT_GE(s.correct, 0.95) << GetParam().name << (back ? " back" : " palm");
    EXPECT_LT(s.falseInBox, 0.01);
    std::printf("%s %s: %.2f %% of glove pixels right, %.2f %% of the box's other pixels taken for glove\n",
                GetParam().name.c_str(), back ? "back" : "palm", 100 * s.correct, 100 * s.falseInBox);
  }
}

INSTANTIATE_TEST_SUITE_P(Lights, BoxFitUnderIlluminant,
                         ::testing::Values(testing::tungsten(), testing::neutral(), testing::coolLed()),
                         [](const auto& p) { return p.param.name == "cool-led" ? std::string("coolLed") : p.param.name; });

// The photograph-like case: a wooden desk with a keyboard block, paper, a glove-coloured cube
// and striped mousepad, a pen in front of the hand, under tungsten light.
TEST(BoxFit, PhotographLikeDeskWithClutter) {
  for (const Illuminant& light : {testing::tungsten(), testing::coolLed()}) {
    const sim::SimulatedFrame f = photograph(light, true, false, 11);
    const ImageRegion box = boxAround(f.truth.colourIds, 25);
    Result<BoxFit> fit = fitFromBox(f.image.view(), box, nominalColours());
    ASSERT_TRUE(fit) << fit.message();
    const Score s = score(f, fit->model, box);
    EXPECT_GE(s.correct, 0.95) << light.name;
    EXPECT_LT(s.falseInBox, 0.02) << light.name;
    std::printf("clutter %s: %.2f %% right, %.2f %% false in box\n", light.name.c_str(), 100 * s.correct,
                100 * s.falseInBox);
  }
}

// (a) Scribbles: the interior of each patch labelled (the truth eroded, as a person's strokes
// stay inside a patch) on palm and back photographs; the model classifies a third photograph.
TEST(LabelFit, ScribblesOnTwoPhotographsClassifyAThird) {
  std::vector<std::vector<RgbSample>> samples(kColourCount);
  for (bool back : {false, true}) {
    const sim::SimulatedFrame f = photograph(testing::neutral(), false, back, 21);
    Image<std::uint8_t> labels(f.truth.colourIds.width(), f.truth.colourIds.height(), kBackground);
    for (int y = 2; y + 2 < labels.height(); ++y)
      for (int x = 2; x + 2 < labels.width(); ++x) {
        const std::uint8_t id = f.truth.colourIds.at(x, y);
        bool inside = id != kBackground;
        for (int d = -2; d <= 2 && inside; ++d)
          inside = f.truth.colourIds.at(x + d, y) == id && f.truth.colourIds.at(x, y + d) == id;
        if (inside) labels.at(x, y) = id;
      }
    ASSERT_TRUE(addLabelledPixels(f.image.view(), labels.view(), "scribbles.png", samples));
  }
  Result<ColourModel> model = fitFromSamples(samples);
  ASSERT_TRUE(model) << model.message();
  const sim::SimulatedFrame third = photograph(testing::neutral(), true, false, 22);
  const Score s = score(third, *model, boxAround(third.truth.colourIds));
  EXPECT_GE(s.correct, 0.95);
  std::printf("scribbles: %.2f %% right\n", 100 * s.correct);
}

TEST(LabelFit, NamesTheLabelFileAndTheMissingColours) {
  RgbImage photo(8, 8);
  Image<std::uint8_t> labels(8, 8, kBackground);
  std::vector<std::vector<RgbSample>> samples;
  Image<std::uint8_t> small(4, 8, kBackground);
  EXPECT_EQ(addLabelledPixels(photo.view(), small.view(), "a.png", samples).message(),
            "a.png: labels are 4x8 but the photograph is 8x8");
  labels.at(3, 2) = 11;
  EXPECT_EQ(addLabelledPixels(photo.view(), labels.view(), "a.png", samples).message(),
            "a.png: pixel (3, 2) has label 11 (0 = unlabelled, 1..10 = colours)");
  labels.at(3, 2) = 0;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y) labels.at(x, y) = static_cast<std::uint8_t>(1 + (x + 8 * y) % 9);  // no colour 10
  ASSERT_TRUE(addLabelledPixels(photo.view(), labels.view(), "a.png", samples));
  Result<ColourModel> m = fitFromSamples(samples);
  ASSERT_FALSE(m);
  EXPECT_NE(m.message().find("colour id 1 (8 px)"), std::string::npos) << m.message();
  EXPECT_NE(m.message().find("10 (0 px)"), std::string::npos) << m.message();
}

TEST(BoxFit, AnEmptyBoxSaysWhatIsWrong) {
  const sim::SimulatedFrame f = photograph(testing::neutral(), false);
  Result<BoxFit> outside = fitFromBox(f.image.view(), {700, 10, 800, 100}, nominalColours());
  ASSERT_FALSE(outside);
  EXPECT_EQ(outside.message(), "colours: the box lies outside the image");
  Result<BoxFit> desk = fitFromBox(f.image.view(), {0, 400, 150, 480}, nominalColours());  // no glove there
  ASSERT_FALSE(desk);
  std::printf("no glove in the box: %s\n", desk.message().c_str());
}

// White balance set-up: a grey card under tungsten becomes neutral; the automatic W of a box fit
// under tungsten maps its colours onto a reference model fitted under neutral light.
TEST(WhiteBalanceSetup, GreyCardAndMatchedColours) {
  RgbImage card(40, 30);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      card.pixel(x, y)[0] = 190;
      card.pixel(x, y)[1] = 140;
      card.pixel(x, y)[2] = 80;
    }
  Result<Mat3f> w = whiteBalanceFromGreyPatch(card.view(), {5, 5, 35, 25});
  ASSERT_TRUE(w) << w.message();
  const Vec3f balanced = *w * Vec3f(190, 140, 80);
  EXPECT_NEAR(balanced.x(), balanced.y(), 1e-3f);
  EXPECT_NEAR(balanced.y(), balanced.z(), 1e-3f);
  EXPECT_NEAR(balanced.mean(), (190.0f + 140 + 80) / 3, 1e-3f);
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 30; ++y) card.pixel(x, y)[0] = 255;
  EXPECT_NE(whiteBalanceFromGreyPatch(card.view(), {5, 5, 35, 25}).message().find("overexposed"), std::string::npos);

  const sim::SimulatedFrame ref = photograph(testing::neutral(), false);
  const sim::SimulatedFrame warm = photograph(testing::tungsten(), false);
  Result<BoxFit> reference = fitFromBox(ref.image.view(), boxAround(ref.truth.colourIds), nominalColours());
  Result<BoxFit> tungsten = fitFromBox(warm.image.view(), boxAround(warm.truth.colourIds), nominalColours());
  ASSERT_TRUE(reference && tungsten);
  Result<Mat3f> auto_w = whiteBalanceFromColours(tungsten->model, tungsten->samples, reference->model);
  ASSERT_TRUE(auto_w) << auto_w.message();
  // The tungsten model, white balanced, lands near the neutral one: far closer than unbalanced.
  double before = 0, after = 0;
  for (int k = 0; k < kColourCount; ++k) {
    const Vec3f mu = reference->model.colours[static_cast<std::size_t>(k)].mean;
    const Vec3f p = tungsten->model.colours[static_cast<std::size_t>(k)].mean;
    before += (p - mu).norm() / kColourCount;
    after += (*auto_w * p - mu).norm() / kColourCount;
  }
  EXPECT_LT(after, 0.3 * before);
  std::printf("white balance: mean colour error %.1f before, %.1f after (8-bit units)\n", before, after);
}

TEST(Separation, NamesTheNearestColour) {
  ColourModel m;
  for (int k = 0; k < kColourCount; ++k) {
    m.colours[static_cast<std::size_t>(k)].mean = Vec3f(20.0f * k, 100, 100);
    m.colours[static_cast<std::size_t>(k)].covariance = 4.0f * Mat3f::Identity();
  }
  m.colours[9].mean = Vec3f(20.0f * 8 + 6, 100, 100);  // colour 10 sits 3 sigma from colour 9
  const Separation s = colourSeparation(m);
  EXPECT_EQ(s.nearest[9], 9);
  EXPECT_NEAR(s.sigma[9], 3.0f, 1e-4f);
  EXPECT_NEAR(s.sigma[0], 10.0f, 1e-4f);
}

}  // namespace
}  // namespace chromocap::calib

namespace chromocap::calib {
namespace {

// §5.1 (core's HistogramLocator) on the cluttered desk (a glove-coloured cube and mousepad
// nearby): the most uniform chrominance is the glove's, and the box found serves the §5.2 fit as
// well as a drawn one (>= 95 % under each light). The tool-side locator this replaced averaged
// over the whole frame, drifted toward the mousepad under neutral light and reached 92 %.
TEST(UniformityLocator, FindsTheGloveOnAClutteredDeskForTheBoxFit) {
  for (const Illuminant& light : {testing::tungsten(), testing::neutral(), testing::coolLed()}) {
    const sim::SimulatedFrame f = photograph(light, true, false, 11);
    Result<LocatedGlove> located = locateGloveByUniformity(f.image.view());
    ASSERT_TRUE(located) << located.message();
    const ImageRegion truth = boxAround(f.truth.colourIds, 0);
    const ImageRegion& b = located->box;
    const int cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    EXPECT_TRUE(truth.contains(cx, cy)) << light.name << ": box " << b.x0 << "," << b.y0 << "," << b.x1 << "," << b.y1;
    Result<BoxFit> fit = fitFromBox(f.image.view(), b, nominalColours());
    ASSERT_TRUE(fit) << light.name << ": " << fit.message();
    const Score s = score(f, fit->model, b);
    EXPECT_GE(s.correct, 0.95) << light.name;
    std::printf("located %s: box %d,%d %dx%d (glove %d,%d %dx%d), u_max %.2f, %.2f %% right\n", light.name.c_str(), b.x0,
                b.y0, b.width(), b.height(), truth.x0, truth.y0, truth.width(), truth.height(), located->uniformity,
                100 * s.correct);
  }
}

}  // namespace
}  // namespace chromocap::calib
