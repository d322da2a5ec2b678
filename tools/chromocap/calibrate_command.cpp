// chromocap calibrate: the camera (intrinsics, distortion), a second camera (stereo), the desk
// plane and the hand length (§6.1.1), each written into one calibration profile; and printable
// boards and desk markers.
#include "commands.h"

#include "board.h"
#include "board_capture.h"
#include "calibrate_hand.h"
#include "calibrate_simulate.h"
#include "camera_calibration.h"
#include "desk_plane.h"
#include "profile_file.h"
#include "stereo_calibration.h"

#include "chromocap/platform/capture/frame_source_factory.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace chromocap::cli {
namespace {

namespace fs = std::filesystem;

int fail(const std::string& what, const std::string& message, int code) {
  std::cerr << "chromocap calibrate " << what << ": " << message << "\n";
  return code;
}

// Every PNG/JPEG/BMP in `dir`, sorted by name (pairs of stereo folders match by order).
Result<std::vector<calib::NamedImage>> readFolder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Result<std::vector<calib::NamedImage>>::error(dir + ": not a folder");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) return Result<std::vector<calib::NamedImage>>::error(dir + ": no PNG, JPEG or BMP images");
  std::vector<calib::NamedImage> images;
  for (const fs::path& f : files) {
    cv::Mat image = cv::imread(f.string(), cv::IMREAD_COLOR);
    if (image.empty()) return Result<std::vector<calib::NamedImage>>::error(f.string() + ": cannot be decoded");
    images.push_back({f.string(), image});
  }
  return images;
}

// A profile to update: the existing file, or a new one.
Result<CalibrationProfile> profileToUpdate(const std::string& path, bool mustExist) {
  if (fs::exists(path)) return eval::loadProfile(path);
  if (mustExist) return Result<CalibrationProfile>::error(path + ": no such profile (run 'chromocap calibrate camera' first)");
  return CalibrationProfile{};
}

// "a,b;c,d;..." -> points.
Result<std::vector<Vec2d>> parsePoints(const std::string& option, const std::string& text) {
  std::vector<Vec2d> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t comma = item.find(',');
    double x = 0, y = 0;
    const auto px = std::from_chars(item.data(), item.data() + (comma == std::string::npos ? item.size() : comma), x);
    const bool okX = comma != std::string::npos && px.ec == std::errc() && px.ptr == item.data() + comma;
    const auto py = okX ? std::from_chars(item.data() + comma + 1, item.data() + item.size(), y) : px;
    if (!okX || py.ec != std::errc() || py.ptr != item.data() + item.size()) {
      return Result<std::vector<Vec2d>>::error(option + ": '" + item + "' is not x,y");
    }
    out.emplace_back(x, y);
    start = end + 1;
  }
  return out;
}

struct CameraArgs {
  std::string images, source, board = "chessboard:9x6:25", profile, corners;
  calib::BoardCaptureOptions capture;
};

// The board views: every image of --images, or distinct views grabbed from --source.
Result<std::vector<calib::NamedImage>> cameraViews(const CameraArgs& a, const calib::BoardSpec& board) {
  if (a.images.empty() == a.source.empty())
    return Result<std::vector<calib::NamedImage>>::error("give either --images DIR or --source URI");
  if (!a.images.empty()) return readFolder(a.images);
  Result<std::unique_ptr<FrameSource>> source = platform::openFrameSource(a.source);
  if (!source) return source.status();
  std::printf("grabbing up to %d distinct views of the board from %s (%.0f s at most)\n", a.capture.boards,
              (*source)->name().c_str(), a.capture.timeoutSeconds);
  Result<calib::BoardCapture> captured = calib::captureBoards(
      **source, board, a.capture, [](const std::string& line) { std::printf("  %s\n", line.c_str()), std::fflush(stdout); });
  if (!captured) return captured.status();
  std::printf("%zu views from %d frames (%d near-duplicates skipped, %d without the board)%s\n", captured->views.size(),
              captured->frames, captured->duplicates, captured->withoutBoard, captured->timedOut ? "; time is up" : "");
  return std::move(captured->views);
}

