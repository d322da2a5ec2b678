// The appliance's configuration: a small key = value file (/etc/chromocap/chromocapd.conf on
// the device) that the command line can override. Every key is validated up front; an error
// names the file, the line and the key.
#pragma once

#include "chromocap/status.h"
#include "chromocap/tracker.h"

#include <string>
#include <string_view>
#include <vector>

namespace chromocap::firmware {

struct ApplianceConfig {
  std::string database;                 // pose database file (required)
  std::string garment;                  // empty: the default glove
  std::string colours;                  // empty: the profile's, else fitted on simulated frames
  std::string profile;                  // calibration profile (camera, colours, white balance); empty: none
  // Track the profile's hand length with a database built for another (§6.1.1; the depth
  // placement is scaled by their ratio). Off, such a profile is refused with a message.
  bool scaleHand = false;
  std::string source = "auto";          // auto: first V4L2 camera, else the synthetic sequence
  // Issue 11 (eval::LiveSession chooses the mode from these and the garment file's kind):
  std::string database2;                // a second glove's database (the other hand): two hands
  std::string garment2;                 // its garment; empty: glove20-right
  // A second camera, paired with `source` by timestamp (up to 30 ms apart): one glove in two
  // cameras (the profile's stereo extrinsics), or the body (a 'kind body' garment). With a
  // sim:NAME source it repeats sim:NAME (the simulator renders both cameras).
  std::string source2;
  std::vector<std::string> sinks;       // pose outputs (platform::openPoseSink URIs)
  std::string sequence = "medley";      // synthetic sequence when there is no camera
  int frames = 0;                       // stop after this many frames (0: run until stopped)
  int neighbours = 10;                  // k of the Eq. 4.1 blend (§4.1.4)
  // auto: the §4.2 Hamming lookup when the database has codes, else brute force.
  LookupMethod lookup = LookupMethod::Auto;
  // K of §4.2: Hamming candidates re-ranked exactly. 100 already finds the exact NN for every
  // held-out query at 100k entries (docs/figures/ch4/chapter4.md), at about 60% of K = 300's time.
  int rerank = static_cast<int>(kDefaultRerank);
  // Background subtraction for a static camera (TrackerConfig::staticCamera): on for the desk
  // appliance on its stand with glove-coloured things in view; off for a camera that moves.
  bool staticCamera = false;
  // More than one IK prior per frame (TrackerConfig::hypotheses; `hypotheses = cluster,previous`):
  // the neighbours' other rotation group and the last frame's pose. Both: 9.8 -> 7.5 mm mean
  // joint error on the 17 simulated runs for about +0.8 ms a frame (docs/RESULTS.md, issue 8
  // "session 10"); off by default, for a board with time to spare per frame.
  bool hypothesisCluster = false;
  bool hypothesisPrevious = false;
  std::string strip;                    // synthetic mode: PNG strip of truth vs estimate
  bool stripFrames = false;             // strip of whole frames instead of hand crops
  std::string overlay;                  // synthetic mode: video (.mp4/.avi) of every frame with the estimate
  // Recording (rotating_recorder.h): every captured frame to `record` (empty: off), segments
  // of at most recordMaxMb MiB (0: no limit), the newest recordKeep kept (0: all).
  std::string record;
  // A two-camera session (source2) records camera 2 too, with the same limits, to record2
  // (empty: secondCameraRecordingPath(record), rec-camera2.ccrec). Needs record.
  std::string record2;
  int recordMaxMb = 0;
  int recordKeep = 0;
  // record_codec: deflate (zlib, lossless, ~5x smaller; the default) or raw frames, which cost
  // no CPU to write or to replay.
  bool recordRaw = false;
  // Releases the frames of a recording or of the sim:NAME sequence in real time at this rate
  // (paced_source.h); 0: as fast as they come (sim:NAME then runs at its own 30 fps).
  double pace = 0;
  int statsSeconds = 0;                 // print a --stats line this often (0: never)
};

// The keys that need a new tracking session when they change: database(2), garment(2),
// colours, profile, hand scaling, the tracker settings, and whether there is a second camera
// or a simulated one (they choose the mode and the rig).
bool sameSessionSettings(const ApplianceConfig& a, const ApplianceConfig& b);

// Parses `text` (from `sourceName`) over `config`, keeping values the text does not set.
// Syntax: one `key = value` per line, '#' comments; `sink` may repeat, any other key set twice
// is an error naming the file, the line and the key.
Status parseApplianceConfig(std::string_view text, std::string_view sourceName, ApplianceConfig& config);

// "auto", "hamming" or "brute-force"; false for anything else.
bool parseLookupMethod(std::string_view text, LookupMethod& out);

}  // namespace chromocap::firmware
