#include "appliance.h"

#include "live_outputs.h"
#include "live_session.h"
#include "live_sim_sources.h"
#include "paced_source.h"
#include "session.h"

#include "chromocap/platform/capture/frame_source_factory.h"
#include "chromocap/platform/capture/v4l2_source.h"
#include "chromocap/platform/steady_clock.h"

#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>

namespace chromocap::firmware {

namespace {

const platform::SteadyClock kClock;

using NamedSink = std::pair<std::string, std::unique_ptr<eval::LiveSink>>;
using Sources = std::array<std::unique_ptr<FrameSource>, 2>;

constexpr int kSimulatedFrames = 150;  // sim:NAME loops over this many frames of the sequence

bool startsWith(const std::string& s, std::string_view prefix) { return s.rfind(prefix, 0) == 0; }

// auto: the first V4L2 camera, else the synthetic sequence (in real time).
std::string resolveSource(const ApplianceConfig& config) {
  if (config.source != "auto") return config.source;
  const auto cameras = platform::enumerateV4l2Devices();
  return cameras.empty() ? "sim:" + config.sequence : "v4l2:" + cameras.front().path;
}

std::unique_ptr<FrameSource> paced(std::unique_ptr<FrameSource> source, double fps) {
  return std::make_unique<PacedSource>(std::move(source), fps, kClock);
}

// The cameras the session needs: sim:NAME renders every camera of its mode (source2 repeats
// it); other URIs open one source each.
Result<Sources> openSources(const std::string& uri, const ApplianceConfig& config, const eval::LiveSession& session) {
  Sources out;
  if (startsWith(uri, "sim:")) {
    if (session.views() == 2 && config.source2 != uri)
      return Status::error("source2 " + config.source2 + ": with source " + uri +
                           " the simulator renders both cameras; set source2 = " + uri);
    eval::SimSourceOptions o;
    o.sequence = uri.substr(4);
    o.frames = kSimulatedFrames;
    o.loop = true;
    const double fps = config.pace > 0 ? config.pace : 30.0;
    const bool oneGlove = session.mode() == eval::LiveMode::kOneHand;
    if (!oneGlove) o.paceFps = fps;  // the shared renderer paces its cameras together
    Result<Sources> sim = eval::openSimulatedSources(session.scene(), o);
    if (!sim) return Status::error("source " + uri + ": " + sim.message());
    if (oneGlove) (*sim)[0] = paced(std::move((*sim)[0]), fps);
    return sim;
  }
  const std::string uris[2] = {uri, config.source2};
  for (int v = 0; v < session.views(); ++v) {
    const char* key = v == 0 ? "source " : "source2 ";
    if (startsWith(uris[v], "sim:")) return Status::error(key + uris[v] + ": a simulated second camera needs source = sim:NAME");
    Result<std::unique_ptr<FrameSource>> source = platform::openFrameSource(uris[v]);
    if (!source) return Status::error(key + uris[v] + ": " + source.message());
    out[static_cast<std::size_t>(v)] = config.pace > 0 ? paced(std::move(source.value()), config.pace) : std::move(source.value());
  }
  return out;
}

// Camera `camera`'s recorder (0: `record`, 1: `record2` or the path derived from `record`),
// recording what `uri` delivers; none without `record`.
std::unique_ptr<RotatingRecorder> makeRecorder(const ApplianceConfig& config, const std::string& uri, int camera) {
  if (config.record.empty()) return nullptr;
  RecordOptions o;
  o.path = camera == 0 ? config.record : config.record2.empty() ? secondCameraRecordingPath(config.record) : config.record2;
  o.maxBytes = static_cast<std::uint64_t>(config.recordMaxMb) << 20;
  o.keep = config.recordKeep;
  o.codec = config.recordRaw ? platform::RecordingCodec::Raw : platform::RecordingCodec::Deflate;
  std::string escaped;
  for (char c : uri) {
    if (c == '"' || c == '\\') escaped += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) escaped += c;
  }
  o.settings = "{\"source\":\"" + escaped + "\",\"camera\":" + std::to_string(camera + 1) + ",\"recorder\":\"chromocapd\"}";
  return std::make_unique<RotatingRecorder>(std::move(o));
}

bool sameRecording(const ApplianceConfig& a, const ApplianceConfig& b) {
  return a.record == b.record && a.record2 == b.record2 && a.recordMaxMb == b.recordMaxMb && a.recordKeep == b.recordKeep &&
         a.recordRaw == b.recordRaw;
}

void sendNeutral(eval::LiveSink& sink) {
  const int rc = sink.publishNeutral();
  if (rc < 0 && rc != kErrAgain)
    std::fprintf(stderr, "chromocapd: %s: neutral report: %s\n", sink.name().c_str(), sink.lastError().c_str());
}

void finishRecording(std::unique_ptr<RotatingRecorder>& recorder) {
  if (!recorder) return;
  if (Status s = recorder->finish(); !s)
    std::fprintf(stderr, "chromocapd: recording: %s\n", s.message().c_str());
  else if (recorder->frames() > 0)
    std::printf("chromocapd: recording finished: %llu frames in %llu segment(s)\n",
                static_cast<unsigned long long>(recorder->frames()),
                static_cast<unsigned long long>(recorder->segments()));
  recorder.reset();
}

// What identifies the file at a path, to try reopening a changed database once per change.
struct FileStamp {
  unsigned long long device = 0, inode = 0;
  long long size = -1, mtimeNs = 0;
  bool operator==(const FileStamp&) const = default;
};

FileStamp stampOf(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino),
          static_cast<long long>(st.st_size), st.st_mtim.tv_sec * 1'000'000'000ll + st.st_mtim.tv_nsec};
}

