#include "core/setup/tool_models.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace gaitapp {

std::shared_ptr<const Model> ToolModels::load(const ToolPaths& paths, const std::string& modelOverride,
                                              const Registry& registry) {
  namespace fs = std::filesystem;
  const std::string file = toolModelFile(paths, modelOverride);
  std::error_code ec;
  const fs::path canonical = fs::canonical(file, ec);
  if (ec) return loadModel(file, registry);  // loadModel names the file's problem
  const auto size = fs::file_size(canonical, ec);
  const auto time = fs::last_write_time(canonical, ec).time_since_epoch().count();
  if (ec) return loadModel(file, registry);
  const std::string key = canonical.string() + "\n" + std::to_string(size) + "\n" + std::to_string(time);
  auto it = models_.find(key);
  if (it != models_.end()) return it->second;
  // Another file with the same bytes (OpenSim's example setups name one model under two names).
  // Read whole (an istreambuf_iterator copy took 28 instructions a byte: 17 M for the 0.6 MB
  // model); a file that changed size meanwhile reads short and matches no other.
  std::ifstream in(canonical, std::ios::binary);
  std::string bytes(static_cast<size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<size_t>(in.gcount()));
  for (const auto& [content, model] : byContent_)
    if (content == bytes) return models_.emplace(key, model).first->second;
  std::shared_ptr<const Model> model = loadModel(file, registry);
  byContent_.emplace_back(std::move(bytes), model);
  return models_.emplace(key, model).first->second;
}

std::shared_ptr<const Model> toolModel(const ToolPaths& paths, const std::string& modelOverride,
                                       const Registry& registry, ToolModels* models) {
  if (models) return models->load(paths, modelOverride, registry);
  return loadModel(toolModelFile(paths, modelOverride), registry);
}

}  // namespace gaitapp
