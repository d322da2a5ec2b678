#include "session.h"

#include "assets.h"
#include "colour_calibration.h"
#include "profile_file.h"

#include <cmath>

namespace chromocap::eval {

Result<std::unique_ptr<Session>> openSession(const SessionOptions& options) {
  if (options.database.empty()) return Status::error("--db: a database file is required");
  Result<platform::DatabaseFile> db = platform::openDatabase(options.database, Verify::Full);
  if (!db) return db.status();
  const std::string garmentPath = options.garment.empty() ? defaultGarmentPath() : options.garment;
  Result<Garment> garment = loadGarment(garmentPath);
  if (!garment) return garment.status();
  const DatabaseMetadata& meta = db->view().metadata();
  if (meta.garmentTableHash != garmentTableHash(garment->patchColour))
    return Status::error(options.database + ": built for garment '" + meta.garmentName +
                         "', whose patch colours differ from " + garmentPath);
  HandModel model = HandModel::create(meta.handLengthMm);
  Result<std::optional<SessionProfile>> profile = loadSessionProfile(options.profile);
  if (!profile) return profile.status();
  const SessionProfile* p = profile->has_value() ? &**profile : nullptr;
  if (p && p->handLengthMm && std::abs(*p->handLengthMm - meta.handLengthMm) > kHandLengthToleranceMm)
    return Status::error(options.profile + ": hand length " + std::to_string(*p->handLengthMm) + " mm, but " +
                         options.database + " was built for " + std::to_string(meta.handLengthMm) +
                         " mm (chromocap db build --hand-length)");
  Result<ColourModel> colours = !options.colours.empty() ? loadColourModel(options.colours)
                                : p && p->colours        ? Result<ColourModel>(*p->colours)
                                                         : fitColourModelFromSimulation(model, *garment);
  if (!colours) return colours.status();

  auto session = std::unique_ptr<Session>(new Session{std::move(db.value()), std::move(garment.value()),
                                                      std::move(model), colours.value(), {}, nullptr});
  Result<std::unique_ptr<Tracker>> tracker =
      Tracker::create(options.tracker, session->database.view(), session->model, session->colours,
                      p ? p->camera : options.camera, &session->clock);
  if (!tracker) return tracker.status();
  session->tracker = std::move(tracker.value());
  if (p && p->whiteBalance) session->tracker->setWhiteBalance(*p->whiteBalance);  // §5.2: from the first frame
  return session;
}

}  // namespace chromocap::eval
