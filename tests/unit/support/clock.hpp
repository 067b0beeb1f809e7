// Nanosecond constants for tests that drive an injected clock.
#pragma once

#include <cstdint>

namespace lineloc::testing {

inline constexpr int64_t kSecond = 1'000'000'000;

}  // namespace lineloc::testing
