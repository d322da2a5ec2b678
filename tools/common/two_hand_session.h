// A two-hand tracking session (issue 11): the first hand's Session (session.h: its database,
// garment, model, the colour model both gloves share, white balance) plus the second hand's
// database, garment and model, and the MultiHandTracker over both.
#pragma once

#include "session.h"

#include "chromocap/multi_hand_tracker.h"

#include <memory>
#include <string>

namespace chromocap::eval {

struct TwoHandSessionOptions {
  SessionOptions first;          // hand 0's database and garment; colours, profile, tracker
  std::string secondDatabase;    // required: built with the other side (db build --hand)
  std::string secondGarment;     // empty: <data>/garments/glove20-right.garment
  MultiHandConfig multi;
};

struct TwoHandSession {
  std::unique_ptr<Session> first;
  platform::DatabaseFile secondDatabase;
  Garment secondGarment;
  HandModel secondModel;
  std::unique_ptr<MultiHandTracker> tracker;

  const HandModel& model(int hand) const { return hand == 0 ? first->model : secondModel; }
  const Garment& garment(int hand) const { return hand == 0 ? first->garment : secondGarment; }
};

std::string defaultSecondGarmentPath();  // <data>/garments/glove20-right.garment

// Errors name the file or field at fault: the second database built for another garment than
// the second garment file, both databases of one side, garments that colour every patch alike.
Result<std::unique_ptr<TwoHandSession>> openTwoHandSession(const TwoHandSessionOptions& options);

}  // namespace chromocap::eval
