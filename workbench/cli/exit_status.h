#pragma once
// The exit statuses of sketchbench, one per class of failure (the table is in
// docs/cli.md and `sketchbench --help`): a script or CI job tells bad input
// from a missing file or a numerical failure without parsing stderr. CLI11's
// own statuses (100 and above) remain for command lines it cannot parse.
#include "algorithms/core/error.h"

namespace sb::cli {

inline int exitStatus(ErrorCode code) {
  switch (code) {
  case ErrorCode::InvalidArgument: return 2;
  case ErrorCode::FileNotFound: return 3;
  case ErrorCode::FileFormat: return 4;
  case ErrorCode::InvalidMesh: return 5;
  case ErrorCode::InvalidSketch: return 6;
  case ErrorCode::NumericalFailure: return 7;
  case ErrorCode::NoDisplay: return 8;
  case ErrorCode::Cancelled: return 9;
  case ErrorCode::IoError: return 10;
  case ErrorCode::Internal: return 1;
  }
  return 1;
}

// The table, for --help.
inline const char* exitStatusTable() {
  return "Exit status: 0 success, 1 internal error (a bug), 2 bad argument, 3 file not found, 4 malformed or unsupported file,\n"
         "5 invalid mesh, 6 invalid sketch, 7 numerical failure, 8 no display, 9 cancelled, 10 write failed;\n"
         "100 and above: the command line could not be parsed.";
}

} // namespace sb::cli
