// chromocap calibrate simulate: a complete set of calibration inputs with known truth, for
// trying the calibration path without a camera and for the pictures of docs/CALIBRATION.md:
// board views through a webcam-like camera with distortion, four desk markers, and the glove
// held open over a cluttered wooden desk under tungsten light, with its label image.
#include "calibrate_simulate.h"

#include "board.h"
#include "desk_plane.h"
#include "hand_size.h"
#include "planar_render.h"
#include "pose_library.h"
#include "sim/frame_simulator.h"

#include "chromocap/garment.h"
#include "chromocap/platform/png_file.h"

#include <opencv2/imgcodecs.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace chromocap::cli {

CameraIntrinsics simulatedWebcam() {
  CameraIntrinsics c;
  c.fx = 622.0;
  c.fy = 617.5;
  c.cx = 324.6;
  c.cy = 236.9;
  c.distortion = {-0.16, 0.09, 0.0012, -0.0007, 0.0};
  return c;
}

namespace {

void boardViews(const std::filesystem::path& dir, const CameraIntrinsics& camera, int count) {
  calib::BoardSpec board;
  board.squaresX = 10;
  board.squaresY = 7;
  board.squareMm = 28.0;
  const calib::BoardPattern pattern(board);
  const calib::PlanarRenderer renderer(camera, 3);
  const Vec2d centre((board.squaresX - 2) * board.squareMm / 2, (board.squaresY - 2) * board.squareMm / 2);
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * M_PI * i / count;
    DeskPlane pose = calib::targetPose(centre, 520.0 + 60.0 * std::sin(3 * a), 0.5 * std::sin(a), 0.5 * std::cos(a),
                                       0.3 * std::sin(2 * a));
    pose.translation += Vec3d(60.0 * std::cos(2 * a), 40.0 * std::sin(a + 1), 0.0);
    calib::RenderLook look;
    look.seed = 100 + static_cast<std::uint64_t>(i);
    char name[32];
    std::snprintf(name, sizeof name, "view%02d.png", i);
    cv::imwrite((dir / name).string(), renderer.render(pose, [&](double x, double y) { return pattern.albedo(x, y); }, look));
  }
}

// §6.1.1: four frames of a kFlatHandMm hand lying flat on desk.png's desk, palm down, seen
// through the same webcam under `config`'s light, for 'calibrate hand --auto'.
constexpr float kFlatHandMm = 210.0f;

Status flatHandFrames(const std::filesystem::path& dir, const CameraIntrinsics& camera, const DeskPlane& desk,
                      sim::SimulationConfig config) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::error(dir.string() + ": " + ec.message());
  config.camera = camera;
  config.occluders = 0;
  config.distractors = false;
  const HandModel model = HandModel::create(kFlatHandMm);
  sim::FrameSimulator simulator(model, defaultGlove(), config);
  const HandPose q = calib::flatHandOnDesk(model, desk, Vec2d(150, 40));
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame%02d.png", i);
    if (Status s = platform::writePng((dir / name).string(), simulator.renderPose(q, i).image.view()); !s) return s;
  }
  return Status::ok();
}

}  // namespace

