// Writes the chapter-4 measurements (ch4_measure.h) as files a reader and a script can use:
//
//   rank_vs_bits.csv   code,bits,mean_rank,std_rank,median_rank          (Figure 4-6)
//   recall_vs_k.csv    k,recall_nn_pct,recall_top10_pct,exact_distances_per_query,median_us,blend10_mm
//   speedup.csv        criterion,k,hamming_median_us,brute_median_us,speedup,exact_scan_median_us,speedup_over_scan
//   metric.csv         metric,mean_pose_mm,std_pose_mm,median_pose_mm    (Hausdorff-like vs L2)
//   blending.csv       k,exact_mean_mm,exact_median_mm,exact_gain_pct,hamming_mean_mm,hamming_median_mm,hamming_gain_pct
//   queries.csv        one row per query (indices and distances; see the header row)
//   rank_vs_bits.png, recall_vs_k.png, blending.png
//   chapter4.md        the tables, the thesis' values beside ours, and the definitions
//
// Every file is written atomically. Times appear only in recall_vs_k.csv, speedup.csv and the
// markdown; the rest is byte-identical between runs on the same inputs.
#pragma once

#include "ch4_measure.h"

#include "chromocap/status.h"

#include <string>

namespace chromocap::eval::ch4 {

struct ReportSource {
  std::string databasePath;
  std::string queriesPath;
  std::uint64_t querySeed = 0;  // the query database's builder seed
};

// The markdown document (chapter4.md).
std::string chapter4Markdown(const Results& results, const ReportSource& source);

// Creates `directory` if needed and writes every file listed above into it.
Status writeChapter4Report(const Results& results, const ReportSource& source,
                           const std::string& directory);

}  // namespace chromocap::eval::ch4
