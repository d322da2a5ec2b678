#include "two_hand_session.h"

#include "assets.h"

#include <cmath>

namespace chromocap::eval {

std::string defaultSecondGarmentPath() { return dataDirectory() + "/garments/glove20-right.garment"; }

Result<std::unique_ptr<TwoHandSession>> openTwoHandSession(const TwoHandSessionOptions& options) {
  if (options.secondDatabase.empty()) return Status::error("--db2: the second hand's database is required with --hands 2");
  Result<std::unique_ptr<Session>> first = openSession(options.first);
  if (!first) return first.status();
  Result<platform::DatabaseFile> db = platform::openDatabase(options.secondDatabase, Verify::Full);
  if (!db) return db.status();
  const std::string garmentPath = options.secondGarment.empty() ? defaultSecondGarmentPath() : options.secondGarment;
  Result<Garment> garment = loadGarment(garmentPath);
  if (!garment) return garment.status();
  const DatabaseMetadata& meta = db->view().metadata();
  if (meta.garmentTableHash != garmentTableHash(garment->patchColour))
    return Status::error(options.secondDatabase + ": built for garment '" + meta.garmentName +
                         "', whose patch colours differ from " + garmentPath);
  const Session& s = **first;
  if (garment->patchColour == s.garment.patchColour)
    return Status::error(garmentPath + ": colours every patch as the first hand's garment does; the two gloves "
                         "cannot be told apart (chromocap garment twin designs one that differs)");
  if (meta.handSide == s.database.view().metadata().handSide)
    return Status::error(options.secondDatabase + ": built for the " + std::string(toString(meta.handSide)) +
                         " hand, as " + options.first.database + " is (chromocap db build --hand)");
  // The second hand is scaled as the first: the profile's hand length, when there is one.
  const float length = s.model.handLengthMm();
  auto t = std::unique_ptr<TwoHandSession>(new TwoHandSession{
      std::move(first.value()), std::move(db.value()), std::move(garment.value()),
      HandModel::create(length, meta.handSide), nullptr});
  const HandSetup hands[2] = {{&t->first->database.view(), &t->first->model, &t->first->garment},
                              {&t->secondDatabase.view(), &t->secondModel, &t->secondGarment}};
  Result<std::unique_ptr<MultiHandTracker>> tracker = MultiHandTracker::create(
      t->first->tracker->config(), options.multi, hands, t->first->colours, t->first->tracker->camera(),
      &t->first->clock);
  if (!tracker) return tracker.status();
  t->tracker = std::move(tracker.value());
  if (t->first->whiteBalance) t->tracker->setWhiteBalance(*t->first->whiteBalance);
  return t;
}

}  // namespace chromocap::eval
