#include "core/common/error.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace gaitapp {

std::string formatLocated(const SourceLoc& loc, const std::string& message) {
  std::ostringstream os;
  if (!loc.file.empty()) {
    os << loc.file;
    if (loc.line > 0) os << ":" << loc.line;
    os << ": ";
  }
  if (!loc.element.empty()) os << "<" << loc.element << ">: ";
  os << message;
  return os.str();
}

InputError::InputError(SourceLoc loc, const std::string& message)
    : std::runtime_error(formatLocated(loc, message)), loc_(std::move(loc)), message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

static std::string numericalMessage(const std::string& stage, double time,
                                    const std::string& quantity, const std::string& detail) {
  std::ostringstream os;
  os << stage << " at t=" << time << " s: " << quantity << ": " << detail;
  return os.str();
}

NumericalError::NumericalError(const std::string& stage, double time, const std::string& quantity,
                               const std::string& detail)
    : std::runtime_error(numericalMessage(stage, time, quantity, detail)), stage_(stage), time_(time), quantity_(quantity) {}

InternalError::InternalError(const std::string& function, const std::string& quantity, const std::string& detail)
    : std::runtime_error(function + ": " + quantity + ": " + detail) {}

int exitStatusOf(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return 2;
  if (dynamic_cast<const NumericalError*>(&e)) return 3;
  return 1;
}

std::string errorLine(const std::exception& e) {
  if (dynamic_cast<const NumericalError*>(&e)) return std::string("numerical failure: ") + e.what();
  if (dynamic_cast<const InternalError*>(&e)) return std::string("internal error: ") + e.what();
  return std::string("error: ") + e.what();
}

void demandFailed(const char* expr, const char* file, int line, const std::string& msg) {
  std::fprintf(stderr, "gaitapp internal error: %s:%d: %s failed: %s\n", file, line, expr, msg.c_str());
  std::abort();
}

}  // namespace gaitapp
