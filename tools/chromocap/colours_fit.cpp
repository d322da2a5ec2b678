// chromocap colours fit: the colour model of the user's glove from photographs (§5.2), with the
// white balance set-up, written to a colour-model file and optionally into a profile.
#include "colours_fit.h"

#include "assets.h"
#include "colour_fit.h"
#include "colours_capture.h"
#include "profile_file.h"
#include "uniformity_locator.h"

#include "chromocap/colour_classifier.h"
#include "chromocap/platform/capture/frame_source_factory.h"
#include "chromocap/platform/png_file.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace chromocap::cli {

Result<ImageRegion> parseRegion(const std::string& option, const std::string& text) {
  int v[4] = {0, 0, 0, 0};
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 4; ++i) {
    const auto [next, ec] = std::from_chars(p, end, v[i]);
    if (ec != std::errc() || (i < 3 && (next == end || *next != ',')) || (i == 3 && next != end)) {
      return Result<ImageRegion>::error(option + " '" + text + "': expected X,Y,W,H in pixels");
    }
    p = next + 1;
  }
  if (v[2] <= 0 || v[3] <= 0) return Result<ImageRegion>::error(option + " '" + text + "': width and height must be > 0");
  return ImageRegion{v[0], v[1], v[0] + v[2], v[1] + v[3]};
}

namespace {

RgbImage whiteBalanced(const RgbImage& photo, const Mat3f& w) {
  RgbImage out(photo.width(), photo.height());
  for (int y = 0; y < photo.height(); ++y) {
    for (int x = 0; x < photo.width(); ++x) {
      const std::uint8_t* p = photo.view().pixel(x, y);
      const Vec3f v = w * Vec3f(p[0], p[1], p[2]);
      for (int c = 0; c < 3; ++c) out.pixel(x, y)[c] = static_cast<std::uint8_t>(std::clamp(std::lround(v[c]), 0L, 255L));
    }
  }
  return out;
}

Result<Image<std::uint8_t>> readLabels(const std::string& path) {
  Result<RgbImage> png = platform::readPng(path);
  if (!png) return png.status();
  Image<std::uint8_t> labels(png->width(), png->height());
  for (int y = 0; y < png->height(); ++y) {
    for (int x = 0; x < png->width(); ++x) {
      const std::uint8_t* p = png->view().pixel(x, y);
      if (p[0] != p[1] || p[1] != p[2]) {
        return Result<Image<std::uint8_t>>::error(path + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                                  ") is not grey: a label image holds colour ids as grey levels");
      }
      labels.at(x, y) = p[0];
    }
  }
  return labels;
}

void printSeparation(const ColourModel& model, const Garment& garment, const std::array<int, kColourCount>* counts) {
  const calib::Separation s = calib::colourSeparation(model);
  std::printf("colour        mean (R G B)     pixels  nearest     separation\n");
  for (int k = 0; k < kColourCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const Vec3f& m = model.colours[i].mean;
    std::printf("%2d %-10s %5.0f %5.0f %5.0f  %7d  %-10s %5.1f sigma%s\n", k + 1, garment.colourNames[i].c_str(), m.x(),
                m.y(), m.z(), counts ? (*counts)[i] : -1, garment.colourNames[static_cast<std::size_t>(s.nearest[i] - 1)].c_str(),
                s.sigma[i], s.sigma[i] < 3.0f ? "  (below T = 3: expect confusions)" : "");
  }
}

}  // namespace

