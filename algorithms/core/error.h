#pragma once
// sb::Error: the one exception type of SketchBench. Every failure a user can
// cause (bad file, degenerate sketch, singular system) is reported with a code
// and one sentence that names the problem (ARCHITECTURE.md, "Errors").
#include <stdexcept>
#include <string>

namespace sb {

enum class ErrorCode {
  InvalidArgument,  // a parameter or value out of its documented range
  FileNotFound,     // a path that does not exist or cannot be opened
  FileFormat,       // a file that exists but is malformed or unsupported
  InvalidMesh,      // mesh data that breaks the TriMesh invariants
  InvalidSketch,    // empty, degenerate or inconsistent sketch data
  NumericalFailure, // singular system, failed factorisation, non-convergence
  NoDisplay,        // rendering was asked for without an X display
  Cancelled,        // the user cancelled through a ProgressFn
  IoError,          // a write, rename or fsync failed
  Internal          // a broken invariant of SketchBench itself (a bug)
};

const char* errorCodeName(ErrorCode code);

class Error : public std::runtime_error {
public:
  Error(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }

private:
  ErrorCode code_;
};

} // namespace sb
