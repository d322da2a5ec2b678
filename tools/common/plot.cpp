#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace chromocap::eval {

namespace {

constexpr int kLeft = 100, kRight = 30, kTop = 95, kBottom = 70;
constexpr Rgb kBlack{0, 0, 0}, kGrey{205, 205, 205};

bool drawable(double v, bool logAxis) { return std::isfinite(v) && (!logAxis || v > 0.0); }

std::string tickText(double v) {
  char text[32];
  if (std::fabs(v) < 1e-12) v = 0.0;  // no "-0"
  if (std::fabs(v - std::round(v)) < 1e-9 * std::max(1.0, std::fabs(v)))
    std::snprintf(text, sizeof text, "%.0f", v);
  else
    std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// A 1-2-5 step that cuts `span` into about five intervals.
double niceStep(double span) {
  const double raw = std::max(span, 1e-9) / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  return decade * (raw <= decade ? 1.0 : raw <= 2 * decade ? 2.0 : raw <= 5 * decade ? 5.0 : 10.0);
}

// A linear axis from 0 (or the data's minimum if negative) to a round number.
void linearRange(double lo, double hi, double& yMin, double& yMax) {
  yMin = std::min(0.0, lo);
  const double step = niceStep(hi - yMin);
  yMin = std::floor(yMin / step) * step;
  yMax = std::ceil(hi / step) * step;
  if (yMax <= yMin) yMax = yMin + step;
}

struct Axes {
  const PlotSpec& spec;
  double xMin, xMax, yMin, yMax;
  double fx(double x) const {
    const double a = spec.logX ? std::log10(x) : x, lo = spec.logX ? std::log10(xMin) : xMin,
                 hi = spec.logX ? std::log10(xMax) : xMax;
    return hi > lo ? (a - lo) / (hi - lo) : 0.5;
  }
  double fy(double y) const {
    const double a = spec.logY ? std::log10(y) : y, lo = spec.logY ? std::log10(yMin) : yMin,
                 hi = spec.logY ? std::log10(yMax) : yMax;
    return hi > lo ? std::clamp((a - lo) / (hi - lo), -0.02, 1.02) : 0.5;
  }
  Vec2f at(double x, double y) const {
    return Vec2f(static_cast<float>(kLeft + fx(x) * (spec.width - kLeft - kRight)),
                 static_cast<float>(spec.height - kBottom - fy(y) * (spec.height - kTop - kBottom)));
  }
};

void drawYTicks(RgbImage& image, const Axes& ax) {
  std::vector<double> ticks;
  if (ax.spec.logY) {
    for (double d = ax.yMin; d <= ax.yMax * 1.0001; d *= 10.0) ticks.push_back(d);
  } else {
    const double step = niceStep(ax.yMax - ax.yMin);
    for (double v = std::ceil(ax.yMin / step - 1e-9) * step; v <= ax.yMax + step * 1e-6; v += step) ticks.push_back(v);
  }
  for (double v : ticks) {
    const Vec2f a = ax.at(ax.xMin, v), b = ax.at(ax.xMax, v);
    drawLine(image, a, b, kGrey, 1.0f);
    const std::string t = tickText(v);
    drawLabel(image, kLeft - 12 - 12 * static_cast<int>(t.size()), static_cast<int>(a.y()) - 7, t.c_str(),
              kBlack, 2);
  }
}

void drawXTicks(RgbImage& image, const Axes& ax, std::vector<double> ticks) {
  std::sort(ticks.begin(), ticks.end());
  ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
  // Label every n-th tick so that at most 12 labels share the axis.
  const std::size_t every = std::max<std::size_t>(1, (ticks.size() + 11) / 12);
  int lastRight = -1000;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const Vec2f base = ax.at(ticks[i], ax.yMin);
    drawLine(image, base, Vec2f(base.x(), base.y() + 6.0f), kBlack, 2.0f);
    const std::string t = tickText(ticks[i]);
    const int w = 12 * static_cast<int>(t.size());
    const int x = static_cast<int>(base.x()) - w / 2;
    if (i % every != 0 || x < lastRight + 8) continue;  // no overlapping labels
    drawLabel(image, x, ax.spec.height - kBottom + 12, t.c_str(), kBlack, 2);
    lastRight = x + w;
  }
}

}  // namespace

RgbImage plotLines(const PlotSpec& spec, std::span<const PlotSeries> series) {
  RgbImage image(spec.width, spec.height);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = 255;
    }
  double xMin = std::numeric_limits<double>::infinity(), xMax = -xMin, yLo = xMin, yHi = -xMin;
  std::vector<double> xTicks = spec.xTicks;
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!drawable(s.x[i], spec.logX) || !drawable(s.y[i], spec.logY)) continue;
      xMin = std::min(xMin, s.x[i]);
      xMax = std::max(xMax, s.x[i]);
      yLo = std::min(yLo, s.y[i]);
      yHi = std::max(yHi, s.y[i]);
      if (spec.xTicks.empty()) xTicks.push_back(s.x[i]);
    }
  for (double t : spec.xTicks)
    if (drawable(t, spec.logX)) xMin = std::min(xMin, t), xMax = std::max(xMax, t);
  if (!(xMin <= xMax)) xMin = 1.0, xMax = 10.0, yLo = 1.0, yHi = 10.0;  // nothing drawable
  double yMin = spec.yMin, yMax = spec.yMax;
  if (!(yMin < yMax)) {
    if (spec.logY) {
      yMin = std::pow(10.0, std::floor(std::log10(yLo)));
      yMax = std::pow(10.0, std::ceil(std::log10(yHi)));
      if (yMax <= yMin) yMax = yMin * 10.0;
    } else {
      linearRange(yLo, yHi, yMin, yMax);
    }
  }
  const Axes ax{spec, xMin, xMax, yMin, yMax};
  drawYTicks(image, ax);
  std::vector<double> ticks;
  for (double t : xTicks)
    if (drawable(t, spec.logX)) ticks.push_back(t);
  drawXTicks(image, ax, ticks);
  drawLine(image, ax.at(xMin, yMin), ax.at(xMax, yMin), kBlack, 2.0f);
  drawLine(image, ax.at(xMin, yMin), ax.at(xMin, yMax), kBlack, 2.0f);

  int legendX = kLeft;
  for (const PlotSeries& s : series) {
    bool havePrevious = false;
    Vec2f previous;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!drawable(s.x[i], spec.logX) || !drawable(s.y[i], spec.logY)) continue;
      const Vec2f p = ax.at(s.x[i], s.y[i]);
      if (havePrevious) drawLine(image, previous, p, s.colour, s.lineWidth);
      drawDisc(image, p, s.markerRadius, s.colour);
      previous = p;
      havePrevious = true;
    }
    drawLine(image, Vec2f(static_cast<float>(legendX), 47.0f), Vec2f(static_cast<float>(legendX + 30), 47.0f),
             s.colour, 4.0f);
    drawLabel(image, legendX + 38, 40, s.name.c_str(), kBlack, 2);
    legendX += 38 + 12 * static_cast<int>(s.name.size()) + 30;
  }
  drawLabel(image, kLeft, 12, spec.title.c_str(), kBlack, 2);
  drawLabel(image, kLeft + (spec.width - kLeft - kRight) / 2 - 6 * static_cast<int>(spec.xLabel.size()),
            spec.height - 28, spec.xLabel.c_str(), kBlack, 2);
  // The y label goes above the axis (the font cannot be rotated).
  drawLabel(image, 8, kTop - 26, spec.yLabel.c_str(), kBlack, 2);
  return image;
}

}  // namespace chromocap::eval
