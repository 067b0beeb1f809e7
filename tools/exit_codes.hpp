// The exit codes every `lineloc` command returns (README, "Exit codes"), and the one way a command reports
// why it stopped.
#pragma once

#include <string>
#include <string_view>

namespace lineloc::tools {

inline constexpr int kOk = 0;
inline constexpr int kRuntimeFailure = 1;  // a device, a file that cannot be written, a failed run
inline constexpr int kBadInput = 2;        // the command line or an input file is wrong

// Prints "who: message" on stderr and returns `code`, so a command ends with `return fail(...)`.
int fail(std::string_view who, int code, const std::string& message);

}  // namespace lineloc::tools
