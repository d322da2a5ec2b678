#include "session.h"

#include "assets.h"
#include "colour_calibration.h"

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
  Result<ColourModel> colours = options.colours.empty()
                                    ? fitColourModelFromSimulation(model, *garment)
                                    : loadColourModel(options.colours);
  if (!colours) return colours.status();

  auto session = std::unique_ptr<Session>(new Session{std::move(db.value()), std::move(garment.value()),
                                                      std::move(model), colours.value(), {}, nullptr});
  Result<std::unique_ptr<Tracker>> tracker =
      Tracker::create(options.tracker, session->database.view(), session->model, session->colours,
                      options.camera, &session->clock);
  if (!tracker) return tracker.status();
  session->tracker = std::move(tracker.value());
  return session;
}

}  // namespace chromocap::eval
