// A bounded cache of visible wall pieces by position, for the many visibility queries of a particle
// filter (visibility depends on position only, not orientation: DESIGN.md §4).
//
// What it answers: the query position p is quantized to a square cell of side s (cells aligned with the
// map frame's origin), and the answer is the exact visible set from the cell's centre c, computed with
// range max_range + h, h = s / sqrt(2) the half-diagonal, so that everything within max_range of p is
// within range of c.
//
// The error it makes, and what bounds it:
//  - Range: it may add wall parts between max_range and max_range + 2h from p; it never drops any for
//    range. Callers that need the exact disc clip the pieces themselves.
//  - Occlusion: a wall point x is judged differently from c than from p only if a wall endpoint lies in
//    the triangle (p, c, x), whose side pc is at most h: the error is confined to the shadow edges of
//    wall endpoints, each turned by at most asin(h / d) (seen from an endpoint at distance d). So the
//    error grows where walls are close to the query and vanishes as s -> 0.
//  - A query whose segment pc meets a wall (the centre would look at the other side of that wall) is
//    not answered from the cache: it is computed exactly from p within max_range and not stored
//    (counted as a bypass). This keeps the triangle argument above valid.
//  Measured by tests/unit/visibility/visibility_cache_test.cpp (0.5 m cells, 40 m range, 400 random
//  street positions; the test asserts the bounds): the cache misses 0.13% (synthetic city blocks) and
//  0.16% (the campus) of the exactly visible wall length, bound 0.5%; it adds 1.1% and 1.7%, bound 3%,
//  of which 0.11% and 0.08% lie within max_range of the query, bound 0.5%: the rest is range inflation.
//
// Memory: at most max_entries cells, least recently used evicted first; each entry holds one visible set.
// Steady state (all slots filled and grown) allocates nothing.
//
// Threads: none, and no locking inside (core/ is single-threaded). One cache per thread, or callers
// serialize every call; a returned reference is valid until the next call on the same cache.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/result.hpp"
#include "core/map/segment_index.hpp"
#include "core/visibility/visibility.hpp"

namespace lineloc {

struct VisibilityCacheOptions {
  double cell_size = 0.5;           // metres
  std::size_t max_entries = 16384;  // cells kept
};

struct VisibilityCacheStats {
  std::uint64_t hits = 0;
  std::uint64_t misses = 0;     // computed and stored
  std::uint64_t evictions = 0;  // stored entries dropped to make room
  std::uint64_t bypasses = 0;   // answered exactly from the query point, not stored (see above)
};

class VisibilityCache {
 public:
  // `index` must outlive the cache; its segments are the walls. Fails unless max_range and cell_size are
  // positive and finite and max_entries >= 1.
  static Result<VisibilityCache> create(const SegmentIndex& index, double max_range,
                                        const VisibilityCacheOptions& options = {});

  // The visible pieces for a query at p (see the header comment for what they approximate). Valid until
  // the next call. A non-finite p sees nothing.
  const std::vector<VisiblePiece>& visible_from(const Vec2& p);

  const VisibilityCacheStats& stats() const { return stats_; }
  std::size_t size() const { return slots_.size(); }
  std::size_t max_entries() const { return max_entries_; }
  double max_range() const { return max_range_; }
  double cell_size() const { return cell_size_; }
  double lookup_range() const { return lookup_range_; }  // max_range + half-diagonal
  std::size_t memory_bytes() const;
  void clear();  // drops every entry and zeroes the statistics

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Slot {
    std::uint64_t key;
    std::uint32_t prev, next;  // LRU list, most recent first
    std::vector<VisiblePiece> pieces;
  };

  VisibilityCache(const SegmentIndex& index, double max_range, const VisibilityCacheOptions& options);
  std::size_t bucket_of(std::uint64_t key) const;
  std::uint32_t find(std::uint64_t key) const;
  void insert(std::uint64_t key, std::uint32_t slot);
  void erase(std::uint64_t key);
  void unlink(std::uint32_t slot);
  void push_front(std::uint32_t slot);
  const std::vector<VisiblePiece>& bypass(const Vec2& p);

  const SegmentIndex* index_;
  double max_range_;
  double cell_size_;
  double lookup_range_;
  std::size_t max_entries_;
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> table_;  // open addressing, linear probing; slot index or kNone
  std::uint32_t head_ = kNone;
  std::uint32_t tail_ = kNone;
  VisibilityWorkspace workspace_;
  std::vector<VisiblePiece> scratch_;  // bypass answers
  VisibilityCacheStats stats_;
};

}  // namespace lineloc
