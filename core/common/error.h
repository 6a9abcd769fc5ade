#pragma once
// Two tiers of errors (docs/errors.md):
//  * InputError: bad user input. Carries file, line and element; caught once in app/
//    and printed as one line "file:line: <element>: message"; exit status 2.
//    (NumericalError: a stage that fails on valid input, exit status 3.)
//  * InternalError: a broken internal invariant (a bug), naming the function and the
//    quantity; exit status 1. GAITAPP_DEMAND: the same where unwinding is not safe; aborts.
#include <stdexcept>
#include <string>

namespace gaitapp {

/// Where in an input a value came from. line == 0 means "no line" (e.g. a command-line value).
struct SourceLoc {
  std::string file;     // path as given by the user
  int line = 0;         // 1-based line number, 0 if unknown
  std::string element;  // XML element name, column name, option name, ...
};

/// Formats "file:line: <element>: message" leaving out the parts that are empty.
std::string formatLocated(const SourceLoc& loc, const std::string& message);

/// Bad user input. what() is the full one-line message.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLoc loc, const std::string& message);
  explicit InputError(const std::string& message);
  const SourceLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
};

/// A numerical failure in a pipeline stage (NaN, infeasible QP, IK divergence).
/// Names the stage, the time and the quantity.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& stage, double time, const std::string& quantity,
                 const std::string& detail);
  const std::string& stage() const { return stage_; }
  double time() const { return time_; }
  const std::string& quantity() const { return quantity_; }

 private:
  std::string stage_;
  double time_;
  std::string quantity_;
};

/// A broken internal invariant: a bug, not bad input. Names the function and the quantity.
class InternalError : public std::runtime_error {
 public:
  InternalError(const std::string& function, const std::string& quantity, const std::string& detail);
};

/// The exit status of an error that reached the top of a process: 2 InputError, 3
/// NumericalError, 1 InternalError and anything else (app/commands.cpp, a sweep's study process).
int exitStatusOf(const std::exception& e);

/// The one line printed for such an error (without the "gaitapp: " prefix), e.g.
/// "error: study.xml:12: <strength>: ..." or "internal error: ...".
std::string errorLine(const std::exception& e);

[[noreturn]] void demandFailed(const char* expr, const char* file, int line, const std::string& msg);

}  // namespace gaitapp

/// Internal invariant: aborts with a message. Not for user input.
#define GAITAPP_DEMAND(cond, msg)                                             \
  do {                                                                        \
    if (!(cond)) ::gaitapp::demandFailed(#cond, __FILE__, __LINE__, (msg));   \
  } while (0)

/// Throws InputError(loc, msg) unless cond holds.
#define GAITAPP_THROW_UNLESS(cond, loc, msg)                  \
  do {                                                        \
    if (!(cond)) throw ::gaitapp::InputError((loc), (msg));   \
  } while (0)
