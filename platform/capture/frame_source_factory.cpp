#include "chromocap/platform/capture/frame_source_factory.h"

#include "chromocap/config.h"
#include "chromocap/platform/capture/capture_uri.h"
#include "chromocap/platform/capture/file_sources.h"
#include "chromocap/platform/capture/libcamera_source.h"
#include "chromocap/platform/capture/reconnecting_source.h"
#include "chromocap/platform/capture/recording.h"
#include "chromocap/platform/capture/v4l2_source.h"

#include <cstdlib>

namespace chromocap::platform {

namespace {

using SourceResult = Result<std::unique_ptr<FrameSource>>;

template <typename T>
SourceResult upcast(Result<std::unique_ptr<T>> r) {
  if (!r) return r.status();
  return std::unique_ptr<FrameSource>(std::move(r.value()));
}

// fps and loop, the only fields of the file schemes (`allowFps` for folders).
Result<FileSourceOptions> fileOptions(const CaptureUri& uri, bool allowFps) {
  FileSourceOptions o;
  const std::string where = uri.scheme + ":" + uri.target + ": field '";
  for (const auto& [key, value] : uri.params) {
    if (key == "loop" && (value == "0" || value == "1")) {
      o.loop = value == "1";
    } else if (key == "fps" && allowFps) {
      char* end = nullptr;
      o.fps = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(o.fps > 0 && o.fps <= 1000))
        return Status::error(where + key + "': '" + value + "' is not a frame rate in (0, 1000]");
    } else if (key == "loop") {
      return Status::error(where + key + "': '" + value + "' is not 0 or 1");
    } else {
      return Status::error(where + key + "': unknown for " + uri.scheme + " URIs");
    }
  }
  return o;
}

SourceResult openV4l2(const CaptureUri& uri) {
  Result<CaptureSettings> settings = cameraSettingsFromUri(uri);
  if (!settings) return settings.status();
  bool reconnect = true;
  for (const auto& [key, value] : uri.params)
    if (key == "reconnect") reconnect = value == "1" || value == "true" || value == "yes" || value == "on";
  if (!reconnect) return upcast(V4l2Source::open(uri.target, *settings));
  // The first open must succeed so a wrong path is reported at start-up, not retried forever.
  const std::string device = uri.target;
  const CaptureSettings s = *settings;
  auto opener = [device, s]() { return upcast(V4l2Source::open(device, s)); };
  SourceResult first = opener();
  if (!first) return first.status();
  auto wrapper = std::make_unique<ReconnectingSource>(device, opener, std::move(first.value()));
  return std::unique_ptr<FrameSource>(std::move(wrapper));
}

}  // namespace

const AppliedSettings* appliedSettings(FrameSource& source) {
  FrameSource* s = &source;
  if (auto* r = dynamic_cast<ReconnectingSource*>(s)) s = r->inner();
  const auto* info = dynamic_cast<const CaptureInfo*>(s);
  return info ? &info->applied() : nullptr;
}

std::vector<std::string> availableCaptureSchemes() {
  std::vector<std::string> s = {"v4l2", "recording"};
  if (CHROMOCAP_HAVE_LIBCAMERA) s.push_back("libcamera");
  if (CHROMOCAP_HAVE_OPENCV) {
    s.push_back("folder");
    s.push_back("video");
  }
  return s;
}

Result<std::unique_ptr<FrameSource>> openFrameSource(std::string_view text) {
  Result<CaptureUri> parsed = parseCaptureUri(text);
  if (!parsed) return parsed.status();
  const CaptureUri& uri = *parsed;
  if (uri.scheme == "v4l2") return openV4l2(uri);
  if (uri.scheme == "libcamera") {
    Result<CaptureSettings> settings = cameraSettingsFromUri(uri);
    if (!settings) return settings.status();
    return openLibcameraSource(uri.target, *settings);
  }
  if (uri.scheme == "folder" || uri.scheme == "video" || uri.scheme == "recording") {
    Result<FileSourceOptions> options = fileOptions(uri, uri.scheme == "folder");
    if (!options) return options.status();
    if (uri.scheme == "folder") return openImageFolder(uri.target, *options);
    if (uri.scheme == "video") return openVideoFile(uri.target, *options);
    return upcast(RecordingSource::open(uri.target, options->loop));
  }
  return Status::error("capture URI '" + std::string(text) + "': unknown scheme '" + uri.scheme +
                       "' (known: v4l2, libcamera, folder, video, recording)");
}

}  // namespace chromocap::platform
