// chromocap-gadget: the root-only half of the appliance (issue 10 point 2). Run once at boot by
// chromocap-setup.service, before the unprivileged chromocapd starts:
//   up    creates the USB HID gadget in configfs (gamepad, mouse, pose report; hid_gadget.h),
//         binds it to the UDC, hands its /dev/hidgN nodes to the service's group (0660) and
//         links them as <links>/hid-gamepad, hid-mouse, hid-pose, so the service's
//         configuration names stable paths (sink = hidraw:/run/chromocap/hid-gamepad?...);
//   down  unbinds and removes the gadget.
// The gadget stays in configfs after this program exits (HidGadget::persist()).
#include "chromocap/config.h"
#include "chromocap/platform/output/hid_gadget.h"

#include <CLI/CLI.hpp>

#include <grp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace chromocap::firmware {
namespace {

int up(const platform::HidGadgetOptions& options, const std::string& group, const std::string& links) {
  gid_t gid = static_cast<gid_t>(-1);
  if (!group.empty()) {
    const struct group* g = ::getgrnam(group.c_str());
    if (!g) {
      std::fprintf(stderr, "chromocap-gadget: group '%s' does not exist\n", group.c_str());
      return 2;
    }
    gid = g->gr_gid;
  }
  auto gadget = platform::HidGadget::create(options);
  if (!gadget) {
    std::fprintf(stderr, "chromocap-gadget: %s\n", gadget.message().c_str());
    return 1;
  }
  std::error_code ec;
  if (!links.empty()) std::filesystem::create_directories(links, ec);
  for (const char* function : {"gamepad", "mouse", "pose", "keyboard"}) {
    const std::string node = (*gadget)->devicePath(function);
    if (node.empty()) continue;
    if (gid != static_cast<gid_t>(-1) && (::chown(node.c_str(), static_cast<uid_t>(-1), gid) != 0 ||
                                          ::chmod(node.c_str(), 0660) != 0)) {
      std::fprintf(stderr, "chromocap-gadget: %s: cannot give it to group %s: %s\n", node.c_str(),
                   group.c_str(), std::strerror(errno));
      return 1;
    }
    if (!links.empty()) {
      const std::filesystem::path link = std::filesystem::path(links) / (std::string("hid-") + function);
      std::filesystem::remove(link, ec);
      std::filesystem::create_symlink(node, link, ec);
      if (ec) {
        std::fprintf(stderr, "chromocap-gadget: %s: %s\n", link.c_str(), ec.message().c_str());
        return 1;
      }
    }
    std::printf("chromocap-gadget: %s on %s\n", function, node.c_str());
  }
  std::printf("chromocap-gadget: gadget '%s' bound to %s\n", options.gadgetName.c_str(),
              (*gadget)->udcName().c_str());
  (*gadget)->persist();
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"chromocap-gadget " CHROMOCAP_VERSION " - sets up the chromocap USB HID gadget (root)"};
  app.require_subcommand(1);
  platform::HidGadgetOptions options;
  std::string group = "chromocap", links = "/run/chromocap";
  CLI::App* upCommand = app.add_subcommand("up", "Create and bind the gadget");
  upCommand->add_option("--udc", options.udc, "USB device controller (default: the first)");
  upCommand->add_option("--group", group, "Group given the /dev/hidgN nodes (empty: leave them)");
  upCommand->add_flag("--keyboard", options.keyboard, "Add the boot keyboard function");
  CLI::App* downCommand = app.add_subcommand("down", "Unbind and remove the gadget");
  for (CLI::App* c : {upCommand, downCommand}) {
    c->add_option("--name", options.gadgetName, "configfs gadget name");
    c->add_option("--configfs", options.configfsRoot, "configfs mount point");
    c->add_option("--links", links, "Directory of the hid-<function> links (empty: none)");
  }
  CLI11_PARSE(app, argc, argv);
  if (upCommand->parsed()) return up(options, group, links);
  if (Status s = platform::HidGadget::remove(options.configfsRoot, options.gadgetName); !s) {
    std::fprintf(stderr, "chromocap-gadget: %s\n", s.message().c_str());
    return 1;
  }
  if (!links.empty())
    for (const char* function : {"gamepad", "mouse", "pose", "keyboard"}) {
      std::error_code ec;
      std::filesystem::remove(std::filesystem::path(links) / (std::string("hid-") + function), ec);
    }
  return 0;
}

}  // namespace
}  // namespace chromocap::firmware

int main(int argc, char** argv) { return chromocap::firmware::run(argc, argv); }
