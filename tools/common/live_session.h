// The live tracking seam (issue 11): what `chromocap track` and chromocapd both run, whatever
// the garment. The session's mode follows from its garment file(s) and sources:
//
//   garment kind   second database   second source   mode
//   hand           -                 -               kOneHand    (Tracker)
//   hand           yes               -               kTwoHands   (MultiHandTracker, docs/TWO_HANDS.md)
//   hand           -                 yes             kStereoHand (StereoTracker, docs/STEREO.md)
//   body           -                 yes             kBody       (BodyTracker, docs/BODY.md)
//
// Anything else is refused with the key at fault named (a body garment with one source, two
// gloves with two cameras, a stereo mode without the profile's stereo extrinsics, ...).
// Each mode is one implementation of LiveSession: "track this frame or frame pair, emit N
// poses". The callers (the track command, the appliance's pipeline) never branch on the mode
// to track; they only open the sources views() asks for and hand the frames over.
#pragma once

#include "session.h"

#include "chromocap/body_model.h"
#include "chromocap/body_rig.h"
#include "chromocap/body_tracker.h"
#include "chromocap/multi_hand_tracker.h"
#include "chromocap/platform/mapped_file.h"
#include "chromocap/profile.h"
#include "chromocap/stereo_tracker.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace chromocap::eval {

enum class LiveMode { kOneHand, kTwoHands, kStereoHand, kBody };
const char* toString(LiveMode mode);  // "one hand", "two hands", "one hand, two cameras", "body"

// How the caller spells each setting, for the error messages: the command line's options or
// the appliance's configuration keys.
struct LiveKeys {
  std::string database = "--db", garment = "--garment", database2 = "--db2", garment2 = "--garment2",
              source2 = "--source2", profile = "--profile";
};

struct LiveOptions {
  SessionOptions session;     // the first (or only) database and garment; colours, profile, tracker
  std::string database2;      // a second glove's database: two hands
  std::string garment2;       // its garment (empty: <data>/garments/glove20-right.garment)
  bool secondSource = false;  // a second camera is given
  // The sources are the built-in simulators: without a profile stereo statement the rig is the
  // simulator's (convergentStereoRig for a hand, standardStereoRig for the body).
  bool simulatedSources = false;
  MultiHandConfig multi;
  int stereoRounds = 2;           // StereoTrackerConfig::rounds
  bool compensateOffset = true;   // StereoTrackerConfig::compensateOffset
  BodyTrackerConfig body;         // view1Lead follows the pairing's offsets (running median)
  double framePeriodSeconds = 1.0 / 30.0;  // the body's lead is the offset in frame periods
  LiveKeys keys;
};

// What one frame (or frame pair) gave: `hands` poses (hand modes), or the body.
struct LivePoses {
  int hands = 0;
  std::array<TrackedPose, kMaxHands> hand{};
  bool isBody = false;
  BodyTrackResult body;
  float bodyView1Lead = 0.0f;  // the lead the body was tracked with (frame periods; docs/BODY.md)
  std::uint64_t frame = 0, timestampNs = 0;  // camera 1's
  std::int64_t offsetNs = 0;                 // camera 2 - camera 1 (0 with one camera)
};

// What the built-in simulators need to render this session's garments (live_sim_sources.h).
struct LiveScene {
  LiveMode mode = LiveMode::kOneHand;
  std::array<const HandModel*, kMaxHands> hands{};
  std::array<const Garment*, kMaxHands> handGarments{};
  CameraIntrinsics camera;
  StereoCamera handRig;          // kStereoHand
  const BodyModel* body = nullptr;
  const Garment* bodyGarment = nullptr;
  StereoRig bodyRig;             // kBody
};

class LiveSession {
 public:
  virtual ~LiveSession() = default;
  virtual LiveMode mode() const = 0;
  int views() const { return mode() == LiveMode::kStereoHand || mode() == LiveMode::kBody ? 2 : 1; }
  // frames.size() == views(): camera 1's frame, then camera 2's, taken offsetNs apart (b - a,
  // platform/capture/frame_pairing.h). The first call matches the camera model(s) to the
  // sources' size (a one-hand session rescales, as matchCameraToSource; the others need the
  // size they were built for); an error names the source. `names` are the sources' names.
  virtual Status track(std::span<const Frame> frames, std::int64_t offsetNs, std::span<const std::string> names,
                       LivePoses& out) = 0;
  virtual void reset() = 0;  // a new sequence
  // Camera 1's stage times of the last frame (the hand modes; zero for the body).
  virtual StageTimes stageTimes() const = 0;
  // The mapped databases (one or two), checked by the appliance before every frame.
  virtual std::array<const platform::MappedFile*, 2> databases() const = 0;
  virtual LiveScene scene() const = 0;
};

// Opens the session `options` describe (see the table above); errors name the key, file or
// field at fault.
Result<std::unique_ptr<LiveSession>> openLiveSession(const LiveOptions& options);

// Which mode the options ask for, and why not when they ask for none: the first garment file
// is read to learn its kind.
Result<LiveMode> chooseLiveMode(const LiveOptions& options);

// The modes (live_hand_modes.cpp, live_body_mode.cpp).
Result<std::unique_ptr<LiveSession>> openOneHand(const LiveOptions& options);
Result<std::unique_ptr<LiveSession>> openTwoHands(const LiveOptions& options);
Result<std::unique_ptr<LiveSession>> openStereoHand(const LiveOptions& options);
Result<std::unique_ptr<LiveSession>> openBody(const LiveOptions& options);

// The body's colour model fitted on simulated frames of the shirt under plain white light
// (§5.2's labelled initialisation; the glove's is colour_calibration.h).
Result<ColourModel> fitBodyColourModelFromSimulation(const BodyModel& model, const Garment& garment);

}  // namespace chromocap::eval
