#pragma once
// File helpers: whole-file reads with clear errors, and atomic writes
// (temp file in the same folder, fsync, rename) so a crash or a full disk
// never leaves a half-written project or result behind.
#include <cstdint>
#include <string>

namespace sb {

// Reads a whole file; throws sb::Error (FileNotFound / IoError) naming the path.
std::string readFile(const std::string& path);

// Writes `data` to `path` atomically: the old file stays intact until the new
// one is complete on disk. Throws sb::Error (IoError) naming the path.
void atomicWriteFile(const std::string& path, const std::string& data);

std::uintmax_t fileSize(const std::string& path);

// Lower-case extension without the dot ("OFF" -> "off"; "" when none).
std::string fileExtension(const std::string& path);

} // namespace sb
