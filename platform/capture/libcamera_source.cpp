#include "chromocap/platform/capture/libcamera_source.h"

#include "chromocap/config.h"

#if CHROMOCAP_HAVE_LIBCAMERA
#include "chromocap/platform/capture/pixel_convert.h"

#include <libcamera/libcamera.h>
#include <sys/mman.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#endif

namespace chromocap::platform {

#if CHROMOCAP_HAVE_LIBCAMERA

namespace lc = libcamera;

namespace {

// libcamera allows one CameraManager a process; sources and enumeration share it.
std::shared_ptr<lc::CameraManager> sharedManager(std::string& error) {
  static std::mutex mutex;
  static std::weak_ptr<lc::CameraManager> weak;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto existing = weak.lock()) return existing;
  auto manager = std::make_shared<lc::CameraManager>();
  if (int r = manager->start(); r != 0) {
    error = "libcamera: camera manager failed to start (" + std::to_string(r) + ")";
    return nullptr;
  }
  weak = manager;
  return manager;
}

// DRM fourccs name the packed word, so libcamera's RGB888 is B,G,R in memory and BGR888 is
// R,G,B. In preference order: a straight copy first.
struct LcFormat {
  lc::PixelFormat format;
  int bytesPerPixel;
  int red, green, blue;  // byte offsets in a pixel; -1 for YUYV
};
const LcFormat kFormats[] = {{lc::formats::BGR888, 3, 0, 1, 2},
                             {lc::formats::RGB888, 3, 2, 1, 0},
                             {lc::formats::XRGB8888, 4, 2, 1, 0},
                             {lc::formats::XBGR8888, 4, 0, 1, 2},
                             {lc::formats::YUYV, 2, -1, -1, -1}};

class LibcameraSource final : public FrameSource, public CaptureInfo {
 public:
  ~LibcameraSource() override {
    if (camera_) {
      if (started_) camera_->stop();
      camera_->requestCompleted.disconnect(this);
      for (auto& [buffer, map] : maps_) ::munmap(map.first, map.second);
      requests_.clear();
      allocator_.reset();
      camera_->release();
      camera_.reset();
    }
  }

  Status open(const std::string& which, const CaptureSettings& settings);
  int next(Frame& out, int timeoutMs) override;
  std::string name() const override { return "libcamera:" + (camera_ ? camera_->id() : std::string("?")); }
  std::string lastError() const override { return error_; }
  const AppliedSettings& applied() const override { return applied_; }

 private:
  void onComplete(lc::Request* request) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(request);
    }
    ready_.notify_one();
  }
  Status configure(const CaptureSettings& settings);
  Status mapBuffers();
  lc::ControlList manualControls(const CaptureSettings& settings);
  int convert(const lc::FrameBuffer* buffer);

  std::shared_ptr<lc::CameraManager> manager_;
  std::shared_ptr<lc::Camera> camera_;
  std::unique_ptr<lc::CameraConfiguration> config_;
  lc::Stream* stream_ = nullptr;
  const LcFormat* format_ = nullptr;
  std::unique_ptr<lc::FrameBufferAllocator> allocator_;
  std::vector<std::unique_ptr<lc::Request>> requests_;
  std::map<const lc::FrameBuffer*, std::pair<void*, std::size_t>> maps_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<lc::Request*> done_;
  bool started_ = false;
  RgbImage rgb_;
  AppliedSettings applied_;
  std::string error_;
};

Status LibcameraSource::open(const std::string& which, const CaptureSettings& settings) {
  manager_ = sharedManager(error_);
  if (!manager_) return Status::error(error_);
  const auto cameras = manager_->cameras();
  char* end = nullptr;
  const unsigned long index = std::strtoul(which.c_str(), &end, 10);
  if (!which.empty() && *end == '\0') {
    if (index >= cameras.size())
      return Status::error("libcamera: no camera " + which + " (" + std::to_string(cameras.size()) + " found)");
    camera_ = cameras[index];
  } else {
    camera_ = manager_->get(which);
    if (!camera_) return Status::error("libcamera: no camera with id '" + which + "'");
  }
  if (camera_->acquire() != 0) {
    camera_.reset();
    return Status::error("libcamera: camera " + which + " is in use");
  }
  Status s = configure(settings);
  if (!s) return s;
  if (s = mapBuffers(); !s) return s;
  camera_->requestCompleted.connect(this, &LibcameraSource::onComplete);
  lc::ControlList controls = manualControls(settings);
  if (camera_->start(&controls) != 0) return Status::error(name() + ": failed to start");
  started_ = true;
  for (auto& request : requests_)
    if (camera_->queueRequest(request.get()) != 0) return Status::error(name() + ": failed to queue a request");
  return Status::ok();
}

