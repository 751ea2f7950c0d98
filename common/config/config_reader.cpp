#include "common/config/config_reader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace legged {

namespace {

// Shared by a map and all the children taken from it, so the first error
// anywhere wins and finish() on the root sees it.
struct ErrorSink {
  std::optional<std::string> first;
  void report(std::string message) {
    if (!first) first = std::move(message);
  }
};

std::string format_double(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

struct ConfigMap::Impl {
  std::string file;
  std::string prefix;  // "field." or "" at the root
  YAML::Node node;
  std::shared_ptr<ErrorSink> sink;
  std::set<std::string> read;
  std::vector<std::shared_ptr<Impl>> children;  // checked by finish() too

  int line_of(const std::string& key) const {
    if (node.IsMap()) {
      for (const auto& kv : node) {
        if (kv.first.as<std::string>() == key) return kv.first.Mark().line + 1;
      }
    }
    return node.Mark().line >= 0 ? node.Mark().line + 1 : 1;
  }
  std::string where(const std::string& key) const {
    return file + ":" + std::to_string(line_of(key)) + ": " + prefix + key;
  }
  void fail(const std::string& key, const std::string& what) { sink->report(where(key) + ": " + what); }

  // The value node, or null when absent (then records an error if required).
  std::optional<YAML::Node> lookup(const std::string& key, bool required) {
    read.insert(key);
    if (!node.IsMap() || !node[key]) {
      if (required) fail(key, "missing required key");
      return std::nullopt;
    }
    return node[key];
  }

  template <typename T>
  bool scalar(const std::string& key, const YAML::Node& v, T* out, const char* type_name) {
    if (!v.IsScalar()) {
      fail(key, std::string("expected ") + type_name);
      return false;
    }
    try {
      *out = v.as<T>();
      return true;
    } catch (const YAML::Exception&) {
      fail(key, std::string("expected ") + type_name + ", got '" + v.Scalar() + "'");
      return false;
    }
  }

  void check_range(const std::string& key, double v, const std::optional<Range>& range) {
    if (!std::isfinite(v)) {
      fail(key, "must be a finite number");
    } else if (range && (v < range->lo || v > range->hi)) {
      fail(key, format_double(v) + " is out of range [" + format_double(range->lo) + ", " +
                    format_double(range->hi) + "]");
    }
  }
};

ConfigMap::ConfigMap(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
ConfigMap::~ConfigMap() = default;
ConfigMap::ConfigMap(ConfigMap&&) noexcept = default;
ConfigMap& ConfigMap::operator=(ConfigMap&&) noexcept = default;

ConfigMap& ConfigMap::required(const std::string& key, double* out, std::optional<Range> range) {
  if (auto v = impl_->lookup(key, true)) {
    if (impl_->scalar(key, *v, out, "a number")) impl_->check_range(key, *out, range);
  }
  return *this;
}
ConfigMap& ConfigMap::optional(const std::string& key, double* out, std::optional<Range> range) {
  if (auto v = impl_->lookup(key, false)) {
    if (impl_->scalar(key, *v, out, "a number")) impl_->check_range(key, *out, range);
  }
  return *this;
}
ConfigMap& ConfigMap::required(const std::string& key, int* out, std::optional<Range> range) {
  if (auto v = impl_->lookup(key, true)) {
    if (impl_->scalar(key, *v, out, "an integer")) impl_->check_range(key, *out, range);
  }
  return *this;
}
ConfigMap& ConfigMap::optional(const std::string& key, int* out, std::optional<Range> range) {
  if (auto v = impl_->lookup(key, false)) {
    if (impl_->scalar(key, *v, out, "an integer")) impl_->check_range(key, *out, range);
  }
  return *this;
}
ConfigMap& ConfigMap::required(const std::string& key, bool* out) {
  if (auto v = impl_->lookup(key, true)) impl_->scalar(key, *v, out, "true or false");
  return *this;
}
ConfigMap& ConfigMap::optional(const std::string& key, bool* out) {
  if (auto v = impl_->lookup(key, false)) impl_->scalar(key, *v, out, "true or false");
  return *this;
}
ConfigMap& ConfigMap::required(const std::string& key, std::string* out) {
  if (auto v = impl_->lookup(key, true)) impl_->scalar(key, *v, out, "a string");
  return *this;
}
ConfigMap& ConfigMap::optional(const std::string& key, std::string* out) {
  if (auto v = impl_->lookup(key, false)) impl_->scalar(key, *v, out, "a string");
  return *this;
}
ConfigMap& ConfigMap::optional(const std::string& key, std::vector<double>* out) {
  if (auto v = impl_->lookup(key, false)) {
    if (!v->IsSequence()) {
      impl_->fail(key, "expected a list of numbers");
      return *this;
    }
    std::vector<double> values;
    for (const auto& item : *v) {
      double d = 0;
      if (!impl_->scalar(key, item, &d, "a list of numbers")) return *this;
      impl_->check_range(key, d, std::nullopt);
      values.push_back(d);
    }
    *out = std::move(values);
  }
  return *this;
}
ConfigMap& ConfigMap::optional(const std::string& key, std::vector<std::string>* out) {
  if (auto v = impl_->lookup(key, false)) {
    if (!v->IsSequence()) {
      impl_->fail(key, "expected a list of strings");
      return *this;
    }
    std::vector<std::string> values;
    for (const auto& item : *v) {
      std::string s;
      if (!impl_->scalar(key, item, &s, "a list of strings")) return *this;
      values.push_back(s);
    }
    *out = std::move(values);
  }
  return *this;
}

ConfigMap ConfigMap::child(const std::string& key) {
  auto impl = std::make_shared<Impl>();
  impl_->children.push_back(impl);
  impl->file = impl_->file;
  impl->prefix = impl_->prefix + key + ".";
  impl->sink = impl_->sink;
  if (auto v = impl_->lookup(key, false)) {
    if (!v->IsMap()) impl_->fail(key, "expected a mapping of keys");
    impl->node = *v;
  } else {
    impl->node = YAML::Node(YAML::NodeType::Map);
  }
  return ConfigMap(std::move(impl));
}

bool ConfigMap::has(const std::string& key) const { return impl_->node.IsMap() && impl_->node[key]; }

std::vector<std::string> ConfigMap::keys() const {
  std::vector<std::string> out;
  if (!impl_->node.IsMap()) return out;
  for (const auto& kv : impl_->node) out.push_back(kv.first.as<std::string>());
  return out;
}

void ConfigMap::fail(const std::string& key, const std::string& what) { impl_->fail(key, what); }

std::string ConfigMap::where(const std::string& key) const { return impl_->where(key); }

namespace {

// The first key of `impl` or of its children that nobody read.
template <typename Impl>
std::optional<std::string> first_unknown_key(const Impl& impl) {
  if (impl.node.IsMap()) {
    for (const auto& kv : impl.node) {
      const std::string key = kv.first.template as<std::string>();
      if (impl.read.count(key)) continue;
      std::string best;
      int best_d = 3;  // suggest only close matches
      for (const auto& known : impl.read) {
        const int d = edit_distance(key, known);
        if (d < best_d) best_d = d, best = known;
      }
      std::string what = "unknown key";
      if (!best.empty()) what += " (did you mean '" + best + "'?)";
      return impl.file + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + impl.prefix + key +
             ": " + what;
    }
  } else if (!impl.node.IsNull()) {
    return impl.file + ":" + std::to_string(impl.node.Mark().line + 1) + ": " + impl.prefix +
           ": expected a mapping of keys";
  }
  for (const auto& c : impl.children) {
    if (auto e = first_unknown_key(*c)) return e;
  }
  return std::nullopt;
}

}  // namespace

Status ConfigMap::finish() {
  if (impl_->sink->first) return Status::Error(*impl_->sink->first);
  if (auto e = first_unknown_key(*impl_)) return Status::Error(*e);
  return Status::Ok();
}

Expected<ConfigFile> ConfigFile::parse(const std::string& text, const std::string& name) {
  ConfigFile f;
  f.path_ = name;
  try {
    f.root_ = std::make_shared<YAML::Node>(YAML::Load(text));
  } catch (const YAML::ParserException& e) {
    return Status::Error(name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    return Status::Error(name + ": " + e.what());
  }
  return f;
}

Expected<ConfigFile> ConfigFile::load(const std::string& path) {
  ConfigFile f;
  f.path_ = path;
  try {
    f.root_ = std::make_shared<YAML::Node>(YAML::LoadFile(path));
  } catch (const YAML::BadFile&) {
    return Status::Error(path + ": cannot open file");
  } catch (const YAML::ParserException& e) {
    return Status::Error(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    return Status::Error(path + ": " + e.what());
  }
  return f;
}

ConfigMap ConfigFile::root() const {
  auto impl = std::make_shared<ConfigMap::Impl>();
  impl->file = path_;
  impl->node = *root_;
  impl->sink = std::make_shared<ErrorSink>();
  return ConfigMap(std::move(impl));
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace legged