sigset_t serviceSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGHUP);
  return set;
}

}  // namespace

Result<std::unique_ptr<eval::Session>> openSessionFor(const ApplianceConfig& config) {
  eval::SessionOptions options;
  options.database = config.database;
  options.garment = config.garment;
  options.colours = config.colours;
  options.profile = config.profile;
  options.scaleHand = config.scaleHand;
  options.tracker.neighbours = config.neighbours;
  options.tracker.lookup = config.lookup;
  options.tracker.rerank = config.rerank;
  options.tracker.staticCamera.enabled = config.staticCamera;
  options.tracker.hypotheses.otherCluster = config.hypothesisCluster;
  options.tracker.hypotheses.previous = config.hypothesisPrevious;
  return eval::openSession(options);
}

Result<std::unique_ptr<eval::LiveSession>> openLiveSessionFor(const ApplianceConfig& config, bool simulated) {
  eval::LiveOptions o;
  o.session.database = config.database;
  o.session.garment = config.garment;
  o.session.colours = config.colours;
  o.session.profile = config.profile;
  o.session.scaleHand = config.scaleHand;
  o.session.tracker.neighbours = config.neighbours;
  o.session.tracker.lookup = config.lookup;
  o.session.tracker.rerank = config.rerank;
  o.session.tracker.staticCamera.enabled = config.staticCamera;
  o.session.tracker.hypotheses.otherCluster = config.hypothesisCluster;
  o.session.tracker.hypotheses.previous = config.hypothesisPrevious;
  o.database2 = config.database2;
  o.garment2 = config.garment2;
  o.secondSource = !config.source2.empty();
  o.simulatedSources = simulated;
  o.keys = {"database", "garment", "database2", "garment2", "source2", "profile"};
  if (config.database.empty()) return Status::error("database: a database file is required");
  return eval::openLiveSession(o);
}

