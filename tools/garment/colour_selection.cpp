#include "colour_selection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace chromocap::garment {
namespace {

using Bits = std::uint64_t;

Status checkArguments(const DistanceMatrix& m, int k) {
  if (m.n < 2 || m.n > 64) return Status::error("colour selection needs 2..64 colours (got " + std::to_string(m.n) + ")");
  if (k < 2 || k > m.n)
    return Status::error("cannot choose " + std::to_string(k) + " of " + std::to_string(m.n) + " colours");
  return Status::ok();
}

// Branch and bound for a clique of `k` in the graph `adjacent` (bitsets): pick vertices in
// increasing order from `candidates`; prune when even all candidates cannot complete it.
class CliqueSearch {
 public:
  CliqueSearch(const std::vector<Bits>& adjacent, int k) : adjacent_(adjacent), k_(k) {}

  bool find(std::vector<int>& clique) {
    chosen_.clear();
    const Bits all = adjacent_.size() == 64 ? ~Bits{0} : ((Bits{1} << adjacent_.size()) - 1);
    if (!extend(all)) return false;
    clique = chosen_;
    return true;
  }
  std::uint64_t nodes() const { return nodes_; }

 private:
  bool extend(Bits candidates) {
    ++nodes_;
    if (static_cast<int>(chosen_.size()) == k_) return true;
    while (candidates) {
      if (static_cast<int>(chosen_.size()) + std::popcount(candidates) < k_) return false;
      const int v = std::countr_zero(candidates);
      candidates &= candidates - 1;
      chosen_.push_back(v);
      // Later vertices only: every clique is found once, in increasing order.
      if (extend(candidates & adjacent_[static_cast<std::size_t>(v)])) return true;
      chosen_.pop_back();
    }
    return false;
  }

  const std::vector<Bits>& adjacent_;
  int k_;
  std::vector<int> chosen_;
  std::uint64_t nodes_ = 0;
};

}  // namespace

double colourDistance(const ChromaGaussian& a, const ChromaGaussian& b) {
  const Eigen::Matrix2d ia = a.covariance.inverse();
  const Eigen::Matrix2d ib = b.covariance.inverse();
  // §3.1: p* = argmin |p - mu_a|^2_A + |p - mu_b|^2_B, a linear solve.
  const Eigen::Vector2d p = (ia + ib).ldlt().solve(ia * a.mean + ib * b.mean);
  const Eigen::Vector2d da = p - a.mean, db = p - b.mean;
  return std::sqrt(da.dot(ia * da)) + std::sqrt(db.dot(ib * db));
}

DistanceMatrix chartDistances(const ChartModel& model) {
  DistanceMatrix m;
  m.n = static_cast<int>(model.hues.size());
  m.d.assign(static_cast<std::size_t>(m.n * m.n), 0.0);
  for (int i = 0; i < m.n; ++i)
    for (int j = i + 1; j < m.n; ++j) {
      const double d = colourDistance(model.hues[static_cast<std::size_t>(i)], model.hues[static_cast<std::size_t>(j)]);
      m.d[static_cast<std::size_t>(i * m.n + j)] = m.d[static_cast<std::size_t>(j * m.n + i)] = d;
    }
  return m;
}

Result<DistanceMatrix> worstCase(const std::vector<DistanceMatrix>& matrices) {
  if (matrices.empty()) return Result<DistanceMatrix>::error("no distance matrices to combine");
  DistanceMatrix out = matrices.front();
  for (const DistanceMatrix& m : matrices) {
    if (m.n != out.n) return Result<DistanceMatrix>::error("chart models of different sizes");
    for (std::size_t i = 0; i < out.d.size(); ++i) out.d[i] = std::min(out.d[i], m.d[i]);
  }
  return out;
}

Selection scoreSubset(const DistanceMatrix& m, std::vector<int> members) {
  std::sort(members.begin(), members.end());
  Selection s;
  s.separation = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < members.size(); ++a)
    for (std::size_t b = a + 1; b < members.size(); ++b) {
      const double d = m.at(members[a], members[b]);
      if (d < s.separation) {
        s.separation = d;
        s.closestA = members[a];
        s.closestB = members[b];
      }
    }
  s.members = std::move(members);
  return s;
}

Result<Selection> selectColours(const DistanceMatrix& m, int k) {
  if (Status s = checkArguments(m, k); !s) return s;
  std::vector<double> levels;
  for (int i = 0; i < m.n; ++i)
    for (int j = i + 1; j < m.n; ++j) levels.push_back(m.at(i, j));
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());

  std::uint64_t nodes = 0;
  std::vector<int> best;
  auto feasible = [&](double t, std::vector<int>& clique) {
    std::vector<Bits> adjacent(static_cast<std::size_t>(m.n), 0);
    for (int i = 0; i < m.n; ++i)
      for (int j = 0; j < m.n; ++j)
        if (i != j && m.at(i, j) >= t) adjacent[static_cast<std::size_t>(i)] |= Bits{1} << j;
    CliqueSearch search(adjacent, k);
    const bool found = search.find(clique);
    nodes += search.nodes();
    return found;
  };
  // levels[0] is always feasible (every pair qualifies). Invariant: levels[lo] feasible,
  // levels[hi] infeasible (hi == size means "beyond the largest").
  std::size_t lo = 0, hi = levels.size();
  if (!feasible(levels[0], best)) return Result<Selection>::error("internal: the lowest level must be feasible");
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    std::vector<int> clique;
    if (feasible(levels[mid], clique)) {
      lo = mid;
      best = std::move(clique);
    } else {
      hi = mid;
    }
  }
  Selection s = scoreSubset(m, best);
  s.nodes = nodes;
  return s;
}

Result<Selection> bruteForceSelection(const DistanceMatrix& m, int k) {
  if (Status s = checkArguments(m, k); !s) return s;
  std::vector<int> index(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) index[static_cast<std::size_t>(i)] = i;
  Selection best;
  best.separation = -1.0;
  std::uint64_t subsets = 0;
  while (true) {
    ++subsets;
    Selection s = scoreSubset(m, index);
    if (s.separation > best.separation) best = std::move(s);
    // Next combination in lexicographic order.
    int i = k - 1;
    while (i >= 0 && index[static_cast<std::size_t>(i)] == m.n - k + i) --i;
    if (i < 0) break;
    ++index[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < k; ++j) index[static_cast<std::size_t>(j)] = index[static_cast<std::size_t>(j - 1)] + 1;
  }
  best.nodes = subsets;
  return best;
}

}  // namespace chromocap::garment
