#include "launch/keys/security_policy.h"

#include <yaml-cpp/yaml.h>

#include <set>

namespace legged::keys {

namespace {

Expected<Protection> parse_protection(const YAML::Node& n, const std::string& where) {
  const std::string v = n.as<std::string>("");
  if (v == "none") return Protection::kNone;
  if (v == "sign") return Protection::kSign;
  if (v == "encrypt") return Protection::kEncrypt;
  return Status::Error(where + ": '" + v + "' is not none, sign or encrypt");
}

Status check_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) {
  if (!map.IsMap()) return Status::Error(where + ": expected a mapping");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) return Status::Error(where + "." + key + ": unknown key");
  }
  return Status::Ok();
}

Expected<std::vector<std::string>> string_list(const YAML::Node& n, const std::string& where) {
  if (!n) return std::vector<std::string>{};
  if (!n.IsSequence()) return Status::Error(where + ": expected a list");
  std::vector<std::string> out;
  for (const auto& item : n) out.push_back(item.as<std::string>());
  return out;
}

Expected<std::vector<AccessRule>> parse_rules(const YAML::Node& n, const std::string& where) {
  std::vector<AccessRule> out;
  if (!n) return out;
  if (!n.IsSequence()) return Status::Error(where + ": expected a list of rules");
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (Status s = check_keys(n[i], {"topics", "partitions"}, at); !s.ok()) return s;
    auto topics = string_list(n[i]["topics"], at + ".topics");
    if (!topics) return topics.status();
    if (topics->empty()) return Status::Error(at + ".topics: a rule needs at least one topic");
    auto partitions = string_list(n[i]["partitions"], at + ".partitions");
    if (!partitions) return partitions.status();
    out.push_back({*topics, *partitions});
  }
  return out;
}

std::string substitute(std::string s, const std::string& robot, const std::string& team) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"${robot}", robot}, {"${team}", team}}) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) {
      s.replace(at, key.size(), value);
    }
  }
  return s;
}

// The policy's name for an identity: "robot" for every robot.
std::string policy_name(const dds::SecurityIdentity& id) {
  return id.role == dds::SecurityRole::kRobot ? "robot" : id.name();
}

}  // namespace

const char* protection_xml(Protection p) {
  switch (p) {
    case Protection::kNone: return "NONE";
    case Protection::kSign: return "SIGN";
    case Protection::kEncrypt: return "ENCRYPT";
  }
  return "ENCRYPT";
}

IdentityGrant SecurityPolicy::grant_for(const dds::SecurityIdentity& identity) const {
  auto it = identities.find(policy_name(identity));
  if (it == identities.end()) return {};
  if (!identity.robot) return it->second;
  const std::string robot = dds::robot_partition(*identity.robot);
  const std::string team = team_colour_name(identity.robot->team);
  IdentityGrant g = it->second;
  for (auto* rules : {&g.publish, &g.subscribe}) {
    for (auto& rule : *rules) {
      for (auto& t : rule.topics) t = substitute(t, robot, team);
      for (auto& p : rule.partitions) p = substitute(p, robot, team);
    }
  }
  return g;
}

Expected<SecurityPolicy> load_security_policy(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return Status::Error(path + ": " + e.what());
  }
  const std::string w = path;
  if (Status s = check_keys(root,
                            {"validity_days", "domains", "robots", "discovery_protection", "liveliness_protection",
                             "topics", "identities"},
                            w);
      !s.ok()) {
    return s;
  }
  SecurityPolicy p;
  try {
    if (root["validity_days"]) p.validity_days = root["validity_days"].as<int>();
    if (p.validity_days < 1 || p.validity_days > 3650) {
      return Status::Error(w + ": validity_days: " + std::to_string(p.validity_days) + " is out of range 1..3650");
    }
    if (const auto d = root["domains"]) {
      if (Status s = check_keys(d, {"min", "max"}, w + ": domains"); !s.ok()) return s;
      p.domain_min = d["min"].as<int>();
      p.domain_max = d["max"].as<int>();
    }
    for (const auto& [key, field] : {std::pair<const char*, Protection*>{"discovery_protection", &p.discovery},
                                     {"liveliness_protection", &p.liveliness}}) {
      if (!root[key]) continue;
      auto v = parse_protection(root[key], w + ": " + key);
      if (!v) return v.status();
      *field = *v;
    }
    const YAML::Node topics = root["topics"];
    if (!topics || !topics.IsSequence() || topics.size() == 0) return Status::Error(w + ": topics: expected a list");
    for (size_t i = 0; i < topics.size(); ++i) {
      const std::string at = w + ": topics[" + std::to_string(i) + "]";
      if (Status s = check_keys(topics[i], {"topic", "data", "metadata", "why"}, at); !s.ok()) return s;
      TopicProtection t;
      t.topic = topics[i]["topic"].as<std::string>("");
      if (t.topic.empty()) return Status::Error(at + ".topic: missing");
      auto data = parse_protection(topics[i]["data"], at + ".data");
      if (!data) return data.status();
      auto meta = parse_protection(topics[i]["metadata"], at + ".metadata");
      if (!meta) return meta.status();
      t.data = *data;
      t.metadata = *meta;
      t.why = topics[i]["why"].as<std::string>("");
      p.topics.push_back(t);
    }
    const YAML::Node ids = root["identities"];
    if (!ids || !ids.IsMap()) return Status::Error(w + ": identities: expected a mapping");
    for (const auto& kv : ids) {
      const std::string name = kv.first.as<std::string>();
      const std::string at = w + ": identities." + name;
      if (Status s = check_keys(kv.second, {"publish", "subscribe"}, at); !s.ok()) return s;
      IdentityGrant g;
      auto pub = parse_rules(kv.second["publish"], at + ".publish");
      if (!pub) return pub.status();
      auto sub = parse_rules(kv.second["subscribe"], at + ".subscribe");
      if (!sub) return sub.status();
      g.publish = *pub;
      g.subscribe = *sub;
      p.identities[name] = g;
    }
  } catch (const YAML::Exception& e) {
    return Status::Error(w + ": " + e.what());
  }
  std::set<std::string> wanted;
  for (const auto& id : dds::all_identities()) wanted.insert(policy_name(id));
  for (const auto& name : wanted) {
    if (!p.identities.count(name)) return Status::Error(w + ": identities." + name + ": missing");
  }
  for (const auto& [name, grant] : p.identities) {
    if (!wanted.count(name)) return Status::Error(w + ": identities." + name + ": not an identity of a match");
  }
  return p;
}

}  // namespace legged::keys
