#include "calibrate_hand.h"

#include "hand_size.h"
#include "profile_file.h"

#include "chromocap/platform/capture/frame_source_factory.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

namespace chromocap::cli {
namespace {

int fail(const std::string& message, int code) {
  std::cerr << "chromocap calibrate hand: " << message << "\n";
  return code;
}

RgbImage copyOf(const RgbImageView& view) {
  RgbImage out(view.width, view.height);
  for (int y = 0; y < view.height; ++y)
    std::memcpy(out.pixel(0, y), view.row(y), static_cast<std::size_t>(3 * view.width));
  return out;
}

// Up to `count` frames from the source, each checked against the session's camera.
Result<std::vector<RgbImage>> grabFrames(const HandArgs& a, eval::Session& session) {
  Result<std::unique_ptr<FrameSource>> opened = platform::openFrameSource(a.source);
  if (!opened) return opened.status();
  FrameSource& source = **opened;
  std::vector<RgbImage> frames;
  Frame frame;
  while (static_cast<int>(frames.size()) < a.frames) {
    const int rc = source.next(frame, a.timeoutMs);
    if (rc == kErrEndOfStream) break;
    if (rc == kErrAgain)
      return Status::error(source.name() + ": no frame within " + std::to_string(a.timeoutMs) + " ms (" +
                           std::to_string(frames.size()) + " of " + std::to_string(a.frames) + " received)");
    if (rc != 0) return Status::error(source.name() + ": " + source.lastError());
    if (Status s = eval::matchCameraToSource(session, frame, source.name()); !s) return s;
    frames.push_back(copyOf(frame.image));
  }
  if (frames.empty()) return Status::error(source.name() + ": no frames (an empty folder or recording?)");
  return frames;
}

int runHandAuto(const HandArgs& a) {
  Result<CalibrationProfile> profile = eval::loadProfile(a.profile);
  if (!profile) return fail(profile.message(), 2);
  if (!profile->desk) return fail(a.profile + ": no desk plane (run 'chromocap calibrate desk' first)", 2);
  if (a.frames < 1) return fail("--frames " + std::to_string(a.frames) + ": at least one frame", 2);
  eval::SessionOptions options = a.session;
  options.profile = a.profile;
  options.scaleHand = true;  // the length stored there is what is being replaced
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(options);
  if (!session) return fail(session.message(), 2);
  eval::Session& s = **session;
  Result<std::vector<RgbImage>> frames = grabFrames(a, s);
  if (!frames) return fail(frames.message(), 1);

  calib::HandSizeTracking tracking;
  tracking.database = &s.database.view();
  tracking.garment = &s.garment;
  tracking.colours = &s.colours;
  tracking.camera = s.tracker->camera();
  tracking.config = s.tracker->config();
  tracking.whiteBalance = s.whiteBalance;
  const calib::HandSizeSearch search;
  Result<calib::HandSizeEstimate> estimate = calib::estimateHandSize(*frames, a.source, *profile->desk, tracking, search);
  if (!estimate) return fail(estimate.message(), 1);

  std::printf("%zu frames of %s, database built for a %.0f mm hand\n", frames->size(), a.source.c_str(),
              static_cast<double>(s.database.view().metadata().handLengthMm));
  std::printf("  length mm   found   palm height mm: median  spread   (tracker's own IK)\n");
  for (const calib::HandSizeTrial& t : estimate->trials) {
    if (t.framesFound == 0) {
      std::printf("  %9.1f   %5d   -\n", static_cast<double>(t.lengthMm), t.framesFound);
      continue;
    }
    const char* note = t.lengthMm == estimate->lengthMm ? "   <- nearest" : (t.usable ? "" : "   (too few frames)");
    std::printf("  %9.1f   %5d   %21.1f  %6.1f   (%7.1f)%s\n", static_cast<double>(t.lengthMm), t.framesFound,
                t.palmHeightMm, t.spreadMm, t.trackerHeightMm, note);
  }
  profile->handLengthMm = estimate->lengthMm;
  if (Status st = eval::saveProfile(a.profile, *profile); !st) return fail(st.message(), 1);
  std::printf("hand length %.1f mm (palm %.0f mm above the desk) written to %s\n", static_cast<double>(estimate->lengthMm),
              static_cast<double>(search.targetHeightMm), a.profile.c_str());
  return 0;
}

int runHandMeasured(const HandArgs& a) {
  Result<CalibrationProfile> profile = eval::loadProfile(a.profile);
  if (!profile) return fail(profile.message(), 2);
  if (!(a.lengthMm >= 170.0f && a.lengthMm <= 290.0f)) {
    return fail("--length " + std::to_string(a.lengthMm) + ": expected 170..290 mm (§6.1.1's range)", 2);
  }
  profile->handLengthMm = a.lengthMm;
  if (Status s = eval::saveProfile(a.profile, *profile); !s) return fail(s.message(), 1);
  std::printf("hand length %.1f mm; build the pose database for it: chromocap db build --hand-length %.0f\n",
              static_cast<double>(a.lengthMm), static_cast<double>(a.lengthMm));
  return 0;
}

}  // namespace

int runHand(const HandArgs& a) {
  if (!std::filesystem::exists(a.profile))
    return fail(a.profile + ": no such profile (run 'chromocap calibrate camera' first)", 2);
  if (a.automatic == (a.lengthMm != 0.0f)) return fail("give either --length MM or --auto (with --db and a source)", 2);
  if (!a.automatic) return runHandMeasured(a);
  if (a.session.database.empty() || a.source.empty())
    return fail("--auto needs --db DB and a source of the flat hand (folder:, recording:, v4l2:...)", 2);
  return runHandAuto(a);
}

}  // namespace chromocap::cli
