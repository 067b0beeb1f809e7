// The --map file of `lineloc ui`: read for GET /api/map and /api/visible, replaced whole by PUT. The only
// file the server writes is this one and its `.prev` (the version before the last save), in its folder.
#pragma once

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "core/map/segment_index.hpp"
#include "core/visibility/visibility.hpp"

namespace lineloc::tools::ui {

struct StoreFailure {
  int status = 500;  // 404: no --map or no file yet; 409: no --map on a save; 500: the file does not load
  std::string message;
};

class MapStore {
 public:
  explicit MapStore(std::optional<std::filesystem::path> file) : file_(std::move(file)) {}

  const std::optional<std::filesystem::path>& file() const { return file_; }

  // The map as it is on disk now.
  std::variant<LineMap, StoreFailure> load() const;
  // Saves atomically (core save_map); the file that was there becomes `<file>.prev`. On failure the map file
  // is unchanged and `.prev` holds what it held before.
  std::optional<StoreFailure> save(const LineMap& map);
  // The visible sub-segments from a viewpoint (the core's exact visibility), from a cached index that a save
  // replaces.
  std::variant<std::vector<Segment>, StoreFailure> visible(const Vec2& viewpoint, double range);

 private:
  std::optional<std::filesystem::path> file_;
  mutable std::mutex mutex_;  // one save at a time, and the cache
  bool cached_ = false;
  std::vector<Segment> walls_;
  SegmentIndex index_;
};

}  // namespace lineloc::tools::ui
