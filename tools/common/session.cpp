#include "session.h"

#include "assets.h"
#include "colour_calibration.h"
#include "profile_file.h"

#include "chromocap/profile.h"

#include <cmath>
#include <cstdio>

namespace chromocap::eval {

Result<std::unique_ptr<Session>> openSession(const SessionOptions& options) {
  if (options.database.empty()) return Status::error("--db: a database file is required");
  Result<platform::DatabaseFile> db = platform::openDatabase(options.database, Verify::Full);
  if (!db) return db.status();
  const std::string garmentPath = options.garment.empty() ? defaultGarmentPath() : options.garment;
  Result<Garment> garment = loadGarment(garmentPath);
  if (!garment) return garment.status();
  if (garment->kind != GarmentKind::kHand)
    return Status::error(garmentPath + ": garment '" + garment->name + "' is a " + toString(garment->kind) +
                         " garment; the hand tracker needs a glove (the upper body: 'chromocap body evaluate "
                         "--db <body database> --garment " + garmentPath + "', docs/BODY.md)");
  const DatabaseMetadata& meta = db->view().metadata();
  if (meta.garmentTableHash != garmentTableHash(garment->patchColour))
    return Status::error(options.database + ": built for garment '" + meta.garmentName +
                         "', whose patch colours differ from " + garmentPath);
  Result<std::optional<SessionProfile>> profile = loadSessionProfile(options.profile);
  if (!profile) return profile.status();
  const SessionProfile* p = profile->has_value() ? &**profile : nullptr;
  const bool otherHand = p && p->handLengthMm && std::abs(*p->handLengthMm - meta.handLengthMm) > kHandLengthToleranceMm;
  if (otherHand && !options.scaleHand)
    return Status::error(options.profile + ": hand length " + std::to_string(*p->handLengthMm) + " mm, but " +
                         options.database + " was built for " + std::to_string(meta.handLengthMm) +
                         " mm (chromocap db build --hand-length, or --scale-hand to track it with this database)");
  HandModel model = HandModel::create(otherHand ? *p->handLengthMm : meta.handLengthMm, meta.handSide);
  Result<ColourModel> colours = !options.colours.empty() ? loadColourModel(options.colours)
                                : p && p->colours        ? Result<ColourModel>(*p->colours)
                                                         : fitColourModelFromSimulation(model, *garment);
  if (!colours) return colours.status();

  auto session = std::unique_ptr<Session>(new Session{std::move(db.value()), std::move(garment.value()),
                                                      std::move(model), colours.value(), {}, nullptr, std::nullopt, false});
  TrackerConfig config = options.tracker;
  const std::string ikPath = options.ikCovariances.empty() ? defaultIkCovariancesPath() : options.ikCovariances;
  if (!ikPath.empty()) {
    Result<std::string> text = readTextFile(ikPath);
    if (!text) return text.status();
    Result<IkCovariances> c = parseIkCovariances(*text, ikPath);
    if (!c) return c.status();
    config.ikCovariances = c.value();
  }
  if (p && p->whiteBalance) session->whiteBalance = *p->whiteBalance;  // §5.2: from the first frame
  if (Status s = rebuildTracker(*session, config, p ? p->camera : options.camera); !s) return s;
  return session;
}

Status matchCameraToSource(Session& session, const Frame& frame, const std::string& sourceName) {
  const CameraIntrinsics& camera = session.tracker->camera();
  const int w = frame.image.width, h = frame.image.height;
  const bool first = !session.cameraMatched;
  session.cameraMatched = true;
  if (w == camera.width && h == camera.height) return Status::ok();
  const std::string sizes = std::to_string(w) + "x" + std::to_string(h) + ", but the tracker's camera model is " +
                            std::to_string(camera.width) + "x" + std::to_string(camera.height);
  if (!first)
    return Status::error(sourceName + ": frame " + std::to_string(frame.sequence) + " is " + sizes +
                         " (the source changed its format mid-stream)");
  // Same aspect ratio (within 2%): the same camera at another resolution (profile.h).
  Result<CameraIntrinsics> scaled = cameraForSource(camera, w, h);
  if (!scaled) return Status::error(sourceName + ": " + scaled.message());
  std::fprintf(stderr, "chromocap: %s delivers %s: scaling the camera model to the source's format\n",
               sourceName.c_str(), sizes.c_str());
  return rebuildTracker(session, session.tracker->config(), scaled.value());
}

Status rebuildTracker(Session& session, const TrackerConfig& config, const CameraIntrinsics& camera) {
  Result<std::unique_ptr<Tracker>> tracker = Tracker::create(
      config, session.database.view(), session.model, session.colours, session.garment, camera,
      &session.clock);
  if (!tracker) return tracker.status();
  session.tracker = std::move(tracker.value());
  if (session.whiteBalance) session.tracker->setWhiteBalance(*session.whiteBalance);
  return Status::ok();
}

}  // namespace chromocap::eval
