#include "algorithms/core/error.h"

namespace sb {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
  case ErrorCode::InvalidArgument: return "invalid-argument";
  case ErrorCode::FileNotFound: return "file-not-found";
  case ErrorCode::FileFormat: return "file-format";
  case ErrorCode::InvalidMesh: return "invalid-mesh";
  case ErrorCode::InvalidSketch: return "invalid-sketch";
  case ErrorCode::NumericalFailure: return "numerical-failure";
  case ErrorCode::NoDisplay: return "no-display";
  case ErrorCode::Cancelled: return "cancelled";
  case ErrorCode::IoError: return "io-error";
  case ErrorCode::Internal: return "internal";
  }
  return "unknown";
}

} // namespace sb