int runCamera(const CameraArgs& a) {
  Result<calib::BoardSpec> board = calib::parseBoardSpec(a.board);
  if (!board) return fail("camera", board.message(), 2);
  Result<std::vector<calib::NamedImage>> images = cameraViews(a, *board);
  if (!images) return fail("camera", images.message(), a.source.empty() ? 2 : 1);
  Result<calib::CameraCalibration> cal = calib::calibrateCamera(*images, *board);
  if (!cal) return fail("camera", cal.message(), 1);
  for (std::size_t i = 0; i < cal->used.size(); ++i) std::printf("  %s: %.3f px\n", cal->used[i].c_str(), cal->viewRms[i]);
  for (const std::string& r : cal->rejected) std::printf("  %s: board not found, skipped\n", r.c_str());
  const CameraIntrinsics& c = cal->camera;
  std::printf("camera %dx%d fx %.2f fy %.2f cx %.2f cy %.2f; distortion %.4f %.4f %.5f %.5f %.4f\n", c.width, c.height,
              c.fx, c.fy, c.cx, c.cy, c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3], c.distortion[4]);
  std::printf("RMS reprojection error %.3f px over %zu images\n", cal->rmsError, cal->used.size());
  Result<CalibrationProfile> profile = profileToUpdate(a.profile, false);
  if (!profile) return fail("camera", profile.message(), 2);
  profile->camera = c;
  profile->reprojectionRms = cal->rmsError;
  if (Status s = eval::saveProfile(a.profile, *profile); !s) return fail("camera", s.message(), 1);
  std::printf("wrote %s\n", a.profile.c_str());
  if (!a.corners.empty()) {
    // The first used image with its corners: what the calibration saw.
    const auto it = std::find_if(images->begin(), images->end(), [&](const auto& n) { return n.name == cal->used.front(); });
    cv::Mat picture = it->image.clone();
    if (std::optional<calib::BoardView> v = calib::detectBoard(calib::toGrey(it->image), *board)) {
      for (const cv::Point2f& p : v->pixels) cv::circle(picture, p, 3, cv::Scalar(0, 0, 255), -1, cv::LINE_AA);
    }
    if (!cv::imwrite(a.corners, picture)) return fail("camera", a.corners + ": cannot be written", 1);
    std::printf("wrote %s\n", a.corners.c_str());
  }
  return 0;
}

struct StereoArgs {
  std::string images, secondImages, board = "chessboard:9x6:25", profile, secondProfile;
};

int runStereo(const StereoArgs& a) {
  Result<calib::BoardSpec> board = calib::parseBoardSpec(a.board);
  if (!board) return fail("stereo", board.message(), 2);
  Result<CalibrationProfile> first = profileToUpdate(a.profile, true);
  if (!first) return fail("stereo", first.message(), 2);
  Result<CalibrationProfile> second = eval::loadProfile(a.secondProfile);
  if (!second) return fail("stereo", second.message(), 2);
  Result<std::vector<calib::NamedImage>> one = readFolder(a.images);
  if (!one) return fail("stereo", one.message(), 2);
  Result<std::vector<calib::NamedImage>> two = readFolder(a.secondImages);
  if (!two) return fail("stereo", two.message(), 2);
  Result<StereoCamera> stereo = calib::calibrateStereo(*one, *two, *board, first->camera, second->camera);
  if (!stereo) return fail("stereo", stereo.message(), 1);
  std::printf("camera 2 from camera 1: t = (%.1f %.1f %.1f) mm, baseline %.1f mm, RMS %.3f px\n", stereo->translation.x(),
              stereo->translation.y(), stereo->translation.z(), stereo->translation.norm(), stereo->rmsError);
  first->stereo = *stereo;
  if (Status s = eval::saveProfile(a.profile, *first); !s) return fail("stereo", s.message(), 1);
  std::printf("wrote %s\n", a.profile.c_str());
  return 0;
}

struct DeskArgs {
  std::string profile, image, points, deskPoints;
  double markerMm = 60.0;
  std::string markerCentres = "0,0;300,0;300,200;0,200";
};

