// base64: the RFC 4648 test vectors both ways, and errors for bad input.
#include <gtest/gtest.h>

#include <string>

#include "core/common/base64.hpp"

namespace lineloc {
namespace {

std::string encode_text(const std::string& s) {
  return base64_encode(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

TEST(Base64, Rfc4648Vectors) {
  const std::pair<std::string, std::string> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    EXPECT_EQ(encode_text(plain), coded);
    auto back = base64_decode(coded);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(std::string(back->begin(), back->end()), plain);
  }
}

TEST(Base64, AllByteValuesRoundTrip) {
  std::vector<uint8_t> bytes(256);
  for (int i = 0; i < 256; ++i) bytes[static_cast<std::size_t>(i)] = static_cast<uint8_t>(i);
  auto back = base64_decode(base64_encode(bytes));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, bytes);
}

TEST(Base64, BadInputIsAnError) {
  EXPECT_EQ(base64_decode("Zm9").error().message, "base64: length 3 is not a multiple of 4");
  EXPECT_EQ(base64_decode("Zm*v").error().message, "base64: bad character at offset 2");
  EXPECT_FALSE(base64_decode("Z===").ok());
  EXPECT_FALSE(base64_decode("Zg==Zm9v").ok());
}

}  // namespace
}  // namespace lineloc
