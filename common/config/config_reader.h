// Strict reading of YAML configuration files.
//
// A ConfigMap reads the keys of one YAML mapping. Each read names the key
// and where the value goes; the first problem (missing required key, wrong
// type, value out of range, a key nobody read — usually a misspelling) is
// kept and returned by finish() as a Status whose message names the file,
// the line and the key path:
//
//   configs/field.yaml:7: field.lenght_m: unknown key (did you mean 'length_m'?)
//
// Usage:
//   auto file = ConfigFile::load("configs/field.yaml");
//   if (!file) return file.status();
//   ConfigMap m = file->root();
//   m.required("length_m", &def.length_m, Range{0.5, 20.0});
//   m.optional("width_m", &def.width_m);
//   Status s = m.finish();
//
// Defaults: optional() leaves the output untouched when the key is absent,
// so definition structs carry their own defaults (DESIGN section 10).
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/core/status.h"

namespace YAML {
class Node;
}

namespace legged {

struct Range {
  double lo;
  double hi;
};

class ConfigMap {
 public:
  ~ConfigMap();
  ConfigMap(ConfigMap&&) noexcept;
  ConfigMap& operator=(ConfigMap&&) noexcept;

  ConfigMap& required(const std::string& key, double* out, std::optional<Range> range = std::nullopt);
  ConfigMap& optional(const std::string& key, double* out, std::optional<Range> range = std::nullopt);
  ConfigMap& required(const std::string& key, int* out, std::optional<Range> range = std::nullopt);
  ConfigMap& optional(const std::string& key, int* out, std::optional<Range> range = std::nullopt);
  ConfigMap& required(const std::string& key, bool* out);
  ConfigMap& optional(const std::string& key, bool* out);
  ConfigMap& required(const std::string& key, std::string* out);
  ConfigMap& optional(const std::string& key, std::string* out);
  ConfigMap& optional(const std::string& key, std::vector<double>* out);
  ConfigMap& optional(const std::string& key, std::vector<std::string>* out);

  // A nested mapping; absent gives an empty map (all its reads optional-default).
  ConfigMap child(const std::string& key);
  bool has(const std::string& key) const;
  // The keys of this mapping in file order (none when absent or not a map).
  std::vector<std::string> keys() const;

  // Records an error at this map's key (a check the caller made itself).
  void fail(const std::string& key, const std::string& what);

  // The first error of this map and of every child taken from it, or, when
  // there was none, an error for the first key nobody read.
  Status finish();

  // Where a key of this map sits: "file:line: path.key".
  std::string where(const std::string& key) const;

 private:
  friend class ConfigFile;
  struct Impl;
  explicit ConfigMap(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

class ConfigFile {
 public:
  // Parses the file; a syntax error names its line.
  static Expected<ConfigFile> load(const std::string& path);
  // Parses text (for tests); `name` stands in for the file name in errors.
  static Expected<ConfigFile> parse(const std::string& text, const std::string& name);

  ConfigMap root() const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::shared_ptr<YAML::Node> root_;
};

// Reads `key` of `m` as one of an enum's names: absent keeps *out; a name
// parse() refuses is the error "unknown <noun> '<value>' (<choices>)".
template <typename Enum>
void optional_choice(ConfigMap& m, const std::string& key, bool (*parse)(const std::string&, Enum*), Enum* out,
                     const std::string& noun, const std::string& choices) {
  if (!m.has(key)) return;
  std::string text;
  m.required(key, &text);
  if (!parse(text, out)) m.fail(key, "unknown " + noun + " '" + text + "' (" + choices + ")");
}

// Levenshtein distance, for "did you mean" hints.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace legged
