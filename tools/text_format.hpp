// Numbers as the command line prints them.
#pragma once

#include <cstdio>
#include <string>

namespace lineloc::tools {

// `v` with exactly `decimals` digits after the point.
inline std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace lineloc::tools
