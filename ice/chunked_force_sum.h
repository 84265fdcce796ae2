#pragma once
// Pair loops that add a load to both particles of each item (contacts, bonds) without write
// conflicts, deterministically for a given thread count.
//
// On one thread the loop adds straight into the particle force/torque arrays, item by item. On T
// threads the items are cut into T contiguous chunks (balanced by a work weight); each thread adds
// into its own buffer over the particle range [lo, hi) its chunk touches, and the buffers are then
// summed into the particles in chunk order, split over particles the way integration is (static
// schedule over n), so each particle's force stays in one core's cache. Buffers cover only the
// touched range: for lists ordered by particle index (rows of a neighbour list, bonds of a sheet)
// that is about n/T + the index reach of the pairs. Within that range only the blocks of
// kSumBlock particles that the chunk touches are zeroed and summed: across a periodic seam a chunk
// reaches from the first particles to the last, and its buffer then spans them all, but the
// particles in between are not its own (zeroing them and reading them from the other core cost
// every step).
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#ifdef ICEBOND_HAVE_OPENMP
#include <omp.h>
#endif

namespace icebond::ice {

// Thread `self`'s share [begin, end) of items [0, n) in a team of `team`: the split of OpenMP's
// schedule(static) without a chunk size as libgomp makes it (n / team each, the first n % team
// threads one more). A loop that must touch the particles a static loop touched on the same core
// (body contacts after the force sums, before integration) takes its share from here.
struct ThreadShare {
  long begin, end;
};
inline ThreadShare staticShare(long n, int self, int team) {
  const long q = n / team, r = n % team;
  const long begin = self * q + std::min<long>(self, r);
  return {begin, begin + q + (self < r ? 1 : 0)};
}

class ChunkedForceSum {
 public:
  // Cuts items [0, count) into `threads` chunks of about equal weight, where weightBefore(k) is
  // the total weight of items [0, k) (non-decreasing), and touched(k, mark) calls mark(p) for every
  // particle p that item k writes to.
  template <class WeightBefore, class Touched>
  void partition(std::uint32_t count, int threads, WeightBefore&& weightBefore, Touched&& touched) {
    m_chunks.resize(std::size_t(threads));
    const double total = double(weightBefore(count));
    std::uint32_t item = 0;
    for (int c = 0; c < threads; ++c) {
      Chunk& chunk = m_chunks[std::size_t(c)];
      chunk.begin = item;
      const double target = total * double(c + 1) / double(threads);
      while (item < count && (c == threads - 1 || double(weightBefore(item + 1)) <= target)) ++item;
      chunk.end = item;
      // one pass: the range and the touched blocks (numbered from particle 0, then cut to the range)
      std::uint32_t lo = ~0u, hi = 0;
      std::fill(m_blockScratch.begin(), m_blockScratch.end(), std::uint8_t(0));
      for (std::uint32_t k = chunk.begin; k < chunk.end; ++k)
        touched(k, [&](std::uint32_t p) {
          lo = std::min(lo, p);
          hi = std::max(hi, p + 1);
          const std::size_t block = p / kSumBlock;
          if (block >= m_blockScratch.size()) m_blockScratch.resize(2 * block + 1, 0);
          m_blockScratch[block] = 1;
        });
      if (lo > hi) lo = hi = 0;  // an empty chunk
      chunk.lo = lo;
      chunk.hi = hi;
      chunk.force.resize(hi - lo);
      chunk.torque.resize(hi - lo);
      if (hi > lo)
        chunk.touchedBlock.assign(m_blockScratch.begin() + lo / kSumBlock, m_blockScratch.begin() + (hi - 1) / kSumBlock + 1);
      else
        chunk.touchedBlock.clear();
    }
  }
  int chunkCount() const { return int(m_chunks.size()); }

