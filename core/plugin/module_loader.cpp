#include "core/plugin/module_loader.h"

#include <dlfcn.h>

#include <filesystem>

#include "core/common/error.h"
#include "core/report/report_module.h"

namespace gaitapp {

std::string coreLibraryFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&coreLibraryFolder), &info) == 0 || !info.dli_fname) return "";
  return std::filesystem::path(info.dli_fname).parent_path().string();
}

void* loadModuleSymbol(const std::string& library, const char* symbol) {
  const std::string beside = coreLibraryFolder();
  void* handle = nullptr;
  std::string why;
  if (!beside.empty()) {
    handle = dlopen((beside + "/" + library).c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) why = dlerror();
  }
  if (!handle) handle = dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) {
    const char* e = dlerror();
    throw InternalError("loadModuleSymbol", library, (why.empty() ? std::string() : why + "; ") + (e ? e : "not found"));
  }
  dlerror();
  void* f = dlsym(handle, symbol);
  if (!f) {
    const char* e = dlerror();
    throw InternalError("loadModuleSymbol", library + " " + symbol, e ? e : "no such symbol");
  }
  return f;
}

const ReportModule& reportModule() {
  static const ReportModule* module = [] {
    using Entry = const ReportModule* (*)();
    const ReportModule* m = reinterpret_cast<Entry>(loadModuleSymbol("libgaitapp_report.so", "gaitapp_report_module"))();
    if (!m || m->version != kReportModuleVersion)
      throw InternalError("reportModule", "libgaitapp_report.so version",
                          "expected " + std::to_string(kReportModuleVersion) + ", got " + std::to_string(m ? m->version : -1));
    return m;
  }();
  return *module;
}

}  // namespace gaitapp
