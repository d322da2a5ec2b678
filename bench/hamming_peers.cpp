#include "hamming_peers.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

#if BENCH_HAVE_FAISS
#include <faiss/IndexBinaryFlat.h>
#include <omp.h>
#endif
#if BENCH_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/features2d.hpp>
#endif

namespace chromocap::bench {

void HammingProblem::Free::operator()(std::uint64_t* p) const {
  ::operator delete[](p, std::align_val_t{64});
}

HammingProblem HammingProblem::random(std::size_t n, std::size_t words, std::size_t k,
                                      std::size_t numQueries, std::uint64_t seed) {
  HammingProblem p;
  p.n = n;
  p.words = words;
  p.k = k;
  p.numQueries = numQueries;
  p.codes_.reset(static_cast<std::uint64_t*>(
      ::operator new[](n * words * sizeof(std::uint64_t), std::align_val_t{64})));
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < n * words; ++i) p.codes_[i] = rng();
  p.queries.resize(numQueries * words);
  for (auto& q : p.queries) q = rng();
  return p;
}

namespace {

class ChromocapPeer final : public HammingPeer {
 public:
  ChromocapPeer(const HammingProblem& p, HammingKernel kernel)
      : p_(p), kernel_(kernel), out_(p.k) {}
  std::string name() const override { return std::string("chromocap/") + kernelName(kernel_); }
  void search(const std::uint64_t* query, std::vector<std::uint32_t>& distances) override {
    const std::size_t got =
        hammingTopKWith(kernel_, p_.codes(), p_.n, p_.words, query, p_.k, out_.data());
    distances.resize(got);
    for (std::size_t i = 0; i < got; ++i) distances[i] = out_[i].distance;
  }

 private:
  const HammingProblem& p_;
  HammingKernel kernel_;
  std::vector<HammingCandidate> out_;
};

#if BENCH_HAVE_FAISS
// faiss::IndexBinaryFlat as documented: d in bits, add() the codes (copied into the index),
// search() with nq = 1; default settings (use_heap = true). One OpenMP thread.
class FaissPeer final : public HammingPeer {
 public:
  explicit FaissPeer(const HammingProblem& p)
      : k_(p.k), index_(static_cast<faiss::IndexBinary::idx_t>(64 * p.words)), dist_(p.k), labels_(p.k) {
    omp_set_num_threads(1);
    index_.add(static_cast<faiss::IndexBinary::idx_t>(p.n), reinterpret_cast<const std::uint8_t*>(p.codes()));
  }
  std::string name() const override { return "faiss/IndexBinaryFlat"; }
  void search(const std::uint64_t* query, std::vector<std::uint32_t>& distances) override {
    index_.search(1, reinterpret_cast<const std::uint8_t*>(query), static_cast<faiss::IndexBinary::idx_t>(k_),
                  dist_.data(), labels_.data());
    distances.assign(dist_.begin(), dist_.end());
  }

 private:
  std::size_t k_;
  faiss::IndexBinaryFlat index_;
  std::vector<std::int32_t> dist_;
  std::vector<faiss::IndexBinary::idx_t> labels_;
};
#endif

#if BENCH_HAVE_OPENCV
// cv::BFMatcher(NORM_HAMMING)::knnMatch with k = 300 over CV_8U descriptors (one row of 8 * words
// bytes per code), the documented brute-force matcher for binary descriptors. One thread.
class OpenCvPeer final : public HammingPeer {
 public:
  explicit OpenCvPeer(const HammingProblem& p)
      : p_(p),
        train_(static_cast<int>(p.n), static_cast<int>(8 * p.words), CV_8U,
               const_cast<std::uint64_t*>(p.codes())),
        matcher_(cv::NORM_HAMMING) {
    cv::setNumThreads(1);
    cv::ocl::setUseOpenCL(false);
  }
  std::string name() const override { return "opencv/BFMatcher"; }
  void search(const std::uint64_t* query, std::vector<std::uint32_t>& distances) override {
    const cv::Mat q(1, static_cast<int>(8 * p_.words), CV_8U, const_cast<std::uint64_t*>(query));
    matches_.clear();  // knnMatch appends one row per query to what is already there
    matcher_.knnMatch(q, train_, matches_, static_cast<int>(p_.k));
    distances.clear();
    for (const cv::DMatch& m : matches_.front()) {
      distances.push_back(static_cast<std::uint32_t>(m.distance));
    }
  }

 private:
  const HammingProblem& p_;
  cv::Mat train_;
  cv::BFMatcher matcher_;
  std::vector<std::vector<cv::DMatch>> matches_;
};
#endif

}  // namespace

std::unique_ptr<HammingPeer> makeChromocapPeer(const HammingProblem& p, HammingKernel kernel) {
  return std::make_unique<ChromocapPeer>(p, kernel);
}

std::unique_ptr<HammingPeer> makeFaissPeer([[maybe_unused]] const HammingProblem& p) {
#if BENCH_HAVE_FAISS
  return std::make_unique<FaissPeer>(p);
#else
  return nullptr;
#endif
}

std::unique_ptr<HammingPeer> makeOpenCvPeer([[maybe_unused]] const HammingProblem& p) {
#if BENCH_HAVE_OPENCV
  return std::make_unique<OpenCvPeer>(p);
#else
  return nullptr;
#endif
}

void verifyAgainstReference(const HammingProblem& p, HammingPeer& peer, std::size_t queries) {
  std::vector<HammingCandidate> ref(p.k);
  std::vector<std::uint32_t> got;
  for (std::size_t q = 0; q < queries && q < p.numQueries; ++q) {
    const std::uint64_t* query = &p.queries[q * p.words];
    const std::size_t n = hammingTopKWith(HammingKernel::Scalar, p.codes(), p.n, p.words, query,
                                          p.k, ref.data());
    peer.search(query, got);
    std::sort(got.begin(), got.end());  // a multiset: the peers order ties their own way
    bool same = got.size() == n;
    for (std::size_t i = 0; same && i < n; ++i) same = got[i] == ref[i].distance;
    if (!same) {
      std::fprintf(stderr, "%s disagrees with the scalar reference on query %zu\n",
                   peer.name().c_str(), q);
      std::abort();
    }
  }
}

}  // namespace chromocap::bench