struct Appliance::Parts {
  ApplianceConfig config;
  std::unique_ptr<eval::LiveSession> session;
  std::vector<NamedSink> sinks;
  std::string sourceUri;
  Sources source;  // camera 1, camera 2 (when the session has two views)
  std::array<std::unique_ptr<RotatingRecorder>, 2> recorder;  // per camera
  std::array<FileStamp, 2> databaseStamp;  // database, database2 when last opened or tried
  std::string describeSources() const {
    return source[1] ? source[0]->name() + " + " + source[1]->name() : source[0]->name();
  }
};

Appliance::Appliance() : parts_(std::make_unique<Parts>()) {}

Appliance::~Appliance() { pipeline_.stop(); }

void Appliance::blockServiceSignals() {
  const sigset_t set = serviceSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

Result<std::unique_ptr<Appliance>> Appliance::open(const ApplianceConfig& config) {
  std::unique_ptr<Appliance> appliance(new Appliance());
  std::string why;
  if (!appliance->apply(config, why)) return Status::error(why);
  return appliance;
}

bool Appliance::apply(const ApplianceConfig& next, std::string& why, bool reopenDatabase) {
  Parts& cur = *parts_;
  const std::string uri = resolveSource(next);
  // 1. Open what changed, beside what runs; nothing running is touched until all of it opened.
  std::unique_ptr<eval::LiveSession> session;
  if (!cur.session || !sameSessionSettings(cur.config, next) || reopenDatabase) {
    cur.databaseStamp = {stampOf(next.database), stampOf(next.database2)};
    Result<std::unique_ptr<eval::LiveSession>> opened = openLiveSessionFor(next, startsWith(uri, "sim:"));
    if (!opened) {
      why = opened.message();
      return false;
    }
    session = std::move(opened.value());
  }
  eval::LiveSession& active = session ? *session : *cur.session;
  const bool body = active.mode() == eval::LiveMode::kBody;
  std::vector<NamedSink> sinks;  // a null sink: reuse the running one of that URI
  std::vector<bool> reused(cur.sinks.size(), false);
  for (const std::string& sinkUri : next.sinks) {
    bool found = false;
    for (std::size_t i = 0; i < cur.sinks.size() && !found; ++i)
      if (!reused[i] && cur.sinks[i].first == sinkUri && cur.sinks[i].second->isBody() == body)
        found = reused[i] = true;  // a hand sink takes one hand or two alike (LiveSink::setMode)
    if (found) {
      sinks.emplace_back(sinkUri, nullptr);
      continue;
    }
    Result<std::unique_ptr<eval::LiveSink>> sink = eval::LiveSink::open(active.mode(), sinkUri);
    if (!sink) {
      why = "sink " + sinkUri + ": " + sink.message();
      return false;
    }
    sinks.emplace_back(sinkUri, std::move(sink.value()));
  }
  if (!next.record2.empty() && (next.record.empty() || active.views() < 2)) {
    why = next.record.empty() ? "record2: needs record (camera 1's recording)"
                              : "record2: there is no second camera (give source2)";
    return false;
  }
  Sources source;
  if (!cur.source[0] || uri != cur.sourceUri || next.source2 != cur.config.source2 || next.pace != cur.config.pace ||
      (session && startsWith(uri, "sim:"))) {  // the simulator renders with the session's models
    Result<Sources> opened = openSources(uri, next, active);
    if (!opened) {
      why = opened.message();
      return false;
    }
    source = std::move(opened.value());
  }

  // 2. Swap, with the pipeline paused.
  const bool wasRunning = cur.source[0] != nullptr;
  const bool newSource = source[0] != nullptr;
  pipeline_.stop();
  if (newSource) {
    cur.source = std::move(source);  // before the session: a sim: source borrowed the old one
    cur.sourceUri = uri;
  }
  if (session) cur.session = std::move(session);
  for (auto& [sinkUri, sink] : sinks) {
    if (sink) continue;
    for (std::size_t i = 0; i < cur.sinks.size(); ++i)
      if (cur.sinks[i].second && cur.sinks[i].first == sinkUri && cur.sinks[i].second->isBody() == body) {
        sink = std::move(cur.sinks[i].second);
        sink->setMode(cur.session->mode());
        break;
      }
  }
  for (auto& [sinkUri, sink] : cur.sinks)
    if (sink) sendNeutral(*sink);  // a sink leaving the configuration says 'no glove' last
  cur.sinks = std::move(sinks);
  if (!cur.recorder[0] || !sameRecording(cur.config, next) || newSource) {  // a new source: a new file
    for (int c = 0; c < 2; ++c) {
      finishRecording(cur.recorder[static_cast<std::size_t>(c)]);
      if (cur.source[static_cast<std::size_t>(c)])
        cur.recorder[static_cast<std::size_t>(c)] =
            makeRecorder(next, c == 0 ? cur.sourceUri : next.source2, c);
    }
  }
  cur.config = next;
  if (wasRunning) startPipeline();
  return true;
}

void Appliance::startPipeline() {
  Parts& p = *parts_;
  PipelineParts parts;
  parts.sources = {p.source[0].get(), p.source[1].get()};
  parts.session = p.session.get();
  for (auto& [uri, sink] : p.sinks) parts.sinks.push_back(sink.get());
  parts.recorders = {p.recorder[0].get(), p.recorder[1].get()};
  parts.clock = &kClock;
  parts.monotonicTimestamps =
      (startsWith(p.sourceUri, "v4l2:") || startsWith(p.sourceUri, "libcamera:")) && p.config.pace == 0;
  parts.frameLimit = p.config.frames;
  parts.databases = p.session->databases();
  pipeline_.start(parts);
}

void Appliance::reload(const ConfigLoader& loader, const ServiceNotifier& notifier) {
  notifier.notify("RELOADING=1\nMONOTONIC_USEC=" + std::to_string(kClock.nowNs() / 1000));
  notifier.notify("WATCHDOG=1");  // opening a new session may take a moment
  Result<ApplianceConfig> next = loader();
  std::string why;
  if (!next) why = next.message();
  else if (!apply(*next, why)) why = why.empty() ? "a part failed to open" : why;
  if (!why.empty()) {
    std::fprintf(stderr, "chromocapd: reload refused, still running the previous configuration: %s\n",
                 why.c_str());
    notifier.notify("READY=1\nSTATUS=reload refused: " + why);
  } else {
    std::printf("chromocapd: configuration reloaded; tracking %s from %s\n", eval::toString(parts_->session->mode()),
                parts_->describeSources().c_str());
    std::fflush(stdout);
    notifier.notify("READY=1\nSTATUS=reloaded; tracking " + parts_->describeSources());
  }
}

void Appliance::watchDatabase(const ServiceNotifier& notifier) {
  Parts& p = *parts_;
  const std::string fault = pipeline_.databaseFault();
  bool replaced = false;
  for (const platform::MappedFile* db : p.session->databases()) replaced = replaced || (db && db->replacedOnDisk());
  if (fault.empty() && !replaced) return;
  const std::array<FileStamp, 2> now = {stampOf(p.config.database), stampOf(p.config.database2)};
  if (now == p.databaseStamp) return;  // tried this version of the files already
  notifier.notify("WATCHDOG=1");  // opening and verifying the new database may take a moment
  std::string why;
  if (apply(p.config, why, true)) {
    std::printf("chromocapd: database %s changed on disk; reopened it, tracking again\n", p.config.database.c_str());
    std::fflush(stdout);
    notifier.notify("STATUS=database reopened; tracking " + p.describeSources());
    return;
  }
  if (fault.empty()) {
    std::fprintf(stderr, "chromocapd: database %s was replaced but the new file is refused (%s); "
                 "still tracking on the one opened before\n", p.config.database.c_str(), why.c_str());
    notifier.notify("STATUS=new database refused: " + why);
  } else {
    std::fprintf(stderr, "chromocapd: database %s changed on disk and cannot be reopened yet (%s); "
                 "sending 'no glove' until a valid one is in place\n", p.config.database.c_str(), why.c_str());
    notifier.notify("STATUS=not tracking: " + fault);
  }
}

int Appliance::run(const ConfigLoader& loader, const ServiceNotifier& notifier) {
  const sigset_t signals = serviceSignals();
  Parts& p = *parts_;
  startPipeline();
  std::string recording;
  for (const auto& recorder : p.recorder)
    if (recorder) recording += (recording.empty() ? ", recording to " : " + ") + recorder->path();
  std::printf("chromocapd: tracking %s from %s%s\n", eval::toString(p.session->mode()), p.describeSources().c_str(),
              recording.c_str());
  std::fflush(stdout);
  notifier.notify("READY=1\nSTATUS=tracking " + p.describeSources());

  const std::uint64_t pingEveryNs = notifier.watchdogUsec() * 1000 / 2;
  std::uint64_t lastPing = kClock.nowNs();
  std::uint64_t nextStats = lastPing + static_cast<std::uint64_t>(p.config.statsSeconds) * 1'000'000'000ull;
  std::uint64_t captureBeat = pipeline_.captureHeartbeat(), trackingBeat = pipeline_.trackingHeartbeat();
  bool stallReported = false;
  std::uint64_t nextDatabaseCheck = lastPing + 1'000'000'000ull;
  for (;;) {
    const timespec wait{0, 50'000'000};
    const int sig = sigtimedwait(&signals, nullptr, &wait);
    if (sig == SIGTERM || sig == SIGINT) break;
    if (sig == SIGHUP) reload(loader, notifier);
    if (pipeline_.finished()) break;
    const std::uint64_t now = kClock.nowNs();
    if (now >= nextDatabaseCheck) {
      watchDatabase(notifier);
      nextDatabaseCheck = now + 1'000'000'000ull;
    }
    if (pingEveryNs > 0 && now - lastPing >= pingEveryNs) {
      const std::uint64_t c = pipeline_.captureHeartbeat(), t = pipeline_.trackingHeartbeat();
      if (c != captureBeat && t != trackingBeat) {
        notifier.notify("WATCHDOG=1");
        stallReported = false;
      } else if (!stallReported) {
        std::fprintf(stderr, "chromocapd: the %s thread is stuck; not answering the watchdog\n",
                     c == captureBeat ? "capture" : "tracking");
        stallReported = true;
      }
      captureBeat = c;
      trackingBeat = t;
      lastPing = now;
    }
    if (p.config.statsSeconds > 0 && now >= nextStats) {
      const PipelineSnapshot s = pipeline_.snapshot();
      std::printf("chromocapd: stats: %s\n", s.describe().c_str());
      std::fflush(stdout);
      nextStats = now + static_cast<std::uint64_t>(p.config.statsSeconds) * 1'000'000'000ull;
    }
  }
  notifier.notify("STOPPING=1");
  const std::string failure = pipeline_.failure();
  shutdown();
  if (!failure.empty()) {
    std::fprintf(stderr, "chromocapd: %s\n", failure.c_str());
    return 1;
  }
  return 0;
}

void Appliance::shutdown() {
  pipeline_.stop();
  Parts& p = *parts_;
  for (auto& recorder : p.recorder) finishRecording(recorder);
  for (auto& [uri, sink] : p.sinks)
    if (sink) sendNeutral(*sink);
  const PipelineSnapshot s = pipeline_.snapshot();
  std::printf("chromocapd: stopped after %llu frames (glove lost in %llu, %llu dropped; %llu poses "
              "dropped by sinks, %llu frames refused on a changed database)\n",
              static_cast<unsigned long long>(s.total.tracked),
              static_cast<unsigned long long>(s.total.lost),
              static_cast<unsigned long long>(s.total.dropped),
              static_cast<unsigned long long>(s.total.sinkDropped),
              static_cast<unsigned long long>(s.total.refused));
  std::fflush(stdout);
}

}  // namespace chromocap::firmware
