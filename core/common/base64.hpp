// Standard base64 (RFC 4648 §4, with '=' padding), for binary payloads inside JSON text (the GRID PNG).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc {

std::string base64_encode(const uint8_t* data, std::size_t size);
inline std::string base64_encode(const std::vector<uint8_t>& bytes) {
  return base64_encode(bytes.data(), bytes.size());
}
// Padded input only; an error names the first offending character's offset.
Result<std::vector<uint8_t>> base64_decode(std::string_view text);

}  // namespace lineloc
