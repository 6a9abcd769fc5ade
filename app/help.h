#pragma once
// The help of the `gaitapp` command: every command's one-line summary and its --help text.
#include <optional>
#include <string>
#include <vector>

namespace gaitapp::app {

/// `gaitapp`, `gaitapp --help`, `gaitapp COMMAND --help`, `gaitapp STUDY.xml --help`: prints
/// the help and returns the exit status (2 for no arguments at all); otherwise nullopt.
std::optional<int> printHelpIfAsked(const std::vector<std::string>& args);

/// `gaitapp STUDY.xml ...`: the first argument ends in .xml.
bool isStudyFile(const std::string& arg);

/// A command gaitapp has (inspect, so, sweep, ...).
bool isCommand(const std::string& name);

/// Help text of the `plugins` command.
extern const char* const kPluginsHelp;

}  // namespace gaitapp::app
