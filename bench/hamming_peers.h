// The Hamming top-K problem of the benchmark (issue 3: top-300 over 100,000 x 192-bit codes, one
// thread, one query at a time) and the peers we measure against, each used as its documentation
// recommends. Only bench/ code: none of this is part of chromocap::core.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "chromocap/hamming.h"

namespace chromocap::bench {

struct HammingProblem {
  std::size_t n = 0;
  std::size_t words = 0;
  std::size_t k = 0;
  std::vector<std::uint64_t> queries;  // numQueries * words
  std::size_t numQueries = 0;
  const std::uint64_t* codes() const { return codes_.get(); }

  // Seeded uniform random codes, 64-byte aligned like the database's code block.
  static HammingProblem random(std::size_t n, std::size_t words, std::size_t k,
                               std::size_t numQueries, std::uint64_t seed);

 private:
  struct Free {
    void operator()(std::uint64_t* p) const;
  };
  std::unique_ptr<std::uint64_t[], Free> codes_;
};

// One way of answering a query: fills `distances` with the k best distances, ascending.
class HammingPeer {
 public:
  virtual ~HammingPeer() = default;
  virtual std::string name() const = 0;
  virtual void search(const std::uint64_t* query, std::vector<std::uint32_t>& distances) = 0;
};

std::unique_ptr<HammingPeer> makeChromocapPeer(const HammingProblem& p, HammingKernel kernel);
std::unique_ptr<HammingPeer> makeFaissPeer(const HammingProblem& p);   // nullptr if not built in
std::unique_ptr<HammingPeer> makeOpenCvPeer(const HammingProblem& p);  // nullptr if not built in

// Aborts with a message unless `peer` returns the same distance multiset as the scalar reference
// for the first `queries` queries.
void verifyAgainstReference(const HammingProblem& p, HammingPeer& peer, std::size_t queries);

}  // namespace chromocap::bench
