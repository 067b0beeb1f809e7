#include "core/calib/image_pairing.hpp"

#include <algorithm>
#include <cctype>
#include <map>

namespace lineloc::calib {
namespace {

// Number -> path, or nullopt when a name has no number or two names share one.
std::optional<std::map<long long, std::filesystem::path>> by_number(
    const std::vector<std::filesystem::path>& paths) {
  std::map<long long, std::filesystem::path> out;
  for (const auto& p : paths) {
    const std::optional<long long> n = file_number(p);
    if (!n || !out.emplace(*n, p).second) return std::nullopt;
  }
  return out;
}

}  // namespace

const char* to_string(PairingMethod method) {
  return method == PairingMethod::kByNumber ? "by the number in the file name" : "by sorted order";
}

std::optional<long long> file_number(const std::filesystem::path& path) {
  const std::string stem = path.stem().string();
  std::size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  if (end == 0) return std::nullopt;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  if (end - begin > 18) return std::nullopt;  // would overflow; not a frame number anyway
  return std::stoll(stem.substr(begin, end - begin));
}

Result<ImagePairing> pair_images(std::vector<std::filesystem::path> left,
                                 std::vector<std::filesystem::path> right) {
  if (left.size() != right.size()) {
    return Error{std::to_string(left.size()) + " left and " + std::to_string(right.size()) +
                 " right images: the counts must match"};
  }
  std::sort(left.begin(), left.end());
  std::sort(right.begin(), right.end());
  ImagePairing out;
  const auto l = by_number(left), r = by_number(right);
  if (l && r) {
    out.method = PairingMethod::kByNumber;
    for (const auto& [n, path] : *l) {
      const auto it = r->find(n);
      if (it == r->end()) return Error{path.string() + ": no right image numbered " + std::to_string(n)};
      out.pairs.push_back({path, it->second});
    }
    return out;  // same counts and every left number found: the right side has no extra numbers
  }
  for (std::size_t i = 0; i < left.size(); ++i) out.pairs.push_back({left[i], right[i]});
  return out;
}

}  // namespace lineloc::calib
