// Reading typed fields out of a YAML mapping with errors a person can act on: every message is
// "SOURCE:LINE: key.path: reason". A section first declares the keys it knows (so a misspelt key is an error
// instead of a silently ignored default); absent keys keep the value the caller put there.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc {

class YamlSection {
 public:
  // `node` is the section's value (absent or null reads as an empty section); `path` its dotted key path
  // ("" for the document root); `source` names the file in messages.
  YamlSection(YAML::Node node, std::string path, std::string source);

  // A mapping (or absent) whose keys are all in `known`.
  Status expect(std::initializer_list<std::string_view> known) const;
  bool has(const std::string& key) const;
  YamlSection section(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return source_; }
  std::string path_of(const std::string& key) const;
  // "SOURCE:LINE: path.key" for messages about a key's value.
  std::string where(const std::string& key) const;

  Status read(const std::string& key, double& out, double min = -std::numeric_limits<double>::infinity(),
              double max = std::numeric_limits<double>::infinity()) const;
  Status read(const std::string& key, int& out, int min = std::numeric_limits<int>::min(),
              int max = std::numeric_limits<int>::max()) const;
  Status read(const std::string& key, uint64_t& out) const;
  Status read(const std::string& key, bool& out) const;
  Status read(const std::string& key, std::string& out) const;
  Status read(const std::string& key, std::vector<int>& out, int min = std::numeric_limits<int>::min(),
              int max = std::numeric_limits<int>::max()) const;
  // One of `choices`.
  Status read_choice(const std::string& key, std::string& out,
                     std::initializer_list<std::string_view> choices) const;

 private:
  Result<YAML::Node> scalar(const std::string& key) const;

  YAML::Node node_;
  std::string path_;
  std::string source_;
};

}  // namespace lineloc
