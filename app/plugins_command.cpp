#include "app/plugins_command.h"

#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "core/plugin/plugin_loader.h"

namespace gaitapp::app {


namespace {

// A bound as text: "inf" / "-inf" for the registry's +-1e300 sentinels.
std::string bound(double v) {
  if (v >= 1e300) return "inf";
  if (v <= -1e300) return "-inf";
  std::ostringstream os;
  os << v;
  return os.str();
}

template <class C>
void printCatalog(const C& catalog, const std::string& title, std::ostream& os) {
  const auto items = catalog.list();
  os << title << " (" << items.size() << ")" << (items.empty() ? ": none\n" : ":\n");
  for (const PluginInfo* i : items) {
    os << "  " << i->name << "  [" << i->origin << "]\n";
    if (!i->summary.empty()) os << "      " << i->summary << "\n";
    if (!i->aliases.empty()) {
      os << "      aliases:";
      for (const auto& a : i->aliases) os << " " << a;
      os << "\n";
    }
    // One aligned line per parameter: name, unit, default, [min, max], meaning.
    size_t w = 0;
    for (const auto& p : i->params) w = std::max(w, p.name.size());
    for (const auto& p : i->params)
      os << "      " << std::left << std::setw(static_cast<int>(w)) << p.name << "  "
         << std::setw(5) << p.unit << "  default " << std::setw(9) << p.defaultValue << "  ["
         << bound(p.min) << ", " << bound(p.max) << "]  " << p.meaning << "\n";
  }
}

}  // namespace

void printPlugins(const Registry& registry, std::ostream& os) {
  printCatalog(registry.muscles, "muscle models", os);
  printCatalog(registry.objectives, "objectives", os);
  printCatalog(registry.planners, "planners", os);
}

void loadCommandLinePlugins(Registry& registry, std::vector<std::string>& args) {
  loadPluginsFromSearchPath(registry);
  std::vector<std::string> rest;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--plugin") {
      rest.push_back(args[i]);
      continue;
    }
    if (i + 1 >= args.size()) throw UsageError("--plugin needs a FILE argument");
    const std::string file = args[++i];
    loadPlugin(registry, file, SourceLoc{"--plugin", 0, ""});
  }
  args = std::move(rest);
}

int runPluginsCommand(Registry& registry, const std::vector<std::string>& args) {
  if (!args.empty()) throw UsageError("plugins: unexpected argument '" + args[0] + "'");
  printPlugins(registry, std::cout);
  return 0;
}

}  // namespace gaitapp::app