Status LibcameraSource::configure(const CaptureSettings& settings) {
  config_ = camera_->generateConfiguration({lc::StreamRole::Viewfinder});
  if (!config_ || config_->empty()) return Status::error(name() + ": no viewfinder stream");
  lc::StreamConfiguration& cfg = config_->at(0);
  cfg.size = lc::Size(static_cast<unsigned>(settings.width), static_cast<unsigned>(settings.height));
  for (const LcFormat& f : kFormats) {
    cfg.pixelFormat = f.format;
    cfg.size = lc::Size(static_cast<unsigned>(settings.width), static_cast<unsigned>(settings.height));
    if (config_->validate() != lc::CameraConfiguration::Invalid && cfg.pixelFormat == f.format) {
      format_ = &f;
      break;
    }
  }
  if (!format_) return Status::error(name() + ": offers none of BGR888, RGB888, XRGB8888, XBGR8888, YUYV");
  if (camera_->configure(config_.get()) != 0) return Status::error(name() + ": configure failed");
  stream_ = cfg.stream();
  applied_.width = static_cast<int>(cfg.size.width);
  applied_.height = static_cast<int>(cfg.size.height);
  applied_.format = format_->red < 0 ? PixelFormat::Yuyv : PixelFormat::Rgb24;
  applied_.fps = settings.fps;
  rgb_ = RgbImage(applied_.width, applied_.height);
  return Status::ok();
}

Status LibcameraSource::mapBuffers() {
  allocator_ = std::make_unique<lc::FrameBufferAllocator>(camera_);
  if (allocator_->allocate(stream_) < 0) return Status::error(name() + ": buffer allocation failed");
  for (const auto& buffer : allocator_->buffers(stream_)) {
    const auto& planes = buffer->planes();
    std::size_t length = 0;
    for (const auto& p : planes)
      if (p.fd.get() == planes[0].fd.get()) length = std::max<std::size_t>(length, p.offset + p.length);
    void* map = ::mmap(nullptr, length, PROT_READ, MAP_SHARED, planes[0].fd.get(), 0);
    if (map == MAP_FAILED) return Status::error(name() + ": cannot map a frame buffer");
    maps_[buffer.get()] = {map, length};
    std::unique_ptr<lc::Request> request = camera_->createRequest();
    if (!request || request->addBuffer(stream_, buffer.get()) != 0)
      return Status::error(name() + ": cannot create a request");
    requests_.push_back(std::move(request));
  }
  return Status::ok();
}

// §6.1.2: AWB and AE off, manual exposure, gain and colour gains, where the camera has them.
lc::ControlList LibcameraSource::manualControls(const CaptureSettings& s) {
  lc::ControlList controls(camera_->controls());
  const lc::ControlInfoMap& info = camera_->controls();
  auto has = [&](const lc::ControlId& id, const char* label) {
    if (info.find(&id) != info.end()) return true;
    applied_.missing.push_back(label);
    return false;
  };
  if (s.lockAuto && has(lc::controls::AwbEnable, "awb_enable")) {
    controls.set(lc::controls::AwbEnable, false);
    applied_.applied.push_back("awb_enable=0");
  }
  if (s.lockAuto && has(lc::controls::AeEnable, "ae_enable")) {
    controls.set(lc::controls::AeEnable, false);
    applied_.applied.push_back("ae_enable=0");
  }
  if (s.exposure && has(lc::controls::ExposureTime, "exposure")) {
    controls.set(lc::controls::ExposureTime, static_cast<std::int32_t>(*s.exposure));
    applied_.applied.push_back("exposure=" + std::to_string(*s.exposure) + "us");
  }
  if (s.gain && has(lc::controls::AnalogueGain, "gain")) {
    controls.set(lc::controls::AnalogueGain, static_cast<float>(*s.gain));
    applied_.applied.push_back("gain=" + std::to_string(*s.gain));
  }
  if ((s.redGain || s.blueGain) && has(lc::controls::ColourGains, "colour_gains")) {
    controls.set(lc::controls::ColourGains, {static_cast<float>(s.redGain.value_or(1.0)),
                                             static_cast<float>(s.blueGain.value_or(1.0))});
    applied_.applied.push_back("colour_gains");
  }
  return controls;
}

