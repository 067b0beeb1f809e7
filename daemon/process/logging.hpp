// linelocd's spdlog set-up. Under systemd the log goes to the journal through spdlog's systemd sink, which
// sends each message with its syslog PRIORITY (trace/debug 7, info 6, warn 4, error 3, critical 2) and
// SYSLOG_IDENTIFIER, so `journalctl -p warning -u linelocd` works; from a shell it goes to the console
// (stderr). "Under systemd" is decided the way systemd.exec(5) documents it: JOURNAL_STREAM holds the
// device and inode of the stream the journal connected to stderr, and they match stderr's own. A stderr
// redirected elsewhere by the user stays on the console.
//
// Thread context: parse_*() anywhere (pure); setup_logging() on the main thread, once, before any other
// thread starts; the logger it installs is spdlog's default, safe from every thread (the _mt sinks).
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc::daemon {

enum class LogTarget { kAuto, kJournal, kConsole };

struct LogOptions {
  spdlog::level::level_enum level = spdlog::level::info;
  LogTarget target = LogTarget::kAuto;
  std::string ident = "linelocd";  // the journal's SYSLOG_IDENTIFIER and the logger's name
};

// "trace", "debug", "info", "warn" (or "warning"), "error", "critical", "off".
Result<spdlog::level::level_enum> parse_log_level(std::string_view text);
// "auto", "journal", "console".
Result<LogTarget> parse_log_target(std::string_view text);

// True when `journal_stream` (JOURNAL_STREAM's value, may be null) names the device and inode given.
bool journal_stream_matches(const char* journal_stream, uint64_t device, uint64_t inode);
// The same test against the environment and stderr.
bool stderr_is_journal();

// The logger for `options` (kAuto resolved with stderr_is_journal()); not installed anywhere.
std::shared_ptr<spdlog::logger> make_daemon_logger(const LogOptions& options);
// make_daemon_logger() installed as spdlog's default logger. True when it logs to the journal.
bool setup_logging(const LogOptions& options);

}  // namespace lineloc::daemon