int runColoursFit(const ColoursFitArgs& a) {
  const auto fail = [](const std::string& m, int code) {
    std::cerr << "chromocap colours fit: " << m << "\n";
    return code;
  };
  Result<Garment> garment = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
  if (!garment) return fail(garment.message(), 2);
  if (a.photos.empty() == a.source.empty()) return fail("give either --photo (one or more) or --source URI", 2);
  if (a.box.empty() == a.labels.empty()) return fail("give either --labels (one per --photo) or --box", 2);
  if (!a.source.empty() && a.box.empty()) return fail("--source needs --box (X,Y,W,H or auto)", 2);
  if (!a.labels.empty() && a.labels.size() != a.photos.size()) {
    return fail("--labels: " + std::to_string(a.labels.size()) + " label images for " + std::to_string(a.photos.size()) +
                    " photographs (one each)", 2);
  }
  std::vector<RgbImage> photos;
  std::vector<std::string> names = a.photos;  // for messages: the file, or the camera
  for (const std::string& path : a.photos) {
    Result<RgbImage> png = platform::readPng(path);
    if (!png) return fail(png.message(), 2);
    photos.push_back(std::move(png.value()));
  }
  if (!a.source.empty()) {
    GloveCaptureOptions capture;
    capture.frames = a.countdown;
    capture.preview = a.preview;
    if (a.box != "auto") {
      Result<ImageRegion> b = parseRegion("--box", a.box);
      if (!b) return fail(b.message(), 2);
      capture.box = *b;
    }
    Result<std::unique_ptr<FrameSource>> source = platform::openFrameSource(a.source);
    if (!source) return fail(source.message(), 1);
    std::printf("%s: hold the open hand, palm to the camera, in the box%s; the photograph is taken in %d frames\n",
                (*source)->name().c_str(), a.preview.empty() ? "" : (" (watch " + a.preview + ")").c_str(), a.countdown);
    Result<GloveCapture> taken = captureGlovePhoto(**source, capture, [](const std::string& line) {
      std::printf("  %s\n", line.c_str());
      std::fflush(stdout);
    });
    if (!taken) return fail(taken.message(), 1);
    if (!a.savePhoto.empty()) {
      if (Status s = platform::writePng(a.savePhoto, taken->photo.view()); !s) return fail("--save-photo: " + s.message(), 1);
    }
    names.push_back((*source)->name() + " frame " + std::to_string(taken->frames - 1));
    photos.push_back(std::move(taken->photo));
  }
  // Manual white balance (§5.2): a grey card makes the photographs neutral before fitting, and
  // the same W goes to the tracker, so the model and the frames it sees agree.
  Mat3f w = Mat3f::Identity();
  if (!a.whitePatch.empty()) {
    Result<ImageRegion> patch = parseRegion("--white-patch", a.whitePatch);
    if (!patch) return fail(patch.message(), 2);
    Result<Mat3f> grey = calib::whiteBalanceFromGreyPatch(photos.front().view(), *patch);
    if (!grey) return fail(names.front() + ": " + grey.message(), 1);
    w = *grey;
    for (RgbImage& p : photos) p = whiteBalanced(p, w);
  }
  std::optional<ColourModel> reference;
  if (!a.reference.empty()) {
    Result<ColourModel> r = eval::loadColourModel(a.reference);
    if (!r) return fail(r.message(), 2);
    reference = *r;
  }
  std::vector<Vec3f> nominal;
  if (reference) {
    for (const ColourGaussian& g : reference->colours) nominal.push_back(g.mean);
  } else {
    for (const auto& c : garment->albedo) nominal.emplace_back(c[0], c[1], c[2]);
  }

  ColourModel fitted;
  std::array<int, kColourCount> counts{};
  ImageRegion box;
  if (!a.box.empty()) {
    if (a.box == "auto") {
      // §5.1's histogram localisation (core's HistogramLocator, uniformity_locator.h).
      Result<calib::LocatedGlove> located = calib::locateGloveByUniformity(photos.front().view());
      if (!located) return fail(names.front() + ": " + located.message(), 1);
      box = located->box;
      std::printf("%s: glove located at %d,%d,%d,%d (uniformity %.2f, §5.1)\n", names.front().c_str(), box.x0, box.y0,
                  box.width(), box.height(), located->uniformity);
    } else {
      Result<ImageRegion> b = parseRegion("--box", a.box);
      if (!b) return fail(b.message(), 2);
      box = *b;
    }
    Result<calib::BoxFit> fit = calib::fitFromBox(photos.front().view(), box, nominal);
    if (!fit) return fail(names.front() + ": " + fit.message(), 1);
    fitted = fit->model;
    counts = fit->samples;
    std::printf("%s: %zu chrominance peaks, %d of 10 colours aligned (§5.2)\n", names.front().c_str(),
                fit->peaks.size(), fit->alignment.matched);
  } else {
    std::vector<std::vector<RgbSample>> samples(kColourCount);
    for (std::size_t i = 0; i < photos.size(); ++i) {
      Result<Image<std::uint8_t>> labels = readLabels(a.labels[i]);
      if (!labels) return fail(labels.message(), 2);
      if (Status s = calib::addLabelledPixels(photos[i].view(), labels->view(), a.labels[i], samples); !s) {
        return fail(s.message(), 2);
      }
    }
    Result<ColourModel> model = calib::fitFromSamples(samples);
    if (!model) return fail(model.message(), 1);
    fitted = *model;
    for (std::size_t k = 0; k < samples.size(); ++k) counts[k] = static_cast<int>(samples[k].size());
  }
  // With a reference model (§5.2: built ahead of time), the glove's colours here give the W that
  // maps this light onto it; the reference is the model the tracker uses.
  ColourModel model = fitted;
  Mat3f residual = Mat3f::Identity();  // what the (already grey-balanced) photos still need
  if (reference) {
    Result<Mat3f> toReference = calib::whiteBalanceFromColours(fitted, counts, *reference);
    if (!toReference) return fail(toReference.message(), 1);
    residual = *toReference;
    w = residual * w;
    model = *reference;
  }
  printSeparation(fitted, *garment, &counts);
  if (Status s = eval::writeTextFile(a.output, formatColourModel(model)); !s) return fail(s.message(), 1);
  std::printf("wrote %s\n", a.output.c_str());
  if (!a.profile.empty()) {
    CalibrationProfile profile;
    if (std::filesystem::exists(a.profile)) {
      Result<CalibrationProfile> loaded = eval::loadProfile(a.profile);
      if (!loaded) return fail(loaded.message(), 2);
      profile = *loaded;
    } else {
      profile.camera = CameraIntrinsics{}.scaled(photos.front().width(), photos.front().height());
      std::printf("%s: new profile with a default camera (run 'chromocap calibrate camera' for this camera's own)\n",
                  a.profile.c_str());
    }
    profile.colours = model;
    profile.colourModelPath.clear();
    profile.whiteBalance = w;
    if (Status s = eval::saveProfile(a.profile, profile); !s) return fail(s.message(), 1);
    std::printf("wrote colours and white balance into %s\n", a.profile.c_str());
  }
  if (!a.overlay.empty()) {
    ColourClassifier classifier(model);
    classifier.setWhiteBalance(residual);
    Image<std::uint8_t> ids(photos.front().width(), photos.front().height());
    classifier.classify(photos.front().view(), ids.view());
    std::vector<Vec3f> display;
    for (const auto& c : garment->albedo) display.emplace_back(c[0], c[1], c[2]);
    const RgbImage picture = calib::classifiedOverlay(photos.front().view(), ids.view(), display, box);
    if (Status s = platform::writePng(a.overlay, picture.view()); !s) return fail(s.message(), 1);
    std::printf("wrote %s (pixels in the colour they were classified as)\n", a.overlay.c_str());
  }
  return 0;
}

}  // namespace chromocap::cli
