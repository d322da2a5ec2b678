// chromocap export: the posed glove (glTF binary) for one pose or one tracked frame, and a
// tracked session as BVH or as a glTF animation (tools/export, docs/EXPORT.md).
#include "commands.h"

#include "assets.h"
#include "bvh.h"
#include "gltf_export.h"
#include "session_file.h"

#include "chromocap/platform/atomic_file.h"

#include <iostream>
#include <memory>

namespace chromocap::cli {
namespace {

struct ExportArgs {
  std::string output;
  std::string garment;
  float handLength = 190.0f;
  // Where the motion comes from: exactly one of these.
  std::vector<double> pose;
  std::string poses;    // poses file
  std::string session;  // `chromocap track` JSON lines
  int line = 0;         // glb: which pose of the poses file (1-based, 0 = the first)
  long frame = -1;      // glb: which frame of the session (its "frame" number; -1 = first found)
  double fps = 30.0;
  CameraIntrinsics camera;
};

struct Motion {
  std::vector<HandPose> poses;
  std::vector<double> times;
};

Result<Motion> loadMotion(const ExportArgs& a, bool single) {
  using R = Result<Motion>;
  const int sources = int(!a.pose.empty()) + int(!a.poses.empty()) + int(!a.session.empty());
  if (sources != 1) return R::error("give exactly one of --pose, --poses or --session");
  Motion m;
  if (!a.pose.empty()) {
    Result<HandPose> q = exporting::poseFromNumbers(a.pose);
    if (!q) return R::error("--pose: " + q.message());
    m.poses.push_back(*q);
  } else if (!a.poses.empty()) {
    Result<std::string> text = eval::readTextFile(a.poses);
    if (!text) return text.status();
    Result<std::vector<HandPose>> poses = exporting::parsePoses(*text, a.poses);
    if (!poses) return poses.status();
    m.poses = std::move(*poses);
    if (single && a.line > 0) {
      if (static_cast<std::size_t>(a.line) > m.poses.size())
        return R::error(a.poses + ": --line " + std::to_string(a.line) + " but the file has " +
                        std::to_string(m.poses.size()) + " poses");
      m.poses = {m.poses[static_cast<std::size_t>(a.line - 1)]};
    }
  } else {
    Result<std::string> text = eval::readTextFile(a.session);
    if (!text) return text.status();
    Result<std::vector<exporting::SessionFrame>> frames = exporting::parseSession(*text, a.session);
    if (!frames) return frames.status();
    if (single) {
      for (const auto& f : *frames)
        if ((a.frame < 0 && f.found) || (a.frame >= 0 && f.frame == static_cast<std::uint64_t>(a.frame))) {
          if (!f.found) return R::error(a.session + ": frame " + std::to_string(a.frame) + " did not find the glove");
          m.poses.push_back(f.pose);
          break;
        }
      if (m.poses.empty())
        return R::error(a.session + (a.frame < 0 ? ": no frame found the glove" : ": no frame " + std::to_string(a.frame)));
      return m;
    }
    Result<std::vector<HandPose>> held = exporting::heldPoses(*frames, a.session);
    if (!held) return held.status();
    m.poses = std::move(*held);
    m.times = exporting::frameTimes(*frames, a.fps);
    return m;
  }
  for (std::size_t i = 0; i < m.poses.size(); ++i) m.times.push_back(static_cast<double>(i) / a.fps);
  return m;
}

int fail(const std::string& message) {
  std::cerr << "chromocap export: " << message << "\n";
  return 2;
}

Status writeBytes(const std::string& path, const std::vector<std::byte>& bytes) {
  return platform::writeFileAtomically(path, std::span<const std::byte>(bytes.data(), bytes.size()));
}

int runExport(const ExportArgs& a, const std::string& format) {
  if (!(a.fps > 0 && a.fps <= 1000)) return fail("--fps must be in (0, 1000]");
  if (!(a.handLength >= 100 && a.handLength <= 400)) return fail("--hand-length must be 100..400 mm");
  Result<Garment> garment = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
  if (!garment) return fail(garment.message());
  Result<Motion> motion = loadMotion(a, format == "glb");
  if (!motion) return fail(motion.message());
  const HandModel model = HandModel::create(a.handLength);
  Status written = Status::ok();
  if (format == "bvh") {
    written = eval::writeTextFile(a.output, exporting::formatBvh(model, motion->poses, 1.0 / a.fps));
  } else {
    const exporting::HandRig rig(model, *garment);
    Result<std::vector<std::byte>> glb =
        format == "glb" ? exporting::posedGlb(rig, *garment, motion->poses.front(), a.camera)
                        : exporting::animatedGlb(rig, *garment, motion->poses, motion->times, a.camera);
    if (!glb) return fail(glb.message());
    written = writeBytes(a.output, *glb);
  }
  if (!written) {
    std::cerr << "chromocap export: " << written.message() << "\n";
    return 1;
  }
  std::cout << "wrote " << a.output << " (" << motion->poses.size() << (motion->poses.size() == 1 ? " pose)\n" : " frames)\n");
  return 0;
}

void addCommon(CLI::App& c, ExportArgs& a, bool single) {
  c.add_option("-o,--output", a.output, "File to write")->required();
  c.add_option("--garment", a.garment, "Garment file (default: deploy/garments/glove20.garment)");
  c.add_option("--hand-length", a.handLength, "Hand length, mm (§6.1.1)")->capture_default_str();
  c.add_option("--pose", a.pose, "A pose: 26 numbers (types.h layout), comma separated")->delimiter(',');
  c.add_option("--poses", a.poses, "Poses file: one pose (26 numbers) a line");
  c.add_option("--session", a.session, "Tracked session: the JSON lines of 'chromocap track'");
  c.add_option("--fps", a.fps, "Frame rate when the input has no timestamps")->capture_default_str();
  if (single) {
    c.add_option("--line", a.line, "Which pose of --poses (1-based; default the first)");
    c.add_option("--frame", a.frame, "Which frame of --session (its frame number; default the first found)");
    c.add_option("--width", a.camera.width, "Camera image width, px")->capture_default_str();
    c.add_option("--height", a.camera.height, "Camera image height, px")->capture_default_str();
    c.add_option("--fy", a.camera.fy, "Camera vertical focal length, px")->capture_default_str();
  }
}

}  // namespace

void addExportCommand(CLI::App& app, int& exitCode) {
  CLI::App* exp = app.add_subcommand("export", "Export the posed glove (glTF) or a tracked session (BVH, glTF animation)");
  exp->require_subcommand(1);
  const std::pair<const char*, const char*> formats[] = {
      {"glb", "The glove at one pose, with per-patch colours and the camera, as glTF 2.0 binary"},
      {"bvh", "A session or poses file as BVH motion (21-joint hand hierarchy)"},
      {"gltf-anim", "A session or poses file as a glTF 2.0 binary animation (per-bone node tracks)"}};
  for (const auto& [name, help] : formats) {
    auto args = std::make_shared<ExportArgs>();
    CLI::App* c = exp->add_subcommand(name, help);
    addCommon(*c, *args, std::string(name) == "glb");
    const std::string format = name;
    c->callback([args, format, &exitCode] { exitCode = runExport(*args, format); });
  }
}

}  // namespace chromocap::cli
