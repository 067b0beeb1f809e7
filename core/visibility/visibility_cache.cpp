#include "core/visibility/visibility_cache.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace lineloc {
namespace {

constexpr double kMaxCellIndex = 1 << 30;  // keeps cell indices within int32

std::uint64_t pack_cell(double fx, double fy) {
  const auto x = static_cast<std::uint32_t>(static_cast<std::int32_t>(fx));
  const auto y = static_cast<std::uint32_t>(static_cast<std::int32_t>(fy));
  return (std::uint64_t{x} << 32) | y;
}

}  // namespace

Result<VisibilityCache> VisibilityCache::create(const SegmentIndex& index, double max_range,
                                                const VisibilityCacheOptions& options) {
  if (!(max_range > 0) || !std::isfinite(max_range))
    return Error{"visibility cache: max_range must be a positive finite number of metres, got " +
                 std::to_string(max_range)};
  if (!(options.cell_size > 0) || !std::isfinite(options.cell_size))
    return Error{"visibility cache: cell_size must be a positive finite number of metres, got " +
                 std::to_string(options.cell_size)};
  if (options.max_entries < 1 || options.max_entries >= (std::size_t{1} << 31))
    return Error{"visibility cache: max_entries must be in [1, 2^31), got " +
                 std::to_string(options.max_entries)};
  return VisibilityCache(index, max_range, options);
}

VisibilityCache::VisibilityCache(const SegmentIndex& index, double max_range,
                                 const VisibilityCacheOptions& options)
    : index_(&index),
      max_range_(max_range),
      cell_size_(options.cell_size),
      lookup_range_(max_range + options.cell_size * std::sqrt(0.5)),
      max_entries_(options.max_entries) {
  std::size_t buckets = 16;
  while (buckets < 2 * max_entries_) buckets *= 2;  // load factor <= 1/2
  table_.assign(buckets, kNone);
}

std::size_t VisibilityCache::bucket_of(std::uint64_t key) const {
  key ^= key >> 33;  // murmur3's finalizer: neighbouring cells land far apart
  key *= 0xff51afd7ed558ccdULL;
  key ^= key >> 33;
  key *= 0xc4ceb9fe1a85ec53ULL;
  key ^= key >> 33;
  return static_cast<std::size_t>(key) & (table_.size() - 1);
}

std::uint32_t VisibilityCache::find(std::uint64_t key) const {
  for (std::size_t b = bucket_of(key);; b = (b + 1) & (table_.size() - 1)) {
    const std::uint32_t slot = table_[b];
    if (slot == kNone || slots_[slot].key == key) return slot;
  }
}

void VisibilityCache::insert(std::uint64_t key, std::uint32_t slot) {
  std::size_t b = bucket_of(key);
  while (table_[b] != kNone) b = (b + 1) & (table_.size() - 1);
  table_[b] = slot;
}

// Backward-shift deletion: no tombstones, so lookups stay short however many evictions happen.
void VisibilityCache::erase(std::uint64_t key) {
  const std::size_t mask = table_.size() - 1;
  std::size_t hole = bucket_of(key);
  while (slots_[table_[hole]].key != key) hole = (hole + 1) & mask;
  for (std::size_t b = (hole + 1) & mask; table_[b] != kNone; b = (b + 1) & mask) {
    const std::size_t home = bucket_of(slots_[table_[b]].key);
    // The entry at b may move into the hole unless its home lies cyclically in (hole, b].
    const bool stays = hole <= b ? (hole < home && home <= b) : (hole < home || home <= b);
    if (stays) continue;
    table_[hole] = table_[b];
    hole = b;
  }
  table_[hole] = kNone;
}

void VisibilityCache::unlink(std::uint32_t slot) {
  Slot& s = slots_[slot];
  if (s.prev != kNone)
    slots_[s.prev].next = s.next;
  else
    head_ = s.next;
  if (s.next != kNone)
    slots_[s.next].prev = s.prev;
  else
    tail_ = s.prev;
}

void VisibilityCache::push_front(std::uint32_t slot) {
  Slot& s = slots_[slot];
  s.prev = kNone;
  s.next = head_;
  if (head_ != kNone) slots_[head_].prev = slot;
  head_ = slot;
  if (tail_ == kNone) tail_ = slot;
}

const std::vector<VisiblePiece>& VisibilityCache::bypass(const Vec2& p) {
  ++stats_.bypasses;
  visible_segments(*index_, index_->segments(), p, max_range_, workspace_, scratch_);
  return scratch_;
}

const std::vector<VisiblePiece>& VisibilityCache::visible_from(const Vec2& p) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
    scratch_.clear();
    return scratch_;
  }
  const double fx = std::floor(p.x() / cell_size_), fy = std::floor(p.y() / cell_size_);
  if (std::abs(fx) > kMaxCellIndex || std::abs(fy) > kMaxCellIndex) return bypass(p);
  const Vec2 centre((fx + 0.5) * cell_size_, (fy + 0.5) * cell_size_);
  const Vec2 to_centre = centre - p;
  const double gap = to_centre.norm();
  if (gap > 0 && index_->first_hit(p, to_centre, gap)) return bypass(p);  // a wall between p and c

  const std::uint64_t key = pack_cell(fx, fy);
  std::uint32_t slot = find(key);
  if (slot != kNone) {
    ++stats_.hits;
    unlink(slot);
    push_front(slot);
    return slots_[slot].pieces;
  }
  ++stats_.misses;
  if (slots_.size() < max_entries_) {
    if (slots_.size() == slots_.capacity()) slots_.reserve(std::min(max_entries_, 2 * slots_.size() + 64));
    slot = static_cast<std::uint32_t>(slots_.size());
    slots_.push_back({key, kNone, kNone, {}});
  } else {
    slot = tail_;  // least recently used; its vector keeps its capacity for the new entry
    ++stats_.evictions;
    erase(slots_[slot].key);
    unlink(slot);
    slots_[slot].key = key;
  }
  insert(key, slot);
  push_front(slot);
  visible_segments(*index_, index_->segments(), centre, lookup_range_, workspace_, slots_[slot].pieces);
  return slots_[slot].pieces;
}

std::size_t VisibilityCache::memory_bytes() const {
  std::size_t bytes = slots_.capacity() * sizeof(Slot) + table_.capacity() * sizeof(std::uint32_t) +
                      scratch_.capacity() * sizeof(VisiblePiece);
  for (const Slot& s : slots_) bytes += s.pieces.capacity() * sizeof(VisiblePiece);
  return bytes;
}

void VisibilityCache::clear() {
  slots_.clear();
  std::fill(table_.begin(), table_.end(), kNone);
  head_ = tail_ = kNone;
  stats_ = {};
}

}  // namespace lineloc