int runCalibrateSimulate(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(out) / "boards", ec);
  if (ec) {
    std::fprintf(stderr, "chromocap calibrate simulate: %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  const CameraIntrinsics camera = simulatedWebcam();
  boardViews(fs::path(out) / "boards", camera, 12);

  // The desk, 45 degrees below the camera, with markers 0..3 at the default layout.
  const calib::MarkerLayout layout;
  const calib::MarkerPattern markers(layout);
  const DeskPlane desk = calib::targetPose(Vec2d(150, 100), 550.0, -0.8, 0.1, 0.05);
  const cv::Mat deskImage = calib::PlanarRenderer(camera, 3).render(desk, [&](double x, double y) {
    const float a = markers.albedo(x, y);
    return a >= 0 ? a : 0.55f + 0.08f * static_cast<float>(std::sin(x * 0.05 + 0.3 * std::sin(y * 0.02)));  // wood grain
  });
  cv::imwrite((fs::path(out) / "desk.png").string(), deskImage);

  // The glove (§5.2's "open hand in the middle of the view"): FrameSimulator's pinhole camera.
  sim::SimulationConfig config;
  config.lights[0].colour = Vec3f(1.0f, 0.72f, 0.42f);  // tungsten
  config.ambient = 0.25f * config.lights[0].colour;
  config.background = sim::BackgroundKind::Desk;
  config.distractors = true;
  config.occluders = 1;
  config.antialiasing = 2;
  config.seed = 11;
  const HandModel model = HandModel::create();
  sim::FrameSimulator simulator(model, defaultGlove(), config);
  HandPose q = HandModel::neutralPose();
  if (const poses::NamedPose* spread = poses::findPose("spread")) q.tail<kDofCount - 6>() = spread->pose.tail<kDofCount - 6>();
  q[dof::kTz] = 520.0f;
  q[dof::kRx] += 0.15f;
  const sim::SimulatedFrame frame = simulator.renderPose(q, 0);
  if (Status s = platform::writePng((fs::path(out) / "glove.png").string(), frame.image.view()); !s) {
    std::fprintf(stderr, "chromocap calibrate simulate: %s\n", s.message().c_str());
    return 1;
  }
  // Scribbles: the truth eroded by two pixels (strokes stay inside a patch), as grey levels.
  const Image<std::uint8_t>& ids = frame.truth.colourIds;
  RgbImage labels(ids.width(), ids.height());
  int x0 = ids.width(), y0 = ids.height(), x1 = 0, y1 = 0;
  for (int y = 0; y < ids.height(); ++y) {
    for (int x = 0; x < ids.width(); ++x) {
      const std::uint8_t id = ids.at(x, y);
      if (id != kBackground) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
      bool inside = id != kBackground && x >= 2 && y >= 2 && x + 2 < ids.width() && y + 2 < ids.height();
      for (int d = -2; d <= 2 && inside; ++d) inside = ids.at(x + d, y) == id && ids.at(x, y + d) == id;
      std::uint8_t* p = labels.pixel(x, y);
      p[0] = p[1] = p[2] = inside ? id : 0;
    }
  }
  if (Status s = platform::writePng((fs::path(out) / "glove-labels.png").string(), labels.view()); !s) {
    std::fprintf(stderr, "chromocap calibrate simulate: %s\n", s.message().c_str());
    return 1;
  }
  // The box a user would draw: the glove and 25 px around it, within the frame.
  const int bx0 = std::max(0, x0 - 25), by0 = std::max(0, y0 - 25);
  const int bx1 = std::min(ids.width(), x1 + 26), by1 = std::min(ids.height(), y1 + 26);
  const std::string box = std::to_string(bx0) + "," + std::to_string(by0) + "," + std::to_string(bx1 - bx0) + "," +
                          std::to_string(by1 - by0);
  if (Status s = flatHandFrames(fs::path(out) / "flat-hand", camera, desk, config); !s) {
    std::fprintf(stderr, "chromocap calibrate simulate: %s\n", s.message().c_str());
    return 1;
  }
  std::ofstream truth(fs::path(out) / "truth.txt");
  truth << "camera fx " << camera.fx << " fy " << camera.fy << " cx " << camera.cx << " cy " << camera.cy << " k1 "
        << camera.distortion[0] << " k2 " << camera.distortion[1] << "\n"
        << "desk normal " << desk.normal().transpose() << " distance " << std::abs(desk.offset()) << "\n"
        << "glove box " << box << "\n"
        << "flat hand length " << kFlatHandMm << " palm height 10\n";
  std::printf("wrote %s: boards/ (12 views, chessboard:10x7:28), desk.png (markers 0..3, 60 mm), glove.png, "
              "glove-labels.png, flat-hand/ (4 frames, a %.0f mm hand flat on the desk), truth.txt\nglove box %s\n", out.c_str(), static_cast<double>(kFlatHandMm), box.c_str());
  return 0;
}

}  // namespace chromocap::cli
