#pragma once
// Sizes in a VTK XML PolyData file checked before VTK reads it (the rule:
// "no reader trusts sizes or counts from a file before checking them against
// the file's length"). VTK 9.1's vtkXMLPolyDataReader allocates what the file
// declares (the element counts of each Piece, the block table of a compressed
// array) before reading the data; a mangled header made it ask for 6.5 GB
// (tests/fuzz/regressions/mesh_vtp). This check reads only the XML tags and
// the binary headers, never the data.
#include <string>

namespace sb {

// Throws sb::Error (FileFormat, naming `path` and the array) when a Piece
// declares more points or cells than the file could hold even at zlib's best
// ratio, or an appended or inline-binary array's header declares blocks or
// bytes beyond the end of the data. Files that pass may still be refused by VTK.
void checkVtpSizes(const std::string& path, const std::string& data);

} // namespace sb
