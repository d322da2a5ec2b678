#include "ch4_report.h"

#include "assets.h"
#include "ch4_format.h"
#include "plot.h"

#include "chromocap/platform/png_file.h"
#include "chromocap/tiny_distance.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace chromocap::eval::ch4 {

namespace {

std::string rankCsv(const Results& r) {
  std::string s = "code,bits,mean_rank,std_rank,median_rank\n";
  for (const char* code : {"learned", "random"})
    for (const RankRow& row : r.ranks) {
      const Stats& st = code[0] == 'l' ? row.learned : row.random;
      s += format("%s,%zu,%.3f,%.3f,%.1f\n", code, row.bits, st.mean, st.stddev, st.median);
    }
  return s;
}

std::string recallCsv(const Results& r) {
  std::string s = "k,recall_nn_pct,recall_top10_pct,exact_distances_per_query,median_us,blend10_mm\n";
  for (std::size_t i = 0; i < r.recall.size(); ++i) {
    const RecallRow& row = r.recall[i];
    s += format("%zu,%.2f,%.2f,%.2f,%.1f,%.3f\n", row.rerank, row.recallPct, row.top10Pct,
                row.exactDistancesPerQuery, row.medianUs, r.speed.blend10Mm[i]);
  }
  return s;
}

std::string speedCsv(const Results& r) {
  const SpeedUp& s = r.speed;
  std::string out = "criterion,k,hamming_median_us,brute_median_us,speedup,exact_scan_median_us,speedup_over_scan\n";
  auto row = [&](const char* name, std::size_t k, double us) {
    out += format("%s,%zu,%.1f,%.1f,%.2f,%.1f,%.2f\n", name, k, us, s.bruteMedianUs, us > 0 ? s.bruteMedianUs / us : 0.0,
                  s.exactScanMedianUs, us > 0 ? s.exactScanMedianUs / us : 0.0);
  };
  row("recall_100pct", s.recallK, s.recallUs);
  row("blend10_within_1pct", s.blendK, s.blendUs);
  for (std::size_t i = 0; i < r.recall.size(); ++i)
    if (r.recall[i].rerank == r.options.blendRerank) row("fixed_k", r.recall[i].rerank, s.interleavedUs[i]);
  return out;
}

std::string metricCsv(const Results& r) {
  const MetricRow& m = r.metric;
  return "metric,mean_pose_mm,std_pose_mm,median_pose_mm\n" +
         format("hausdorff,%.3f,%.3f,%.3f\n", m.hausdorffMm.mean, m.hausdorffMm.stddev, m.hausdorffMm.median) +
         format("l2,%.3f,%.3f,%.3f\n", m.l2Mm.mean, m.l2Mm.stddev, m.l2Mm.median);
}

std::string blendCsv(const Results& r) {
  std::string s = "k,exact_mean_mm,exact_median_mm,exact_gain_pct,hamming_mean_mm,hamming_median_mm,hamming_gain_pct\n";
  for (const BlendRow& b : r.blend)
    s += format("%zu,%.3f,%.3f,%.2f,%.3f,%.3f,%.2f\n", b.k, b.exactMm.mean, b.exactMm.median, b.exactGainPct,
                b.hammingMm.mean, b.hammingMm.median, b.hammingGainPct);
  return s;
}

std::string queriesCsv(const Results& r) {
  std::string s = "query,exact_index,exact_px,exact_l2_px,exact_pose_mm,l2_index,l2_px,l2_hausdorff_px,l2_pose_mm";
  for (std::size_t b : r.codeBits) s += format(",rank_learned_%zu", b);
  for (const RecallRow& row : r.recall) s += format(",hamming_index_k%zu", row.rerank);
  for (std::size_t k : r.options.blendK) s += format(",blend%zu_mm", k);
  s += '\n';
  for (std::size_t q = 0; q < r.perQuery.size(); ++q) {
    const QueryRecord& x = r.perQuery[q];
    s += format("%zu,%u,%.4f,%.0f,%.3f,%u,%.0f,%.4f,%.3f", q, x.exact.index, tinyDistanceToPixels(x.exact.distance),
                tinyDistanceToPixels(x.exactL2), x.exactPoseMm, x.l2.index, tinyDistanceToPixels(x.l2.distance),
                tinyDistanceToPixels(x.l2Hausdorff), x.l2PoseMm);
    for (double rank : x.learnedRank) s += format(",%.1f", rank);
    for (const Neighbour& n : x.hammingBest) s += format(",%u", n.index);
    for (float mm : x.blendMm) s += format(",%.3f", mm);
    s += '\n';
  }
  return s;
}

constexpr Rgb kBlue{30, 80, 220}, kRed{220, 40, 40}, kGreen{20, 150, 60};

RgbImage rankPlot(const Results& r) {
  PlotSeries learned{"LEARNED STUMPS", kBlue, {}, {}}, random{"RANDOM STUMPS", kRed, {}, {}};
  for (const RankRow& row : r.ranks) {
    learned.x.push_back(static_cast<double>(row.bits));
    learned.y.push_back(row.learned.mean);
    random.x.push_back(static_cast<double>(row.bits));
    random.y.push_back(row.random.mean);
  }
  PlotSeries thesis{"THESIS AT 192", kGreen, {192.0}, {16.0}};
  PlotSpec spec;
  spec.title = "FIGURE 4-6: MEAN RANK OF THE TRUE NN VS CODE LENGTH";
  spec.xLabel = "CODE LENGTH - BITS";
  spec.yLabel = "MEAN RANK - LOG";
  spec.logY = true;
  const PlotSeries all[] = {learned, random, thesis};
  return plotLines(spec, all);
}

RgbImage recallPlot(const Results& r) {
  PlotSeries nn{"EXACT NN FOUND", kBlue, {}, {}}, top10{"EXACT 10 NEAREST FOUND", kRed, {}, {}};
  for (const RecallRow& row : r.recall) {
    nn.x.push_back(static_cast<double>(row.rerank));
    nn.y.push_back(row.recallPct);
    top10.x.push_back(static_cast<double>(row.rerank));
    top10.y.push_back(row.top10Pct);
  }
  PlotSpec spec;
  spec.title = "RECALL OF THE HAMMING LOOKUP VS RE-RANK K";
  spec.xLabel = "RE-RANKED CANDIDATES K - LOG";
  spec.yLabel = "PERCENT OF QUERIES";
  spec.logX = true;
  // From a multiple of 5 below the lowest recall to 100%: the interesting part is near the top.
  double lowest = 100.0;
  for (const RecallRow& row : r.recall) lowest = std::min({lowest, row.recallPct, row.top10Pct});
  spec.yMin = std::max(0.0, 5.0 * std::floor((lowest - 0.5) / 5.0));
  spec.yMax = 100.0;
  const PlotSeries all[] = {nn, top10};
  return plotLines(spec, all);
}

RgbImage blendPlot(const Results& r) {
  // The two curves often coincide: the Hamming one is drawn wide, underneath.
  PlotSeries exact{"EXACT NEIGHBOURS", kBlue, {}, {}},
      hamming{"HAMMING K " + std::to_string(r.options.blendRerank), kRed, {}, {}, 9.0f, 8.0f};
  for (const BlendRow& b : r.blend) {
    exact.x.push_back(static_cast<double>(b.k));
    exact.y.push_back(b.exactMm.mean);
    hamming.x.push_back(static_cast<double>(b.k));
    hamming.y.push_back(b.hammingMm.mean);
  }
  PlotSpec spec;
  spec.title = "EQ. 4.1 BLENDING: MEAN POSE ERROR VS K";
  spec.xLabel = "NEIGHBOURS BLENDED K";
  spec.yLabel = "POSE ERROR - MM";
  const PlotSeries all[] = {hamming, exact};
  return plotLines(spec, all);
}

}  // namespace

Status writeChapter4Report(const Results& results, const ReportSource& source,
                           const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) return Status::error(directory + ": cannot create: " + ec.message());
  const std::string d = directory + "/";
  const std::pair<const char*, std::string> texts[] = {
      {"rank_vs_bits.csv", rankCsv(results)},   {"recall_vs_k.csv", recallCsv(results)},
      {"speedup.csv", speedCsv(results)},       {"metric.csv", metricCsv(results)},
      {"blending.csv", blendCsv(results)},      {"queries.csv", queriesCsv(results)},
      {"chapter4.md", chapter4Markdown(results, source)}};
  for (const auto& [name, text] : texts)
    if (Status s = writeTextFile(d + name, text); !s) return s;
  const std::pair<const char*, RgbImage> images[] = {
      {"rank_vs_bits.png", rankPlot(results)},
      {"recall_vs_k.png", recallPlot(results)},
      {"blending.png", blendPlot(results)}};
  for (const auto& [name, image] : images)
    if (Status s = platform::writePng(d + name, image.view()); !s) return s;
  return Status::ok();
}

}  // namespace chromocap::eval::ch4
