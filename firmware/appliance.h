// chromocapd as a service (issue 10 points 2, 4 and 8): the tracking session, the pose sinks,
// the frame source and the recording, run by the two-thread pipeline (tracking_pipeline.h),
// and the service protocol around it:
//   - Type=notify: READY=1 once everything is open, STATUS= lines, STOPPING=1 on the way out;
//   - WatchdogSec: WATCHDOG=1 every half period, but only while both pipeline threads show
//     progress, so a hung camera wait or tracker gets the service restarted;
//   - SIGHUP: reloads the configuration. What changed is opened first, next to what runs;
//     only when all of it opened are the parts swapped (the pipeline pauses for that, a few
//     milliseconds). Sinks whose URI is unchanged — the USB gadget among them — stay open. An
//     invalid file or a part that fails to open leaves the running configuration as it was,
//     and the reason is logged;
//   - the database changing on disk (docs/ROBUSTNESS.md): truncated or written in place, it is
//     no longer tracked on (the pipeline checks it every frame and sends 'no glove'); replaced
//     (renamed over, or rewritten until it verifies again), it is reopened as SIGHUP would,
//     tried once a second while the file's identity (inode, size, mtime) keeps changing;
//   - SIGTERM / SIGINT: stops the threads, finishes the recording, sends every sink a neutral
//     ('no glove') pose, then exits 0.
#pragma once

#include "appliance_config.h"
#include "rotating_recorder.h"
#include "service_notifier.h"
#include "tracking_pipeline.h"

#include "chromocap/io.h"
#include "chromocap/status.h"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chromocap::eval {
struct Session;
class LiveSession;
}

namespace chromocap::firmware {

// The one-glove tracking session (database, garment, colours, profile, tracker) `config`
// names, for the scored demo; the error names the file or field at fault.
Result<std::unique_ptr<eval::Session>> openSessionFor(const ApplianceConfig& config);
// The live session the service runs (eval::LiveSession: one glove, two gloves, one glove in two
// cameras or the body, from the garment file and `database2` / `source2`); errors name the
// configuration key, file or field at fault. `simulated`: the sources are sim:NAME.
Result<std::unique_ptr<eval::LiveSession>> openLiveSessionFor(const ApplianceConfig& config, bool simulated);

// Reads the configuration file and applies the command line's overrides: at start and on
// every SIGHUP.
using ConfigLoader = std::function<Result<ApplianceConfig>()>;

class Appliance {
 public:
  // Opens every part of `config`; the error names the part (file, device, sink) at fault.
  static Result<std::unique_ptr<Appliance>> open(const ApplianceConfig& config);
  ~Appliance();

  // Blocks SIGTERM, SIGINT and SIGHUP for every thread (call before any thread is started;
  // run() takes them synchronously).
  static void blockServiceSignals();
  // Runs until a stop signal, the end of the source or the frame limit. 0 on a clean stop,
  // 1 when the source failed.
  int run(const ConfigLoader& reload, const ServiceNotifier& notifier);

  // Applies `next` as SIGHUP does; false, with the reason in `why` and nothing changed, when a
  // part fails to open. `reopenDatabase`: open the session (database) again even when its
  // settings did not change (the file at the same path did).
  bool apply(const ApplianceConfig& next, std::string& why, bool reopenDatabase = false);

 private:
  struct Parts;
  Appliance();
  void startPipeline();
  void reload(const ConfigLoader& loader, const ServiceNotifier& notifier);
  void watchDatabase(const ServiceNotifier& notifier);
  void shutdown();

  std::unique_ptr<Parts> parts_;
  TrackingPipeline pipeline_;
};

}  // namespace chromocap::firmware
