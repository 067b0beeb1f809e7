#include "tools/ui/map_store.hpp"

#include <fstream>
#include <sstream>

#include "core/common/atomic_write.hpp"
#include "core/map/map_yaml.hpp"

namespace lineloc::tools::ui {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return out.str();
}

}  // namespace

std::variant<LineMap, StoreFailure> MapStore::load() const {
  if (!file_) return StoreFailure{404, "no --map file given"};
  std::error_code ec;
  if (!fs::exists(*file_, ec))
    return StoreFailure{404, file_->filename().string() + " does not exist yet (the first save creates it)"};
  Result<LineMap> map = load_map(*file_);
  if (!map) return StoreFailure{500, map.error().message};
  return std::move(*map);
}

std::optional<StoreFailure> MapStore::save(const LineMap& map) {
  if (!file_) return StoreFailure{409, "no --map file given"};
  if (Result<std::string> text = format_map_yaml(map); !text) return StoreFailure{422, text.error().message};
  std::lock_guard lock(mutex_);
  const fs::path prev = file_->string() + ".prev";
  std::error_code ec;
  const bool had_prev = fs::exists(prev, ec);
  std::optional<std::string> old_prev;
  if (had_prev && !(old_prev = read_bytes(prev)))
    return StoreFailure{500, prev.string() + ": cannot read it"};
  if (fs::exists(*file_, ec)) {
    const auto current = read_bytes(*file_);
    if (!current) return StoreFailure{500, file_->string() + ": cannot read it to keep it as .prev"};
    if (Status s = write_file_atomically(prev, *current); !s) return StoreFailure{500, s.error().message};
  }
  if (Status s = save_map(*file_, map); !s) {
    // Put .prev back as it was: nothing on disk changes on a failed save.
    if (old_prev) {
      (void)write_file_atomically(prev, *old_prev);
    } else {
      fs::remove(prev, ec);
    }
    return StoreFailure{500, s.error().message};
  }
  cached_ = false;
  return std::nullopt;
}

std::variant<std::vector<Segment>, StoreFailure> MapStore::visible(const Vec2& viewpoint, double range) {
  std::lock_guard lock(mutex_);
  if (!cached_) {
    auto loaded = load();
    if (auto* failure = std::get_if<StoreFailure>(&loaded)) return *failure;
    walls_ = std::get<LineMap>(loaded).walls();
    Result<SegmentIndex> index = SegmentIndex::build(walls_);
    if (!index) return StoreFailure{500, index.error().message};
    index_ = std::move(*index);
    cached_ = true;
  }
  VisibilityWorkspace workspace;
  std::vector<Segment> out;
  for (const VisiblePiece& piece : visible_segments(index_, walls_, viewpoint, range, workspace))
    out.push_back(Segment{piece.a, piece.b});
  return out;
}

}  // namespace lineloc::tools::ui
