// chromocap-host: reads the chromocap gadget's vendor pose reports over USB (libusb) and
// prints them as JSON lines (pose_json.h), or records them to a file.
//
// Exit status: 0 done, 2 no device, 3 no permission (the udev rule is printed), 4 the device
// disappeared, 5 no report within --idle-ms, 1 other errors.
#include "chromocap/platform/output/pose_json.h"
#include "chromocap/platform/output/pose_report_codec.h"
#include "chromocap/platform/output/usb_ids.h"
#include "udev_rule.h"
#include "usb_pose_reader.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

using namespace chromocap;

struct Options {
  std::uint16_t vid = platform::usb::kVendorId;
  std::uint16_t pid = platform::usb::kProductId;
  std::uint64_t count = 0;  // 0: until interrupted
  int idleMs = 0;           // 0: wait forever
  std::string output;       // empty: stdout
};

int reportOpenError(hostclient::OpenError e, const std::string& message, const Options& o) {
  switch (e) {
    case hostclient::OpenError::kNoDevice:
      std::fprintf(stderr,
                   "chromocap-host: no chromocap device (USB %04x:%04x) found. Is the glove "
                   "appliance running with a hid: sink and its device-mode port connected?\n",
                   o.vid, o.pid);
      return 2;
    case hostclient::OpenError::kAccess:
      std::fprintf(stderr,
                   "chromocap-host: permission denied: %s\nInstall this udev rule "
                   "(deploy/udev/70-chromocap.rules) and replug the device:\n\n%s\n",
                   message.c_str(), kUdevRule);
      return 3;
    default:
      std::fprintf(stderr, "chromocap-host: %s\n", message.c_str());
      return 1;
  }
}

int run(const Options& o) {
  hostclient::OpenError err{};
  std::string message;
  auto reader = hostclient::UsbPoseReader::open(o.vid, o.pid, err, message);
  if (!reader) return reportOpenError(err, message, o);
  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output, std::ios::trunc);
    if (!file) {
      std::fprintf(stderr, "chromocap-host: cannot write %s\n", o.output.c_str());
      return 1;
    }
  }
  std::ostream& out = o.output.empty() ? std::cout : file;
  std::fprintf(stderr, "chromocap-host: reading poses from %s\n", reader->description().c_str());
  std::uint64_t got = 0, missed = 0, malformed = 0;
  std::uint32_t lastSeq = 0;
  int idle = 0;
  const int step = 100;
  platform::hid::VendorPoseReport report;
  std::string line;
  while (o.count == 0 || got < o.count) {
    switch (reader->read(report, step, message)) {
      case hostclient::ReadResult::kReport: {
        idle = 0;
        if (got > 0 && report.sequence != lastSeq + 1) missed += report.sequence - lastSeq - 1;
        lastSeq = report.sequence;
        ++got;
        line.clear();
        platform::appendPoseJson(platform::hid::unpackPoseReport(report), line);
        out << line << '\n' << std::flush;
        break;
      }
      case hostclient::ReadResult::kTimeout:
        idle += step;
        if (o.idleMs > 0 && idle >= o.idleMs) {
          std::fprintf(stderr, "chromocap-host: no pose report for %d ms\n", idle);
          return 5;
        }
        break;
      case hostclient::ReadResult::kMalformed:
        ++malformed;
        std::fprintf(stderr, "chromocap-host: skipped a malformed report: %s\n", message.c_str());
        break;
      case hostclient::ReadResult::kDisconnected:
        std::fprintf(stderr, "chromocap-host: device disconnected (%s) after %llu reports\n",
                     message.c_str(), static_cast<unsigned long long>(got));
        return 4;
      case hostclient::ReadResult::kError:
        std::fprintf(stderr, "chromocap-host: %s\n", message.c_str());
        return 1;
    }
  }
  std::fprintf(stderr, "chromocap-host: %llu reports, %llu missed (sequence gaps), %llu malformed\n",
               static_cast<unsigned long long>(got), static_cast<unsigned long long>(missed),
               static_cast<unsigned long long>(malformed));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reads chromocap pose reports from the USB gadget and prints JSON lines."};
  Options o;
  app.add_option("--vid", o.vid, "USB vendor ID (default: the chromocap test VID 0x1209)");
  app.add_option("--pid", o.pid, "USB product ID (default: the chromocap test PID 0x0001)");
  app.add_option("-n,--count", o.count, "stop after this many reports (0: run until killed)");
  app.add_option("--idle-ms", o.idleMs, "give up when no report arrives for this long (0: wait)");
  app.add_option("-o,--output", o.output, "record JSON lines to this file instead of stdout");
  CLI11_PARSE(app, argc, argv);
  return run(o);
}
