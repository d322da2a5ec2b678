#include "chromocap/garment.h"

#include "chromocap/body_layout.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace chromocap {
namespace {

std::string readShirt() {
  const char* root = std::getenv("CHROMOCAP_SOURCE_DIR");
  std::ifstream in(std::string(root ? root : ".") + "/deploy/garments/shirt20.garment");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ShirtGarment, DeployedShirtParsesAsABodyGarmentAndRoundTrips) {
  const std::string text = readShirt();
  ASSERT_FALSE(text.empty());
  const Result<Garment> g = parseGarment(text, "shirt20.garment");
  ASSERT_TRUE(g.isOk()) << g.message();
  EXPECT_EQ(g->kind, GarmentKind::kBody);
  EXPECT_EQ(g->name, "shirt20");
  const Result<Garment> back = parseGarment(formatGarment(*g), "mem");
  ASSERT_TRUE(back.isOk()) << back.message();
  EXPECT_EQ(*back, *g);
  // Mirror patches never share a colour.
  for (int s = 0; s < 4; ++s)
    EXPECT_NE(g->patchColour[body_patch::arm(0, s) - 1u], g->patchColour[body_patch::arm(1, s) - 1u]);
}

TEST(ShirtGarment, HandPatchNamesInABodyGarmentAreRefusedWithTheLine) {
  std::string text = readShirt();
  const std::size_t at = text.find("patch 1 chest-front-right");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 25, "patch 1 thumb-tip");
  const Result<Garment> g = parseGarment(text, "shirt.garment");
  ASSERT_FALSE(g.isOk());
  EXPECT_NE(g.message().find("is named 'chest-front-right'"), std::string::npos) << g.message();
}

TEST(ShirtGarment, KindAfterAPatchOrTwiceOrUnknownIsAnError) {
  const std::string text = readShirt();
  const std::string late = formatGarment(defaultGlove()) + "kind hand\n";
  EXPECT_NE(parseGarment(late, "s").message().find("kind must come before the patches"), std::string::npos);
  std::string twice = text;
  twice.insert(twice.find("kind body\n"), "kind body\n");
  EXPECT_NE(parseGarment(twice, "s").message().find("kind given twice"), std::string::npos);
  std::string bad = text;
  bad.replace(bad.find("kind body"), 9, "kind legs");
  EXPECT_NE(parseGarment(bad, "s").message().find("kind must be 'hand' or 'body'"), std::string::npos);
}

TEST(ShirtGarment, HandGarmentFormatHasNoKindLine) {
  EXPECT_EQ(formatGarment(defaultGlove()).find("kind"), std::string::npos);
  EXPECT_EQ(defaultGlove().kind, GarmentKind::kHand);
}

}  // namespace
}  // namespace chromocap
