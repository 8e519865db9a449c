#pragma once
// Progress reporting with cancellation (ARCHITECTURE.md, Conventions): long
// work calls the ProgressFn with a fraction in [0,1] and a short message; the
// callback returns false to cancel, which the work turns into sb::Error
// (ErrorCode::Cancelled) after leaving its inputs untouched.
#include <functional>
#include <string>

#include "algorithms/core/error.h"

namespace sb {

using ProgressFn = std::function<bool(double fraction, const std::string& message)>;

// Calls `progress` (when set) and throws ErrorCode::Cancelled when it asks to stop.
inline void reportProgress(const ProgressFn& progress, double fraction, const std::string& message) {
  if (progress && !progress(fraction, message))
    throw Error(ErrorCode::Cancelled, "cancelled by the user during: " + message);
}

} // namespace sb
