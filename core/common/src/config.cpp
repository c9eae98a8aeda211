#include "surround/common/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace surround {

struct ConfigReader::Shared {
  std::string origin;
  Status first_error;
  std::set<std::string> read_keys;      // full dotted keys asked for
  std::set<std::string> sections;       // full dotted prefixes of sections opened
  std::shared_ptr<YAML::Node> root;
};

ConfigReader::ConfigReader(std::shared_ptr<Shared> shared, std::shared_ptr<YAML::Node> node, std::string prefix)
    : shared_(std::move(shared)), node_(std::move(node)), prefix_(std::move(prefix)) {}

Result<ConfigReader> ConfigReader::from_string(const std::string& yaml_text, const std::string& origin) {
  auto shared = std::make_shared<Shared>();
  shared->origin = origin;
  try {
    auto node = std::make_shared<YAML::Node>(YAML::Load(yaml_text));
    if (!node->IsNull() && !node->IsMap()) {
      return invalid_argument(origin + ": the top level must be a mapping of keys to values");
    }
    shared->root = node;
    shared->sections.insert("");
    return ConfigReader(shared, node, "");
  } catch (const YAML::Exception& e) {
    return invalid_argument(origin + ": not valid YAML: " + e.what());
  }
}

Result<ConfigReader> ConfigReader::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot open config file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return from_string(ss.str(), path);
}

ConfigReader ConfigReader::empty() {
  auto r = from_string("{}", "<defaults>");
  return std::move(r).value();
}

std::string ConfigReader::full_key(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

ConfigReader ConfigReader::section(const std::string& key) const {
  std::string full = full_key(key);
  shared_->sections.insert(full);
  shared_->read_keys.insert(full);
  auto child = std::make_shared<YAML::Node>();
  if (node_ && node_->IsMap() && (*node_)[key]) {
    YAML::Node n = (*node_)[key];
    if (!n.IsMap() && !n.IsNull()) {
      const_cast<ConfigReader*>(this)->record_error(
          invalid_argument(shared_->origin + ": " + full + " must be a mapping of keys to values"));
    } else {
      *child = n;
    }
  }
  return ConfigReader(shared_, child, full);
}

bool ConfigReader::has(const std::string& key) const {
  return node_ && node_->IsMap() && static_cast<bool>((*node_)[key]);
}

void ConfigReader::record_error(Status s) {
  if (shared_->first_error.ok()) shared_->first_error = std::move(s);
}

void ConfigReader::fail(const std::string& key, const std::string& message) {
  record_error(invalid_argument(shared_->origin + ": " + full_key(key) + " " + message));
}

namespace {
std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

void ConfigReader::read(const std::string& key, double& out, double min, double max) {
  shared_->read_keys.insert(full_key(key));
  if (!has(key)) return;
  double v = 0;
  try {
    v = (*node_)[key].as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a number in [" + fmt(min) + ", " + fmt(max) + "], got '" +
                  (*node_)[key].as<std::string>("?") + "'");
    return;
  }
  if (!std::isfinite(v) || v < min || v > max) {
    fail(key, "= " + fmt(v) + " is out of range: allowed [" + fmt(min) + ", " + fmt(max) + "]");
    return;
  }
  out = v;
}

void ConfigReader::read(const std::string& key, int& out, int min, int max) {
  shared_->read_keys.insert(full_key(key));
  if (!has(key)) return;
  long long v = 0;
  try {
    v = (*node_)[key].as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "], got '" +
                  (*node_)[key].as<std::string>("?") + "'");
    return;
  }
  if (v < min || v > max) {
    fail(key, "= " + std::to_string(v) + " is out of range: allowed [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
    return;
  }
  out = static_cast<int>(v);
}

void ConfigReader::read(const std::string& key, bool& out) {
  shared_->read_keys.insert(full_key(key));
  if (!has(key)) return;
  try {
    out = (*node_)[key].as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "must be true or false, got '" + (*node_)[key].as<std::string>("?") + "'");
  }
}

void ConfigReader::read(const std::string& key, std::string& out, const std::vector<std::string>& allowed) {
  shared_->read_keys.insert(full_key(key));
  if (!has(key)) return;
  std::string v;
  try {
    v = (*node_)[key].as<std::string>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a string");
    return;
  }
  if (!allowed.empty()) {
    bool found = false;
    std::string list;
    for (const auto& a : allowed) {
      found = found || a == v;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!found) {
      fail(key, "= '" + v + "' is not allowed: use one of " + list);
      return;
    }
  }
  out = v;
}

Status ConfigReader::status() const { return shared_->first_error; }

namespace {
void collect_unknown(const YAML::Node& node, const std::string& prefix, const std::set<std::string>& read_keys,
                     const std::set<std::string>& sections, std::string& first_unknown) {
  if (!node.IsMap() || !first_unknown.empty()) return;
  for (const auto& kv : node) {
    std::string key = kv.first.as<std::string>("");
    std::string full = prefix.empty() ? key : prefix + "." + key;
    if (!read_keys.count(full)) {
      first_unknown = full;
      return;
    }
    if (sections.count(full)) collect_unknown(kv.second, full, read_keys, sections, first_unknown);
  }
}
}  // namespace

Status ConfigReader::finish() const {
  if (!shared_->first_error.ok()) return shared_->first_error;
  std::string unknown;
  if (shared_->root) collect_unknown(*shared_->root, "", shared_->read_keys, shared_->sections, unknown);
  if (!unknown.empty()) {
    return invalid_argument(shared_->origin + ": unknown key '" + unknown + "' (check its spelling and section)");
  }
  return Status::ok_status();
}

}  // namespace surround