  // Runs body(itemBegin, itemEnd, force, torque, base) over the chunks in parallel, each with its
  // buffer (force[p - base] is particle p), then adds the buffers into the particle arrays.
  // Returns the sum of what the bodies returned.
  template <class Body>
  std::size_t run(std::vector<Eigen::Vector3d>& force, std::vector<Eigen::Vector3d>& torque, Body&& body) {
    const int threads = chunkCount();
    const long n = long(force.size());
    std::size_t total = 0;
#pragma omp parallel num_threads(threads) reduction(+ : total)
    {
#ifdef ICEBOND_HAVE_OPENMP
      const int self = omp_get_thread_num(), team = omp_get_num_threads();
#else
      const int self = 0, team = 1;
#endif
      for (int c = self; c < threads; c += team) {  // a smaller team than asked still covers every chunk
        Chunk& chunk = m_chunks[std::size_t(c)];
        forEachTouchedRange(chunk, chunk.lo, chunk.hi, [&](std::uint32_t from, std::uint32_t to) {
          std::fill(chunk.force.begin() + (from - chunk.lo), chunk.force.begin() + (to - chunk.lo), Eigen::Vector3d::Zero());
          std::fill(chunk.torque.begin() + (from - chunk.lo), chunk.torque.begin() + (to - chunk.lo), Eigen::Vector3d::Zero());
        });
        total += body(chunk.begin, chunk.end, chunk.force.data(), chunk.torque.data(), chunk.lo);
      }
#pragma omp barrier
      // the sums, each thread over its static share of the particles (integration's split): chunk by
      // chunk, over the contiguous runs of touched blocks, so each particle gets its chunks' sums in
      // chunk order as before (the same bits), with no per-particle tests in the loop
      const ThreadShare share = staticShare(n, self, team);
      double* __restrict f = reinterpret_cast<double*>(force.data());
      double* __restrict t = reinterpret_cast<double*>(torque.data());
      for (const Chunk& chunk : m_chunks) {
        const std::uint32_t from = std::max(chunk.lo, std::uint32_t(share.begin));
        const std::uint32_t to = std::min(chunk.hi, std::uint32_t(share.end));
        if (from >= to) continue;
        const double* cf = reinterpret_cast<const double*>(chunk.force.data()) - 3 * std::size_t(chunk.lo);
        const double* ct = reinterpret_cast<const double*>(chunk.torque.data()) - 3 * std::size_t(chunk.lo);
        forEachTouchedRange(chunk, from, to, [&](std::uint32_t a, std::uint32_t b) {
          for (std::size_t k = 3 * std::size_t(a); k < 3 * std::size_t(b); ++k) {
            f[k] += cf[k];
            t[k] += ct[k];
          }
        });
      }
    }
    return total;
  }

 private:
  static constexpr std::uint32_t kSumBlock = 64;  // particles per block of the touched-block map
  struct Chunk {
    std::uint32_t begin = 0, end = 0;            // items
    std::uint32_t lo = 0, hi = 0;                // particles the items write to
    std::vector<Eigen::Vector3d> force, torque;  // (hi - lo) partial sums
    std::vector<std::uint8_t> touchedBlock;      // per block of kSumBlock particles from lo / kSumBlock: written
  };
  // Calls run(from, to) for the runs of touched blocks of `chunk` within [lo, hi) (lo, hi inside the
  // chunk's range), in ascending order, adjacent touched blocks merged into one run.
  template <class Run>
  static void forEachTouchedRange(const Chunk& chunk, std::uint32_t lo, std::uint32_t hi, Run&& run) {
    const std::uint32_t firstBlock = chunk.lo / kSumBlock;
    std::uint32_t p = lo;
    while (p < hi) {
      std::uint32_t block = p / kSumBlock;
      if (!chunk.touchedBlock[block - firstBlock]) {
        p = (block + 1) * kSumBlock;
        continue;
      }
      const std::uint32_t from = p;
      while (block * kSumBlock < hi && chunk.touchedBlock[block - firstBlock]) ++block;
      p = std::min(hi, block * kSumBlock);
      run(from, p);
    }
  }
  std::vector<Chunk> m_chunks;
  std::vector<std::uint8_t> m_blockScratch;  // partition's touched blocks from particle 0
};

// Threads for a loop of `items` items: all of OpenMP's when there are at least minItems, else 1.
inline int threadsFor(std::size_t items, std::size_t minItems) {
#ifdef ICEBOND_HAVE_OPENMP
  return items >= minItems ? omp_get_max_threads() : 1;
#else
  (void)items;
  (void)minItems;
  return 1;
#endif
}

}  // namespace icebond::ice
