// chapter4.md: the chapter-4 tables with the thesis' values beside ours (ch4_report.h).
#include "ch4_format.h"
#include "ch4_report.h"

#include <algorithm>

namespace chromocap::eval::ch4 {

namespace {

// Thesis values (Wang 2011): §4.2 rank at 192 bits and speed-up, §4.1.3 L2, §4.1.4 blending.
constexpr double kThesisRankMean = 16, kThesisRankStd = 78, kThesisSpeedUp = 50, kThesisL2Closer = 12;
struct ThesisBlend { std::size_t k; double gainPct; };
constexpr ThesisBlend kThesisBlend[] = {{5, 27.1}, {10, 28.3}, {15, 27.7}, {25, 26.9}};

std::string speedText(std::size_t k, double speedUp) {
  return k == 0 ? std::string("not reached for any K measured") : format("%.0fx at K = %zu", speedUp, k);
}

std::string summary(const Results& r) {
  std::string s = "## Thesis vs ours\n\n| claim | thesis | ours |\n|---|---|---|\n";
  if (!r.ranks.empty()) {
    const RankRow& top = r.ranks.back();
    s += format("| rank of the true NN, mean / std, %zu-bit learned code (§4.2, Figure 4-6) | %.0f / %.0f at 192 bits | "
                "%.1f / %.1f (random stumps: %.1f / %.1f) |\n",
                top.bits, kThesisRankMean, kThesisRankStd, top.learned.mean, top.learned.stddev,
                top.random.mean, top.random.stddev);
  }
  for (const RecallRow& row : r.recall)
    if (row.rerank == r.options.blendRerank)
      s += format("| re-rank of the top %zu returns the exact NN (§4.2) | \"to robustly obtain the true nearest "
                  "neighbor\" | %.1f%% of queries |\n",
                  row.rerank, row.recallPct);
  const SpeedUp& sp = r.speed;
  s += format("| speed-up of codes + re-rank over brute force (§4.2) | about %.0fx | %s (smallest K with 100%% "
              "recall); %s (smallest K whose blend is within 1%%); over the exact scan with the re-rank's "
              "representation: %.1fx and %.1fx |\n",
              kThesisSpeedUp, speedText(sp.recallK, sp.recallSpeedUp).c_str(),
              speedText(sp.blendK, sp.blendSpeedUp).c_str(), sp.recallSpeedUpOverScan, sp.blendSpeedUpOverScan);
  s += format("| pose distance of the NN, Hausdorff-like vs L2 (§4.1.3) | about %.0f%% closer | %.1f%% closer "
              "(%.1f mm vs %.1f mm) |\n",
              kThesisL2Closer, r.metric.closerPct, r.metric.hausdorffMm.mean, r.metric.l2Mm.mean);
  std::string thesis, ours;
  for (const ThesisBlend& t : kThesisBlend)
    for (const BlendRow& b : r.blend)
      if (b.k == t.k) {
        thesis += format("%s%zu: %.1f%%", thesis.empty() ? "" : ", ", t.k, t.gainPct);
        ours += format("%s%zu: %.1f%%", ours.empty() ? "" : ", ", b.k, b.exactGainPct);
      }
  if (!ours.empty())
    s += "| pose accuracy gain of Eq. 4.1 blending over k = 1 (§4.1.4) | " + thesis + " | " + ours + " |\n";
  return s + "\n";
}

std::string rankSection(const Results& r) {
  std::string s =
      "## Figure 4-6: rank of the true NN vs code length\n\n![rank vs bits](rank_vs_bits.png)\n\n"
      "Rank: 1-based position of the exact NN (brute force, Hausdorff-like distance) when every entry is "
      "sorted by Hamming distance to the query's code; entries tied with it count half. A learned code of L "
      "bits is the first L bits of the stored code (GentleBoost is greedy, so that is the L-round code). "
      "Random: stumps on uniformly drawn varying features, uniform thresholds (dbbuild::randomStumps, seed " +
      format("%llu).\n\n", static_cast<unsigned long long>(r.options.randomStumpSeed)) +
      "| bits | learned: mean | std | median | random: mean | std | median |\n|---|---|---|---|---|---|---|\n";
  for (const RankRow& row : r.ranks)
    s += format("| %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", row.bits, row.learned.mean,
                row.learned.stddev, row.learned.median, row.random.mean, row.random.stddev, row.random.median);
  return s + "\n";
}

std::string recallSection(const Results& r) {
  std::string s =
      "## Recall and time vs re-rank K\n\n![recall vs K](recall_vs_k.png)\n\n"
      "HammingLookup with re-rank K (features, code, Hamming top-K over every code, exact re-rank, best 10). "
      "*Exact NN found*: its best neighbour is the brute-force NN (true exactly when the NN is among the K "
      "candidates). *Exact 10 found*: mean fraction of the brute-force 10 nearest among its 10. Times: median "
      "wall time of one search, one thread. *Blend*: mean pose error of the Eq. 4.1 blend of its 10.\n\n"
      "| K | exact NN found | exact 10 found | exact d(q→e) per query | median µs | blend of 10, mm |\n"
      "|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.recall.size(); ++i) {
    const RecallRow& row = r.recall[i];
    s += format("| %zu | %.1f%% | %.1f%% | %.1f | %.0f | %.2f |\n", row.rerank, row.recallPct, row.top10Pct,
                row.exactDistancesPerQuery, row.medianUs, r.speed.blend10Mm[i]);
  }
  s += format("\nBrute force (BruteForceLookup, k = 10, one thread): median %.0f µs per search over the first "
              "%zu queries; the exact scan with the re-rank's representation: %.0f µs. The blend of the exact 10 "
              "nearest: %.2f mm.\n\n",
              r.speed.bruteMedianUs, std::min(r.options.timedQueries, r.queries), r.speed.exactScanMedianUs,
              r.speed.exactBlendErrorMm);
  return s;
}

std::string speedSection(const Results& r) {
  const SpeedUp& sp = r.speed;
  std::string s =
      "## Speed-up at equal accuracy\n\n"
      "Two definitions of equal accuracy, each taking the smallest K measured that meets it:\n\n"
      "- *recall*: the Hamming lookup returned the exact NN for 100% of the queries;\n"
      "- *blend*: the mean pose error of the Eq. 4.1 blend of the lookup's 10 neighbours is at most 1% above "
      "that of the exact 10 nearest (the tracker's output, not only its first neighbour).\n\n"
      "Two baselines, both exact, one thread, k = 10: *brute force* is BruteForceLookup (§4.1.3's search: "
      "every entry, a distance field for each entry that survives the one-sided bound); *exact scan* is the "
      "re-rank's representation (CandidateReranker, core/src/codes/colour_masks.h) applied to every entry. "
      "All three are timed on the first " + format("%zu", std::min(r.options.timedQueries, r.queries)) +
      " queries, interleaved (each query: brute force, exact scan, then the Hamming lookup at every K), so "
      "that the shared machine's changing load affects them alike; the Hamming times here are those "
      "medians, not the recall table's.\n\n"
      "| criterion | K | Hamming median µs | brute force median µs | speed-up | exact scan median µs | speed-up |\n"
      "|---|---|---|---|---|---|---|\n";
  auto row = [&](const char* name, std::size_t k, double us) {
    if (k == 0) {
      s += format("| %s | none of the K measured | | %.0f | | %.0f | |\n", name, sp.bruteMedianUs, sp.exactScanMedianUs);
      return;
    }
    s += format("| %s | %zu | %.0f | %.0f | %.0fx | %.0f | %.1fx |\n", name, k, us, sp.bruteMedianUs,
                us > 0 ? sp.bruteMedianUs / us : 0.0, sp.exactScanMedianUs, us > 0 ? sp.exactScanMedianUs / us : 0.0);
  };
  row("recall 100%", sp.recallK, sp.recallUs);
  row("blend within 1%", sp.blendK, sp.blendUs);
  for (std::size_t i = 0; i < r.recall.size(); ++i)
    if (r.recall[i].rerank == r.options.blendRerank) row("the tracker's K", r.recall[i].rerank, sp.interleavedUs[i]);
  return s + "\n";
}

std::string metricSection(const Results& r) {
  const MetricRow& m = r.metric;
  std::string s =
      "## Hausdorff-like distance vs L2 (§4.1.3)\n\n"
      "L2 on id maps: the number of tiny pixels whose colour ids differ (glove or background; "
      "tinyL2Distance). The squared Euclidean distance between the one-hot colour encodings of two id maps "
      "is exactly twice that, so both pick the same neighbour; ties go to the lower index. Each distance's "
      "NN over the whole database, scored by its pose error.\n\n"
      "| image distance | NN pose error: mean mm | std | median |\n|---|---|---|---|\n";
  s += format("| Hausdorff-like | %.2f | %.2f | %.2f |\n| L2 | %.2f | %.2f | %.2f |\n\n", m.hausdorffMm.mean,
              m.hausdorffMm.stddev, m.hausdorffMm.median, m.l2Mm.mean, m.l2Mm.stddev, m.l2Mm.median);
  s += format("The Hausdorff-like NN is %.1f%% closer in pose (difference of the means over the L2 mean); both "
              "distances retrieve the same entry for %.1f%% of the queries.\n\n",
              m.closerPct, m.sameNnPct);
  return s;
}

std::string blendSection(const Results& r) {
  std::string s = format(
      "## Blending (§4.1.4, Eq. 4.1)\n\n![blending](blending.png)\n\n"
      "Eq. 4.1 blend (blendNeighbours: sigma = mean neighbour distance) of the k nearest, for the exact "
      "neighbours (brute force) and for HammingLookup with K = %zu. Gain: reduction of the mean pose error "
      "relative to k = 1.\n\n"
      "| k | exact: mean mm | median | gain over k = 1 | Hamming K = %zu: mean mm | median | gain |\n"
      "|---|---|---|---|---|---|---|\n",
      r.options.blendRerank, r.options.blendRerank);
  for (const BlendRow& b : r.blend)
    s += format("| %zu | %.2f | %.2f | %.1f%% | %.2f | %.2f | %.1f%% |\n", b.k, b.exactMm.mean, b.exactMm.median,
                b.exactGainPct, b.hammingMm.mean, b.hammingMm.median, b.hammingGainPct);
  return s + "\n";
}

}  // namespace

