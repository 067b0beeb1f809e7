#include "tools/exit_codes.hpp"

#include <iostream>

namespace lineloc::tools {

int fail(std::string_view who, int code, const std::string& message) {
  std::cerr << who << ": " << message << "\n";
  return code;
}

}  // namespace lineloc::tools
