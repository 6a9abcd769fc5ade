#pragma once
// Minimal command-line option parsing: `--name value`, `--flag`, and positional arguments.
// Unknown options are a UsageError naming the option and listing the known ones.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace gaitapp::app {

struct OptionSpec {
  std::string name;       // without the leading "--"
  bool takesValue = true;
  bool repeatable = false;
};

class Options {
 public:
  Options(const std::string& command, const std::vector<OptionSpec>& specs, const std::vector<std::string>& args);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /// The value of a required option; UsageError if absent.
  const std::string& require(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback = "") const;
  double getDouble(const std::string& name, double fallback) const;
  int getInt(const std::string& name, int fallback) const;
  /// The same, and a UsageError naming the option unless the value lies in [lo, hi].
  int getInt(const std::string& name, int fallback, int lo, int hi) const;
  std::vector<std::string> all(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::string command_;
  std::multimap<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace gaitapp::app
