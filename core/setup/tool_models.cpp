#include "core/setup/tool_models.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/dynamics/kinematics_input.h"

namespace gaitapp {

namespace {

// "canonical path\nsize\nmodification time" of a file, "" if any of them cannot be had.
std::string fileState(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path canonical = fs::canonical(file, ec);
  if (ec) return "";
  const auto size = fs::file_size(canonical, ec);
  if (ec) return "";
  const auto time = fs::last_write_time(canonical, ec).time_since_epoch().count();
  if (ec) return "";
  return canonical.string() + "\n" + std::to_string(size) + "\n" + std::to_string(time);
}

// The whole file ("" if it cannot be read: the reader that follows names the problem).
std::string fileBytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return "";
  std::string bytes(static_cast<size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<size_t>(in.gcount()));
  return bytes;
}

}  // namespace

const Motion& ToolModels::kinematics(const Model& model, const std::string& coordinatesFile, double lowpassHz) {
  std::string bytes = fileBytes(coordinatesFile);
  for (const Kinematics& k : kinematics_)
    if (k.model == &model && k.lowpassHz == lowpassHz && !bytes.empty() && k.bytes == bytes) return k.motion;
  KinematicsOptions o;
  o.coordinatesFile = coordinatesFile;
  o.lowpassHz = lowpassHz;
  Motion m = readKinematics(model, o);
  kinematics_.push_back({&model, lowpassHz, std::move(bytes), std::move(m)});
  return kinematics_.back().motion;
}

const ExternalLoadsSpec& ToolModels::externalLoads(const std::string& file) {
  const std::string xmlState = fileState(file);
  for (const Loads& l : loads_)
    if (!xmlState.empty() && l.xmlState == xmlState && fileState(l.spec.datafile) == l.dataState) return l.spec;
  ExternalLoadsSpec spec = readExternalLoads(file);
  const std::string dataState = fileState(spec.datafile);
  loads_.push_back({xmlState, dataState, std::move(spec)});
  return loads_.back().spec;
}

std::shared_ptr<const Model> ToolModels::load(const ToolPaths& paths, const std::string& modelOverride,
                                              const Registry& registry) {
  const std::string file = toolModelFile(paths, modelOverride);
  const std::string key = fileState(file);
  if (key.empty()) return loadModel(file, registry);  // loadModel names the file's problem
  auto it = models_.find(key);
  if (it != models_.end()) return it->second;
  // Another file with the same bytes (OpenSim's example setups name one model under two names).
  std::string bytes = fileBytes(file);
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
