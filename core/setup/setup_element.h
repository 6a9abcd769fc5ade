#pragma once
// Reading OpenSim tool setup files (docs/run_tool.md): every child element of a tool is
// either read (honoured), accepted as having no effect for this tool (documented per
// element), or refused with an InputError naming the file, line and element. finish()
// refuses whatever no one asked for, so nothing in a setup file is silently ignored.
#include <set>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "core/common/error.h"

namespace gaitapp {

/// A setup file loaded: the document, the tool element and the folder paths resolve against.
struct SetupDocument {
  std::string file;                         // as given
  std::string folder;                       // folder of `file` (relative paths resolve here)
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* tool = nullptr;  // the element inside <OpenSimDocument>
  std::string toolType() const { return tool ? tool->Name() : ""; }
};

/// Loads `path`; the root must be <OpenSimDocument> with exactly one tool element.
void loadSetup(const std::string& path, SetupDocument& out);

/// One element whose children are consumed by name.
class SetupElement {
 public:
  SetupElement(const std::string& file, const tinyxml2::XMLElement* e);

  const tinyxml2::XMLElement* element() const { return e_; }
  SourceLoc loc() const;
  SourceLoc locOf(const char* child) const;  // the child's line, or the element's if absent
  bool has(const char* name) const;

  /// Trimmed text ("Unassigned" reads as empty), fallback when absent.
  std::string text(const char* name, const std::string& fallback = "");
  /// A finite number (or +-infinity when allowInfinite), fallback when absent or empty.
  double number(const char* name, double fallback, bool allowInfinite = false);
  std::vector<double> numbers(const char* name, int n);
  bool flag(const char* name, bool fallback);
  /// Whitespace-separated names ("all" stays a name).
  std::vector<std::string> names(const char* name);
  const tinyxml2::XMLElement* child(const char* name);
  /// Accepted with no effect (the caller documents why); empty or not.
  void noEffect(const char* name);
  /// Refused when present with a value other than `allowed` (compared as trimmed text,
  /// case-insensitively; "" = empty): "<name> = X is not supported: why".
  void refuseUnless(const char* name, const std::vector<std::string>& allowed, const std::string& why);
  /// Throws at the first child element not consumed: unknown or unsupported here.
  void finish() const;

 private:
  const tinyxml2::XMLElement* find(const char* name);
  std::string file_;
  const tinyxml2::XMLElement* e_;
  std::set<const tinyxml2::XMLElement*> used_;
};

/// The elements every tool has: input_directory, model_file, results_directory.
struct ToolPaths {
  std::string inputs;            // folder relative input files resolve against
  std::string modelFile;         // resolved ("" if none)
  std::string resultsDirectory;  // resolved (the setup's folder when empty)
  SourceLoc modelLoc;
};
ToolPaths readToolPaths(const SetupDocument& doc, SetupElement& tool);

/// The model of a run: `modelOverride` when given, else the setup's model_file.
std::string toolModelFile(const ToolPaths& paths, const std::string& modelOverride);

/// A file named in a setup: empty stays empty; relative paths resolve against `folder`.
std::string setupPath(const std::string& folder, const std::string& p);

}  // namespace gaitapp