int runDesk(const DeskArgs& a) {
  Result<CalibrationProfile> profile = profileToUpdate(a.profile, true);
  if (!profile) return fail("desk", profile.message(), 2);
  Result<DeskPlane> desk = Result<DeskPlane>::error("give --image (four ArUco markers) or --points");
  if (!a.points.empty()) {
    Result<std::vector<Vec2d>> pixels = parsePoints("--points", a.points);
    if (!pixels) return fail("desk", pixels.message(), 2);
    std::vector<Vec2d> deskPoints;
    if (a.deskPoints.empty()) {
      const auto letter = calib::letterPaperCorners();
      deskPoints.assign(letter.begin(), letter.end());
    } else {
      Result<std::vector<Vec2d>> d = parsePoints("--desk-points", a.deskPoints);
      if (!d) return fail("desk", d.message(), 2);
      deskPoints = *d;
    }
    desk = calib::deskFromPoints(profile->camera, *pixels, deskPoints);
  } else if (!a.image.empty()) {
    calib::MarkerLayout layout;
    layout.markerMm = a.markerMm;
    Result<std::vector<Vec2d>> centres = parsePoints("--marker-centres", a.markerCentres);
    if (!centres) return fail("desk", centres.message(), 2);
    if (centres->size() != 4) return fail("desk", "--marker-centres: four x,y centres (ids 0..3)", 2);
    std::copy(centres->begin(), centres->end(), layout.centres.begin());
    cv::Mat image = cv::imread(a.image, cv::IMREAD_COLOR);
    if (image.empty()) return fail("desk", a.image + ": cannot be read", 2);
    if (image.cols != profile->camera.width || image.rows != profile->camera.height) {
      return fail("desk", a.image + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                              " but the profile's camera is " + std::to_string(profile->camera.width) + "x" +
                              std::to_string(profile->camera.height), 2);
    }
    desk = calib::deskFromMarkers(image, profile->camera, layout);
    if (!desk) desk = Result<DeskPlane>::error(a.image + ": " + desk.message());
  }
  if (!desk) return fail("desk", desk.message(), 1);
  const Vec3d n = desk->normal();
  std::printf("desk: normal (%.3f %.3f %.3f), %.1f mm from the camera\n", n.x(), n.y(), n.z(), std::abs(desk->offset()));
  profile->desk = *desk;
  if (Status s = eval::saveProfile(a.profile, *profile); !s) return fail("desk", s.message(), 1);
  std::printf("wrote %s\n", a.profile.c_str());
  return 0;
}

struct PrintArgs {
  std::string board = "chessboard:9x6:25", output, markersOutput;
  int pxPerSquare = 100;
};

int runPrint(const PrintArgs& a) {
  if (!a.output.empty()) {
    Result<calib::BoardSpec> board = calib::parseBoardSpec(a.board);
    if (!board) return fail("print", board.message(), 2);
    if (!cv::imwrite(a.output, calib::BoardPattern(*board).printable(a.pxPerSquare))) {
      return fail("print", a.output + ": cannot be written", 1);
    }
    std::printf("wrote %s: print at %d px per %.1f mm square\n", a.output.c_str(), a.pxPerSquare, board->squareMm);
  }
  if (!a.markersOutput.empty()) {
    const calib::MarkerPattern markers{calib::MarkerLayout{}};
    for (int id = 0; id < 4; ++id) {
      const std::string path = a.markersOutput + "-" + std::to_string(id) + ".png";
      if (!cv::imwrite(path, markers.printable(id, 3 * a.pxPerSquare))) return fail("print", path + ": cannot be written", 1);
      std::printf("wrote %s (ArUco DICT_4X4_50 id %d)\n", path.c_str(), id);
    }
  }
  return 0;
}

}  // namespace

