// Our HID report descriptors, parsed the way a host parses them, must describe exactly the
// packed structs we write: same report IDs, same total size, fields at the struct offsets.
#include "chromocap/platform/output/hid_reports.h"
#include "chromocap/types.h"
#include "hid_descriptor_parser.h"

#include <gtest/gtest.h>

#include <cstddef>

namespace chromocap {
namespace {

using namespace platform::hid;
using test::HidField;
using test::HidReport;
using test::parseHidDescriptor;

constexpr std::uint32_t gd(std::uint32_t u) { return 0x00010000u | u; }
constexpr std::uint32_t button(std::uint32_t u) { return 0x00090000u | u; }

TEST(HidDescriptor, GamepadMatchesStructAndIsAGamePad) {
  const auto p = parseHidDescriptor(kGamepadDescriptor);
  ASSERT_TRUE(p.ok) << p.error;
  ASSERT_FALSE(p.collections.empty());
  EXPECT_EQ(p.collections[0].usagePage, 0x01);
  EXPECT_EQ(p.collections[0].usage, 0x05u);  // Game Pad: what a game looks for
  EXPECT_EQ(p.collections[0].type, 0x01);    // Application
  ASSERT_EQ(p.input.size(), 1u);
  ASSERT_TRUE(p.input.count(kGamepadReportId));
  const HidReport& r = p.input.at(kGamepadReportId);
  EXPECT_EQ(r.bits, 8 * static_cast<int>(sizeof(GamepadReport) - 1));
  ASSERT_EQ(r.fields.size(), 4u);
  const HidField& axes = r.fields[0];
  EXPECT_EQ(axes.usages, (std::vector<std::uint32_t>{gd(0x30), gd(0x31), gd(0x32), gd(0x33),
                                                     gd(0x34), gd(0x35)}));
  EXPECT_EQ(axes.size, 16);
  EXPECT_EQ(axes.bitOffset, 8 * static_cast<int>(offsetof(GamepadReport, axes) - 1));
  EXPECT_EQ(axes.logicalMin, -32767);
  EXPECT_EQ(axes.logicalMax, 32767);
  const HidField& buttons = r.fields[1];
  EXPECT_EQ(buttons.count * buttons.size, 16);
  EXPECT_EQ(buttons.usages.front(), button(1));
  EXPECT_EQ(buttons.usages.back(), button(16));
  EXPECT_EQ(buttons.bitOffset, 8 * static_cast<int>(offsetof(GamepadReport, buttons) - 1));
  const HidField& hat = r.fields[2];
  EXPECT_EQ(hat.usages, std::vector<std::uint32_t>{gd(0x39)});
  EXPECT_EQ(hat.bitOffset, 8 * static_cast<int>(offsetof(GamepadReport, hat) - 1));
  EXPECT_EQ(hat.size, 4);
  EXPECT_EQ(hat.logicalMax, 7);
  EXPECT_GT(kHatCentred, hat.logicalMax);  // our 'centred' is the null state
  EXPECT_TRUE(hat.flags & 0x40);           // Null State flag
  EXPECT_TRUE(r.fields[3].flags & 0x01);   // the padding is constant
}

TEST(HidDescriptor, MouseMatchesStruct) {
  const auto p = parseHidDescriptor(kMouseDescriptor);
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.collections[0].usage, 0x02u);
  ASSERT_TRUE(p.input.count(kMouseReportId));
  const HidReport& r = p.input.at(kMouseReportId);
  EXPECT_EQ(r.bits, 8 * static_cast<int>(sizeof(MouseReport) - 1));
  const HidField& motion = r.fields.back();
  EXPECT_EQ(motion.usages, (std::vector<std::uint32_t>{gd(0x30), gd(0x31), gd(0x38)}));
  EXPECT_EQ(motion.bitOffset, 8 * static_cast<int>(offsetof(MouseReport, dx) - 1));
  EXPECT_TRUE(motion.flags & 0x04);  // relative
  EXPECT_EQ(motion.logicalMin, -127);
}

TEST(HidDescriptor, PoseReportIsVendorDefinedAndCoversTheWholeStruct) {
  const auto p = parseHidDescriptor(kPoseDescriptor);
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.collections[0].usagePage, 0xFF00);
  ASSERT_TRUE(p.input.count(kPoseReportId));
  const HidReport& r = p.input.at(kPoseReportId);
  EXPECT_EQ(r.bits, 8 * static_cast<int>(sizeof(VendorPoseReport) - 1));
  ASSERT_EQ(r.fields.size(), 4u);
  EXPECT_EQ(r.fields[1].bitOffset, 8 * static_cast<int>(offsetof(VendorPoseReport, sequence) - 1));
  EXPECT_EQ(r.fields[2].bitOffset,
            8 * static_cast<int>(offsetof(VendorPoseReport, confidence) - 1));
  const HidField& values = r.fields[3];
  EXPECT_EQ(values.bitOffset, 8 * static_cast<int>(offsetof(VendorPoseReport, dofs) - 1));
  EXPECT_EQ(values.count, kDofCount + 3 * kJointCount);
  EXPECT_EQ(values.size, 16);
  EXPECT_EQ(values.logicalMin, -32768);
  // One high-speed interrupt packet carries it (hid_reports.h explains the choice).
  EXPECT_LE(sizeof(VendorPoseReport), 1024u);
  EXPECT_EQ(kPoseFunction.reportLength, sizeof(VendorPoseReport));
}

TEST(HidDescriptor, KeyboardIsBootProtocolWithoutReportIds) {
  const auto p = parseHidDescriptor(kKeyboardDescriptor);
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_FALSE(p.usesReportIds);  // boot protocol reports have no ID byte
  ASSERT_TRUE(p.input.count(0));
  EXPECT_EQ(p.input.at(0).bits, 8 * static_cast<int>(sizeof(KeyboardReport)));
  ASSERT_TRUE(p.output.count(0));
  EXPECT_EQ(p.output.at(0).bits, 8);  // LED byte
  EXPECT_EQ(kKeyboardFunction.subclass, 1);
  EXPECT_EQ(kKeyboardFunction.protocol, 1);
}

TEST(HidDescriptor, FunctionReportLengthsFitEveryReport) {
  for (const HidFunctionSpec* f : {&kGamepadFunction, &kMouseFunction, &kPoseFunction,
                                   &kKeyboardFunction}) {
    const auto p = parseHidDescriptor(f->descriptor);
    ASSERT_TRUE(p.ok) << f->name << ": " << p.error;
    for (const auto& [id, r] : p.input) {
      EXPECT_EQ(f->reportLength, r.bits / 8 + (id ? 1 : 0)) << f->name;
    }
  }
}

TEST(HidDescriptor, ParserRejectsBrokenDescriptors) {
  // The parser must be able to fail, or the tests above prove nothing.
  const std::uint8_t unbalanced[] = {0x05, 0x01, 0x09, 0x05, 0xA1, 0x01};
  EXPECT_FALSE(parseHidDescriptor(unbalanced).ok);
  const std::uint8_t truncated[] = {0x26, 0xFF};
  EXPECT_FALSE(parseHidDescriptor(truncated).ok);
}

}  // namespace
}  // namespace chromocap
