#pragma once
// RunContext: what the caller of a pipeline run provides besides the mesh and the options —
// cancellation, progress and a logger. Core never prints: messages go to `log`.
// The callbacks may be called from worker threads; they must be thread-safe.

#include <functional>
#include <string>

#include "core/error.h"

namespace dcquad {

enum class LogLevel { kDebug, kInfo, kWarning };

struct RunContext {
  std::function<bool()> is_cancelled;                                // polled between steps
  std::function<void(const std::string& stage, double fraction)> progress;  // fraction in [0, 1]
  std::function<void(LogLevel, const std::string&)> log;

  bool cancelled() const { return is_cancelled && is_cancelled(); }
  // \throw Error(kCancelled) if the caller asked to stop; stages call it between steps.
  void throw_if_cancelled() const;
  void report(const std::string& stage, double fraction) const {
    if (progress) progress(stage, fraction);
  }
  void message(LogLevel level, const std::string& text) const {
    if (log) log(level, text);
  }
};

inline void RunContext::throw_if_cancelled() const {
  if (cancelled()) throw Error(ErrorKind::kCancelled, "cancelled");
}

}  // namespace dcquad