void addCalibrateCommand(CLI::App& app, int& exitCode) {
  CLI::App* cal = app.add_subcommand("calibrate", "Camera, stereo, desk and hand calibration into one profile (§6.1.1)");
  cal->require_subcommand(1);

  auto cam = std::make_shared<CameraArgs>();
  CLI::App* c = cal->add_subcommand("camera", "Intrinsics and distortion from board images: a folder, or a camera\n"
                                              "or any other source (OpenCV)");
  c->add_option("--images", cam->images, "Folder of PNG/JPEG images of the board (every one is used)");
  c->add_option("--source", cam->source,
                "Frames to grab distinct board views from: v4l2:/dev/videoN, libcamera:<id>, folder:, recording:, video:");
  c->add_option("--boards", cam->capture.boards, "--source: distinct views to collect")->capture_default_str();
  c->add_option("--timeout", cam->capture.timeoutSeconds, "--source: seconds at most")->capture_default_str();
  c->add_option("--min-shift", cam->capture.minShiftPx,
                "--source: a view whose corners moved less than this (mean, px) from an earlier one is skipped")
      ->capture_default_str();
  c->add_option("--board", cam->board, "chessboard:<X>x<Y>:<square mm> or charuco:<X>x<Y>:<square mm>:<marker mm> (squares)")
      ->capture_default_str();
  c->add_option("-o,--profile", cam->profile, "Profile to write (updated when it exists)")->required();
  c->add_option("--corners", cam->corners, "Image file: the first view with its detected corners");
  c->callback([cam, &exitCode] { exitCode = runCamera(*cam); });

  auto st = std::make_shared<StereoArgs>();
  CLI::App* s = cal->add_subcommand("stereo", "Pose of a second camera from pairs of simultaneous board images");
  s->add_option("--images", st->images, "Camera 1's images (sorted by name; pairs by order)")->required();
  s->add_option("--second-images", st->secondImages, "Camera 2's images")->required();
  s->add_option("--board", st->board, "Board, as for 'calibrate camera'")->capture_default_str();
  s->add_option("--profile", st->profile, "Camera 1's profile (the stereo result is written into it)")->required();
  s->add_option("--second-profile", st->secondProfile, "Camera 2's profile (its intrinsics)")->required();
  s->callback([st, &exitCode] { exitCode = runStereo(*st); });

  auto dk = std::make_shared<DeskArgs>();
  CLI::App* d = cal->add_subcommand("desk", "Desk plane from four ArUco markers in an image, or four given points");
  d->add_option("--profile", dk->profile, "Profile (with the camera calibrated) to write the desk into")->required();
  d->add_option("--image", dk->image, "Image with ArUco markers 0..3 (DICT_4X4_50) on the desk");
  d->add_option("--marker-mm", dk->markerMm, "Printed marker side, mm")->capture_default_str();
  d->add_option("--marker-centres", dk->markerCentres, "Marker centres on the desk, mm: x,y;x,y;x,y;x,y (ids 0..3)")
      ->capture_default_str();
  d->add_option("--points", dk->points, "Image points u,v;u,v;... (pixels), e.g. the corners of a sheet of paper");
  d->add_option("--desk-points", dk->deskPoints, "Their desk positions x,y;... mm (default: US letter corners)");
  d->callback([dk, &exitCode] { exitCode = runDesk(*dk); });

  auto hd = std::make_shared<HandArgs>();
  CLI::App* h = cal->add_subcommand("hand", "Hand length (wrist crease to middle fingertip): measured (--length), or\n"
                                            "found from the hand lying flat on the desk (--auto, §6.1.1)");
  h->add_option("--profile", hd->profile, "Profile (with camera and desk) to write the hand length into")->required();
  h->add_option("--length", hd->lengthMm, "Hand length, mm (170..290)");
  h->add_flag("--auto", hd->automatic, "Try twelve sizes 170..290 mm; keep the one tracked 10 mm above the desk");
  h->add_option("--db", hd->session.database, "--auto: pose database (any hand length)");
  h->add_option("--garment", hd->session.garment, "--auto: garment file (default: deploy/garments/glove20.garment)");
  h->add_option("--colours", hd->session.colours, "--auto: colour model file (default: the profile's)");
  h->add_option("--ik", hd->session.ikCovariances, "--auto: IK covariances file (default: the shipped one)");
  h->add_option("--frames", hd->frames, "--auto: frames of the flat hand to track")->capture_default_str();
  h->add_option("--timeout-ms", hd->timeoutMs, "--auto: a source silent this long has failed")->capture_default_str();
  h->add_option("source", hd->source, "--auto: folder:<dir>, recording:<file>, video:<file>, v4l2:/dev/videoN, libcamera:<id>");
  h->callback([hd, &exitCode] { exitCode = runHand(*hd); });

  auto pr = std::make_shared<PrintArgs>();
  CLI::App* p = cal->add_subcommand("print", "Printable board and desk-marker images");
  p->add_option("--board", pr->board, "Board, as for 'calibrate camera'")->capture_default_str();
  p->add_option("-o,--output", pr->output, "Board image to write");
  p->add_option("--markers", pr->markersOutput, "Prefix of the four marker images (<prefix>-<id>.png)");
  p->add_option("--px-per-square", pr->pxPerSquare, "Pixels per board square")->capture_default_str();
  p->callback([pr, &exitCode] { exitCode = runPrint(*pr); });

  auto simOut = std::make_shared<std::string>();
  CLI::App* sim = cal->add_subcommand("simulate", "Simulated calibration inputs with known truth (board views, desk\n"
                                                  "markers, the glove under tungsten light with its labels)");
  sim->add_option("-o,--output", *simOut, "Folder to write")->required();
  sim->callback([simOut, &exitCode] { exitCode = runCalibrateSimulate(*simOut); });
}

}  // namespace chromocap::cli
