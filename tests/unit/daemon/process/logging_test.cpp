#include "daemon/process/logging.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/systemd_sink.h>
#include <spdlog/spdlog.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

namespace lineloc::daemon {
namespace {

TEST(ParseLogLevel, AcceptsSpdlogsNames) {
  EXPECT_EQ(*parse_log_level("trace"), spdlog::level::trace);
  EXPECT_EQ(*parse_log_level("debug"), spdlog::level::debug);
  EXPECT_EQ(*parse_log_level("info"), spdlog::level::info);
  EXPECT_EQ(*parse_log_level("warn"), spdlog::level::warn);
  EXPECT_EQ(*parse_log_level("warning"), spdlog::level::warn);
  EXPECT_EQ(*parse_log_level("error"), spdlog::level::err);
  EXPECT_EQ(*parse_log_level("critical"), spdlog::level::critical);
  EXPECT_EQ(*parse_log_level("off"), spdlog::level::off);
}

TEST(ParseLogLevel, ABadLevelIsAClearError) {
  auto level = parse_log_level("verbose");
  ASSERT_FALSE(level.ok());
  EXPECT_EQ(level.error().message,
            "log level 'verbose' is not one of trace, debug, info, warn, warning, error, critical, off");
  EXPECT_FALSE(parse_log_level("INFO").ok());
  EXPECT_FALSE(parse_log_level("").ok());
}

TEST(ParseLogTarget, AcceptsTheThreeTargets) {
  EXPECT_EQ(*parse_log_target("auto"), LogTarget::kAuto);
  EXPECT_EQ(*parse_log_target("journal"), LogTarget::kJournal);
  EXPECT_EQ(*parse_log_target("console"), LogTarget::kConsole);
  auto bad = parse_log_target("syslog");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "log target 'syslog' is not one of auto, journal, console");
}

TEST(JournalStream, MatchesOnlyTheExactDeviceAndInode) {
  EXPECT_TRUE(journal_stream_matches("8:1234", 8, 1234));
  EXPECT_FALSE(journal_stream_matches("8:1235", 8, 1234));
  EXPECT_FALSE(journal_stream_matches("9:1234", 8, 1234));
  EXPECT_FALSE(journal_stream_matches(nullptr, 8, 1234));
  EXPECT_FALSE(journal_stream_matches("", 8, 1234));
  EXPECT_FALSE(journal_stream_matches("8:1234x", 8, 1234));
  EXPECT_FALSE(journal_stream_matches("8", 8, 1234));
}

class JournalEnvironment : public ::testing::Test {
 protected:
  void TearDown() override { ::unsetenv("JOURNAL_STREAM"); }
  static std::string stderr_identity() {
    struct stat st {};
    ::fstat(STDERR_FILENO, &st);
    return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  }
};

TEST_F(JournalEnvironment, StderrIsTheJournalOnlyWhenJournalStreamNamesIt) {
  ::unsetenv("JOURNAL_STREAM");
  EXPECT_FALSE(stderr_is_journal());
  ::setenv("JOURNAL_STREAM", stderr_identity().c_str(), 1);
  EXPECT_TRUE(stderr_is_journal());
  ::setenv("JOURNAL_STREAM", "1:1", 1);  // inherited from a parent whose stderr was the journal
  EXPECT_FALSE(stderr_is_journal());
}

TEST_F(JournalEnvironment, AutoPicksTheJournalSinkUnderSystemdAndTheConsoleOtherwise) {
  ::setenv("JOURNAL_STREAM", stderr_identity().c_str(), 1);
  auto journal = make_daemon_logger({spdlog::level::debug, LogTarget::kAuto, "linelocd"});
  ASSERT_EQ(journal->sinks().size(), 1u);
  EXPECT_NE(std::dynamic_pointer_cast<spdlog::sinks::systemd_sink_mt>(journal->sinks()[0]), nullptr);
  EXPECT_EQ(journal->level(), spdlog::level::debug);
  EXPECT_EQ(journal->name(), "linelocd");

  ::unsetenv("JOURNAL_STREAM");
  auto console = make_daemon_logger({spdlog::level::warn, LogTarget::kAuto, "linelocd"});
  ASSERT_EQ(console->sinks().size(), 1u);
  EXPECT_NE(std::dynamic_pointer_cast<spdlog::sinks::stderr_color_sink_mt>(console->sinks()[0]), nullptr);
  EXPECT_EQ(console->level(), spdlog::level::warn);
}

TEST_F(JournalEnvironment, AnExplicitTargetWins) {
  ::setenv("JOURNAL_STREAM", stderr_identity().c_str(), 1);
  auto console = make_daemon_logger({spdlog::level::info, LogTarget::kConsole, "linelocd"});
  EXPECT_NE(std::dynamic_pointer_cast<spdlog::sinks::stderr_color_sink_mt>(console->sinks()[0]), nullptr);
  ::unsetenv("JOURNAL_STREAM");
  auto journal = make_daemon_logger({spdlog::level::info, LogTarget::kJournal, "linelocd"});
  EXPECT_NE(std::dynamic_pointer_cast<spdlog::sinks::systemd_sink_mt>(journal->sinks()[0]), nullptr);
}

TEST_F(JournalEnvironment, SetupInstallsTheDefaultLogger) {
  ::unsetenv("JOURNAL_STREAM");
  EXPECT_FALSE(setup_logging({spdlog::level::err, LogTarget::kAuto, "linelocd-test"}));
  EXPECT_EQ(spdlog::default_logger()->name(), "linelocd-test");
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::err);
}

}  // namespace
}  // namespace lineloc::daemon
