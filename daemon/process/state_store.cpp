#include "daemon/process/state_store.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/common/atomic_write.hpp"

namespace lineloc::daemon {

namespace fs = std::filesystem;

Status check_state_directory(const fs::path& dir) {
  const std::string name = "state directory " + dir.string();
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return Error{name + " does not exist"};
  if (!fs::is_directory(status)) return Error{name + " is not a directory"};
  const fs::path probe = dir / ".lineloc-write-test";
  if (Status written = write_file_atomically(probe, "probe\n"); !written) {
    return Error{name + " is not writable (" + written.error().message + ")"};
  }
  fs::remove(probe, ec);
  return ok_status();
}

fs::path state_file_path(const fs::path& dir) { return dir / "state.json"; }

Result<std::optional<SavedState>> load_saved_state(const fs::path& dir, const MapIdentity& running) {
  const fs::path path = state_file_path(dir);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::optional<SavedState>{};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot be read"};
  std::ostringstream text;
  text << in.rdbuf();
  auto state = decode_saved_state(text.str(), path.string());
  if (!state) return state.error();
  if (Status same = check_same_map(*state, running, path.string()); !same) return same.error();
  return std::optional<SavedState>{std::move(*state)};
}

Status validate_state_writer_options(const StateWriterOptions& options) {
  if (!std::isfinite(options.rate_hz) || options.rate_hz <= 0) {
    return Error{"state.rate_hz: " + std::to_string(options.rate_hz) + " is not a positive rate"};
  }
  return ok_status();
}

Result<StateWriter> StateWriter::open(const fs::path& dir, const StateWriterOptions& options) {
  if (Status valid = validate_state_writer_options(options); !valid) return valid.error();
  if (Status usable = check_state_directory(dir); !usable) return usable.error();
  return StateWriter(state_file_path(dir), static_cast<int64_t>(std::llround(1e9 / options.rate_hz)));
}

StateWriter::StateWriter(fs::path path, int64_t min_interval_ns)
    : path_(std::move(path)), min_interval_ns_(min_interval_ns) {}

Status StateWriter::offer(const SavedState& state, int64_t now_ns) {
  if (Status valid = validate_saved_state(state); !valid) {
    return Error{path_.string() + ": state not saved: " + valid.error().message};
  }
  pending_ = state;
  if (last_write_ns_ && now_ns - *last_write_ns_ < min_interval_ns_) return ok_status();
  return write(now_ns);
}

Status StateWriter::flush() {
  if (!pending_) return ok_status();
  return write(last_write_ns_.value_or(0));
}

Status StateWriter::write(int64_t now_ns) {
  // A failed write keeps the state pending and the clock where it was, so the next offer retries.
  if (Status written = write_file_atomically(path_, encode_saved_state(*pending_)); !written) return written;
  pending_.reset();
  last_write_ns_ = now_ns;
  ++writes_;
  return ok_status();
}

}  // namespace lineloc::daemon
