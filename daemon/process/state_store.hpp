// The state directory (systemd's StateDirectory=, e.g. /var/lib/lineloc) and the warm-start file in it,
// state.json (saved_state.hpp). check_state_directory() runs at start, so a missing or read-only directory
// is one clear error before the daemon reports READY, not a failure an hour later. load_saved_state() reads
// the file back for a warm start: no file is not an error (a first start), a bad one is (the daemon then
// starts cold and says why). StateWriter is called often (every main-loop tick with the latest pose) but
// writes at most `rate_hz` times a second, and always on flush() at shutdown; each write is whole or
// nothing (core/common/atomic_write.hpp), so a SIGKILL mid-write leaves the previous state.
//
// Thread context: all of it on the main thread (or another non-real-time thread): it does file I/O and
// allocates, so never on a driver thread. Time is passed in (CLOCK_MONOTONIC ns).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "core/common/result.hpp"
#include "daemon/process/saved_state.hpp"

namespace lineloc::daemon {

// Exists, is a directory, and a file can be created in it (tested by writing and removing a probe file).
Status check_state_directory(const std::filesystem::path& dir);

// dir / "state.json".
std::filesystem::path state_file_path(const std::filesystem::path& dir);

// Nothing when there is no saved state; an error naming the file and the field when it is corrupt, of
// another version, or saved against another map than `running`.
Result<std::optional<SavedState>> load_saved_state(const std::filesystem::path& dir,
                                                   const MapIdentity& running);

struct StateWriterOptions {
  double rate_hz = 1.0;  // at most this many writes per second; > 0
};
Status validate_state_writer_options(const StateWriterOptions& options);

class StateWriter {
 public:
  // Validates the options and checks the directory.
  static Result<StateWriter> open(const std::filesystem::path& dir, const StateWriterOptions& options);

  // Keeps `state` as the latest and writes it when the last write is at least 1 / rate_hz old. A state that
  // fails validate_saved_state() is refused (the file keeps the previous one). A failed write is returned and
  // retried at the next due offer.
  Status offer(const SavedState& state, int64_t now_ns);
  // Writes the latest offered state if it has not been written yet (call at shutdown).
  Status flush();

  uint64_t writes() const { return writes_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  StateWriter(std::filesystem::path path, int64_t min_interval_ns);
  Status write(int64_t now_ns);

  std::filesystem::path path_;
  int64_t min_interval_ns_;
  std::optional<SavedState> pending_;  // offered, not yet written
  std::optional<int64_t> last_write_ns_;
  uint64_t writes_ = 0;
};

}  // namespace lineloc::daemon