int LibcameraSource::convert(const lc::FrameBuffer* buffer) {
  const auto it = maps_.find(buffer);
  if (it == maps_.end()) return kErrInvalid;
  const auto* base = static_cast<const std::uint8_t*>(it->second.first) + buffer->planes()[0].offset;
  const std::size_t bytes = buffer->planes()[0].length;
  const int stride = static_cast<int>(config_->at(0).stride);
  const RgbOut out{rgb_.data(), rgb_.width(), rgb_.height(), 3 * rgb_.width()};
  if (format_->red < 0) return yuyvToRgb(base, bytes, stride, out) ? 0 : kErrInvalid;
  const std::size_t need = static_cast<std::size_t>(stride) * (out.height - 1) +
                           static_cast<std::size_t>(out.width) * format_->bytesPerPixel;
  if (bytes < need) return kErrInvalid;
  for (int y = 0; y < out.height; ++y) {
    const std::uint8_t* s = base + static_cast<std::size_t>(y) * stride;
    std::uint8_t* d = rgb_.pixel(0, y);
    for (int x = 0; x < out.width; ++x, s += format_->bytesPerPixel, d += 3) {
      d[0] = s[format_->red];
      d[1] = s[format_->green];
      d[2] = s[format_->blue];
    }
  }
  return 0;
}

int LibcameraSource::next(Frame& out, int timeoutMs) {
  lc::Request* request = nullptr;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!ready_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [this] { return !done_.empty(); })) {
      error_ = name() + ": no frame within " + std::to_string(timeoutMs) + " ms";
      return kErrAgain;
    }
    request = done_.front();
    done_.pop_front();
  }
  if (request->status() == lc::Request::RequestCancelled) {
    error_ = name() + ": request cancelled (camera stopped or disconnected)";
    return kErrNoDevice;
  }
  const lc::FrameBuffer* buffer = request->findBuffer(stream_);
  const lc::FrameMetadata& meta = buffer->metadata();
  int r = meta.status == lc::FrameMetadata::FrameSuccess ? convert(buffer) : kErrInvalid;
  out.image = rgb_.view();
  out.sequence = meta.sequence;
  out.timestampNs = meta.timestamp;
  // Recycle the request with its buffer: nothing is allocated per frame.
  request->reuse(lc::Request::ReuseBuffers);
  if (camera_->queueRequest(request) != 0) {
    error_ = name() + ": cannot requeue a request";
    return kErrNoDevice;
  }
  if (r != 0) error_ = name() + ": dropped a frame the camera flagged or that was short";
  return r;
}

}  // namespace

std::vector<LibcameraCameraInfo> enumerateLibcameraCameras() {
  std::string error;
  auto manager = sharedManager(error);
  std::vector<LibcameraCameraInfo> out;
  if (!manager) return out;
  for (const auto& camera : manager->cameras()) {
    LibcameraCameraInfo info;
    info.id = camera->id();
    if (auto model = camera->properties().get(lc::properties::Model)) info.model = *model;
    out.push_back(std::move(info));
  }
  return out;
}

Result<std::unique_ptr<FrameSource>> openLibcameraSource(const std::string& camera,
                                                         const CaptureSettings& settings) {
  auto source = std::make_unique<LibcameraSource>();
  if (Status s = source->open(camera, settings); !s) return s;
  return std::unique_ptr<FrameSource>(std::move(source));
}

#else

std::vector<LibcameraCameraInfo> enumerateLibcameraCameras() { return {}; }

Result<std::unique_ptr<FrameSource>> openLibcameraSource(const std::string& camera, const CaptureSettings&) {
  return Status::error("libcamera:" + camera +
                       ": this build has no libcamera backend (install libcamera-dev and reconfigure)");
}

#endif

}  // namespace chromocap::platform
