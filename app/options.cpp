#include "app/options.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "app/commands.h"

namespace gaitapp::app {

Options::Options(const std::string& command, const std::vector<OptionSpec>& specs,
                 const std::vector<std::string>& args)
    : command_(command) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0 || a.size() == 2) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    auto eq = name.find('=');
    bool inlineValue = eq != std::string::npos;
    if (inlineValue) value = name.substr(eq + 1), name = name.substr(0, eq);
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name) spec = &s;
    if (!spec) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "--" : ", --") + s.name;
      throw UsageError(command_ + ": unknown option '--" + name + "' (options: " + known + ")");
    }
    if (spec->takesValue && !inlineValue) {
      if (i + 1 >= args.size()) throw UsageError(command_ + ": option '--" + name + "' needs a value");
      value = args[++i];
    }
    if (!spec->repeatable && values_.count(name))
      throw UsageError(command_ + ": option '--" + name + "' given twice");
    values_.emplace(name, value);
  }
}

const std::string& Options::require(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw UsageError(command_ + ": missing required option --" + name);
  return it->second;
}

std::string Options::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double Options::getDouble(const std::string& name, double fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v))
    throw UsageError(command_ + ": option --" + name + " expects a number, got '" + it->second + "'");
  return v;
}

int Options::getInt(const std::string& name, int fallback) const {
  return getInt(name, fallback, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
}

int Options::getInt(const std::string& name, int fallback, int lo, int hi) const {
  double v = getDouble(name, fallback);
  // Checked as a double: a value beyond int would wrap in the conversion.
  if (v != std::floor(v) || v < lo || v > hi)
    throw UsageError(command_ + ": option --" + name + " expects a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + get(name) + "'");
  return static_cast<int>(v);
}

std::vector<std::string> Options::all(const std::string& name) const {
  std::vector<std::string> out;
  auto r = values_.equal_range(name);
  for (auto it = r.first; it != r.second; ++it) out.push_back(it->second);
  return out;
}

}  // namespace gaitapp::app