std::string chapter4Markdown(const Results& r, const ReportSource& source) {
  std::string s =
      "# Chapter 4 on our data: codes, recall, speed-up, image distance, blending\n\n"
      "Written by `chromocap figure chapter4` (tools/figures/chapter4.sh regenerates everything from a "
      "clean build). Thesis: Wang 2011, §4.1.3, §4.1.4 and §4.2.\n\n";
  s += format("- Database: `%s`, %zu entries, %u-bit learned codes.\n", source.databasePath.c_str(), r.entries,
              r.storedCodeBits);
  s += format("- Queries: the first %zu entries of `%s` (builder seed %llu): another seed's natural poses and "
              "orientations, so no query is a database entry or a training pair. Their tiny images are the "
              "queries, their poses the truth.\n",
              r.queries, source.queriesPath.c_str(), static_cast<unsigned long long>(source.querySeed));
  s += "- Pose error (Figure 4-5's pose distance, tools/common/coverage.h): RMS vertex distance in mm between "
       "the posed hands, wrist at the origin, global rotation included.\n";
  s += format("- Hamming kernel: %s. Accuracy numbers are deterministic; times are wall time and vary.\n\n",
              r.kernel.c_str());
  return s + summary(r) + rankSection(r) + recallSection(r) + speedSection(r) + metricSection(r) + blendSection(r);
}

}  // namespace chromocap::eval::ch4
