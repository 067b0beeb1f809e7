#include "daemon/process/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/systemd_sink.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace lineloc::daemon {

Result<spdlog::level::level_enum> parse_log_level(std::string_view text) {
  using spdlog::level::level_enum;
  static constexpr std::array<std::pair<std::string_view, level_enum>, 8> kLevels{{
      {"trace", level_enum::trace},
      {"debug", level_enum::debug},
      {"info", level_enum::info},
      {"warn", level_enum::warn},
      {"warning", level_enum::warn},
      {"error", level_enum::err},
      {"critical", level_enum::critical},
      {"off", level_enum::off},
  }};
  for (const auto& [name, level] : kLevels) {
    if (text == name) return level;
  }
  return Error{"log level '" + std::string(text) +
               "' is not one of trace, debug, info, warn, warning, error, critical, off"};
}

Result<LogTarget> parse_log_target(std::string_view text) {
  if (text == "auto") return LogTarget::kAuto;
  if (text == "journal") return LogTarget::kJournal;
  if (text == "console") return LogTarget::kConsole;
  return Error{"log target '" + std::string(text) + "' is not one of auto, journal, console"};
}

bool journal_stream_matches(const char* journal_stream, uint64_t device, uint64_t inode) {
  if (journal_stream == nullptr) return false;
  uintmax_t d = 0, i = 0;
  char trailing = 0;
  if (std::sscanf(journal_stream, "%ju:%ju%c", &d, &i, &trailing) != 2) return false;
  return d == device && i == inode;
}

bool stderr_is_journal() {
  struct stat st {};
  if (::fstat(STDERR_FILENO, &st) != 0) return false;
  return journal_stream_matches(std::getenv("JOURNAL_STREAM"), static_cast<uint64_t>(st.st_dev),
                                static_cast<uint64_t>(st.st_ino));
}

std::shared_ptr<spdlog::logger> make_daemon_logger(const LogOptions& options) {
  const bool journal =
      options.target == LogTarget::kJournal || (options.target == LogTarget::kAuto && stderr_is_journal());
  spdlog::sink_ptr sink;
  if (journal) {
    // The journal stamps time, pid and identifier itself: the message goes unformatted.
    sink = std::make_shared<spdlog::sinks::systemd_sink_mt>(options.ident, false);
  } else {
    sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    sink->set_pattern("%Y-%m-%d %H:%M:%S.%e %^%-5l%$ [%t] %v");
  }
  auto logger = std::make_shared<spdlog::logger>(options.ident, std::move(sink));
  logger->set_level(options.level);
  logger->flush_on(spdlog::level::warn);
  return logger;
}

bool setup_logging(const LogOptions& options) {
  auto logger = make_daemon_logger(options);
  const bool journal =
      std::dynamic_pointer_cast<spdlog::sinks::systemd_sink_mt>(logger->sinks().front()) != nullptr;
  spdlog::set_default_logger(std::move(logger));
  return journal;
}

}  // namespace lineloc::daemon
