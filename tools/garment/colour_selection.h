// §3.1 colour selection: the subset of k chart hues whose closest pair is farthest apart.
//
// The distance between two colours is §3.1's: p* minimises the sum of squared Mahalanobis
// distances to the two Gaussians, and d(c1, c2) = |p* - mu1|_S1 + |p* - mu2|_S2 (in standard
// deviations; for equal covariances it is the Mahalanobis distance between the means).
// The selection S* = argmax over k-subsets of min over pairs d(ci, cj) is found EXACTLY:
// the optimum S is one of the n(n-1)/2 pair distances, and S >= t holds exactly when the graph
// joining the pairs with d >= t has a k-clique. A binary search over the sorted distances with
// a bitset branch-and-bound clique search answers C(36, 10) = 254,186,856 subsets in
// milliseconds; bruteForceSelection enumerates every subset (the test's reference).
#pragma once

#include "hue_chart.h"

#include "chromocap/status.h"

#include <cstdint>
#include <vector>

namespace chromocap::garment {

double colourDistance(const ChromaGaussian& a, const ChromaGaussian& b);

// Symmetric n x n, row-major, zero diagonal.
struct DistanceMatrix {
  int n = 0;
  std::vector<double> d;
  double at(int i, int j) const { return d[static_cast<std::size_t>(i * n + j)]; }
};
DistanceMatrix chartDistances(const ChartModel& model);
// Element-wise minimum: the worst case over several measurements (illuminants) of one chart.
// All must have the same size.
Result<DistanceMatrix> worstCase(const std::vector<DistanceMatrix>& matrices);

struct Selection {
  std::vector<int> members;  // ascending hue indices
  double separation = 0.0;   // min pairwise distance within the subset (sigma)
  int closestA = -1, closestB = -1;  // the pair that sets it
  std::uint64_t nodes = 0;   // search nodes visited (branch and bound) or subsets (brute force)
};

// The exact max-min k-subset of 2 <= k <= n <= 64 colours.
Result<Selection> selectColours(const DistanceMatrix& distances, int k);
// The same by enumerating all C(n, k) subsets; for tests on small charts.
Result<Selection> bruteForceSelection(const DistanceMatrix& distances, int k);

// min over pairs of `members`, with the pair that attains it.
Selection scoreSubset(const DistanceMatrix& distances, std::vector<int> members);

}  // namespace chromocap::garment
