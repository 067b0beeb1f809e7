// Protocol v1.1's live view (PARTICLES, GRID): what the localization thread hands the socket server after a
// scan's correction or a re-initialisation, and what the server tells it the watchers want, so that nothing
// is sampled or encoded while nobody asked.
#pragma once

#include <memory>
#include <optional>

#include "core/protocol/messages.hpp"

namespace lineloc::daemon {

// The most any watcher asked for: the largest "particles" (0: none) and whether any asked for "grid".
struct LiveDemand {
  int particles = 0;
  bool grid = false;
  bool any() const { return particles > 0 || grid; }
};

// One hand-over; either part may be absent (not asked for, or no scan to make a grid from).
struct LiveSnapshot {
  std::optional<protocol::ParticlesMessage> particles;  // at most LiveDemand::particles samples
  std::optional<protocol::GridMessage> grid;
};

class LiveViewSink {
 public:
  virtual ~LiveViewSink() = default;
  // Thread context: any; lock-free.
  virtual LiveDemand live_demand() const = 0;
  // Thread context: the ONE producer (the localization thread); never blocks. False when the hand-over is
  // full (the snapshot is dropped: the next one replaces it anyway).
  virtual bool publish_live(std::unique_ptr<LiveSnapshot> snapshot) = 0;
};

}  // namespace lineloc::daemon
