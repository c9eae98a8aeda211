// Reads a module's parameters from a YAML config file and validates them.
//
//   ConfigReader cfg = ...;            // from_file / from_string
//   ConfigReader t = cfg.section("tracker");
//   t.read("gate_chi2", params.gate_chi2, 1.0, 100.0);   // keeps the default if absent
//   SURROUND_RETURN_IF_ERROR(cfg.finish());              // first error, or an unknown key
//
// Every error names the full dotted key and the allowed range, e.g.
//   "tracker.gate_chi2 = -3 is out of range: allowed [1, 100]".
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "surround/common/status.hpp"

namespace YAML {
class Node;
}

namespace surround {

class ConfigReader {
 public:
  static Result<ConfigReader> from_file(const std::string& path);
  static Result<ConfigReader> from_string(const std::string& yaml_text, const std::string& origin = "<string>");
  // An empty config: every read keeps its default.
  static ConfigReader empty();

  // A reader for a nested mapping; absent sections read as empty. Errors go to the root.
  ConfigReader section(const std::string& key) const;
  bool has(const std::string& key) const;

  void read(const std::string& key, double& out, double min, double max);
  void read(const std::string& key, int& out, int min, int max);
  void read(const std::string& key, bool& out);
  void read(const std::string& key, std::string& out, const std::vector<std::string>& allowed = {});

  // Records an error of the caller's own (e.g. a cross-key constraint) on a key.
  void fail(const std::string& key, const std::string& message);

  // OK, or the first error; also fails on any key under the sections read that no read() asked for
  // (a typo in a config file must not pass silently).
  Status finish() const;
  // The first error so far (without the unknown-key check).
  Status status() const;

  std::string full_key(const std::string& key) const;

 private:
  struct Shared;
  ConfigReader(std::shared_ptr<Shared> shared, std::shared_ptr<YAML::Node> node, std::string prefix);
  void record_error(Status s);
  std::shared_ptr<Shared> shared_;
  std::shared_ptr<YAML::Node> node_;
  std::string prefix_;
};

}  // namespace surround
