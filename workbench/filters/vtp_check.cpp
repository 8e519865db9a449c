#include "workbench/filters/vtp_check.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "algorithms/core/error.h"

namespace sb {

namespace {

// zlib's largest expansion is about 1032:1; with the headers, any array of a
// file of L bytes decodes to fewer than kMaxRatio * L + kSlack bytes.
constexpr double kMaxRatio = 1100.0;
constexpr double kSlack = 65536.0;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::FileFormat, path + ": " + what);
}

// The value of attribute `name` in the tag text (between '<' and '>'); "" when absent.
std::string attribute(const std::string& tag, const char* name) {
  const std::string key = std::string(" ") + name + "=\"";
  std::size_t at = tag.find(key);
  if (at == std::string::npos) {
    const std::string alt = std::string("\n") + name + "=\""; // attributes on their own lines
    at = tag.find(alt);
    if (at == std::string::npos) return {};
  }
  const std::size_t begin = at + key.size(), end = tag.find('"', begin);
  return end == std::string::npos ? std::string() : tag.substr(begin, end - begin);
}

// A non-negative integer attribute (absent: 0); anything else is refused.
double count(const std::string& path, const std::string& tag, const char* name) {
  const std::string v = attribute(tag, name);
  if (v.empty()) return 0;
  double n = 0;
  for (const char c : v) {
    if (c < '0' || c > '9') fail(path, std::string("attribute ") + name + "=\"" + v + "\" is not a count");
    n = n * 10 + (c - '0');
  }
  return n;
}

// Every tag named `element` (its text between '<' and '>') with where it ends.
struct Tag {
  std::string text;
  std::size_t end;
};
std::vector<Tag> tags(const std::string& data, const char* element) {
  std::vector<Tag> out;
  const std::string open = std::string("<") + element;
  for (std::size_t at = data.find(open); at != std::string::npos; at = data.find(open, at + 1)) {
    const char next = at + open.size() < data.size() ? data[at + open.size()] : '\0';
    if (next != ' ' && next != '\n' && next != '\t' && next != '\r' && next != '>' && next != '/') continue;
    const std::size_t end = data.find('>', at);
    if (end == std::string::npos) break;
    out.push_back({data.substr(at, end - at + 1), end + 1});
  }
  return out;
}

int base64Value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// Up to `bytes` bytes decoded from base64 text starting at `from` (whitespace skipped).
std::vector<unsigned char> base64Prefix(const std::string& data, std::size_t from, std::size_t bytes) {
  std::vector<unsigned char> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (std::size_t i = from; i < data.size() && out.size() < bytes; ++i) {
    const int v = base64Value(data[i]);
    if (v < 0) {
      if (data[i] == ' ' || data[i] == '\n' || data[i] == '\r' || data[i] == '\t') continue;
      break; // '=' padding, '<' of the closing tag, or garbage
    }
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
    }
  }
  return out;
}

// A count read from the file as text (it may exceed every integer type).
std::string countText(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

// Bytes per value of a VTK XML array type; 0 for a name VTK does not write.
int typeSize(const std::string& type) {
  if (type == "Int8" || type == "UInt8" || type == "Char" || type == "UChar") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64" || type == "IdType") return 8;
  if (type == "String") return 1;
  return 0;
}

double word(const unsigned char* p, int size, bool bigEndian) {
  std::uint64_t v = 0;
  for (int k = 0; k < size; ++k) {
    const int byte = bigEndian ? k : size - 1 - k;
    v = (v << 8) | p[byte];
  }
  return static_cast<double>(v);
}

} // namespace

void checkVtpSizes(const std::string& path, const std::string& data) {
  const std::vector<Tag> file = tags(data, "VTKFile");
  if (file.empty()) fail(path, "no <VTKFile> element");
  const std::string& root = file.front().text;
  const std::string headerType = attribute(root, "header_type");
  const int headerSize = headerType.empty() || headerType == "UInt32" ? 4 : headerType == "UInt64" ? 8 : 0;
  if (headerSize == 0) fail(path, "header_type=\"" + headerType + "\" (UInt32 or UInt64 expected)");
  const bool compressed = !attribute(root, "compressor").empty();
  const bool bigEndian = attribute(root, "byte_order") == "BigEndian";
  const double length = static_cast<double>(data.size());
  const double bound = kMaxRatio * length + kSlack;

  // Element counts: each point takes 3 values of at least 4 bytes, each cell at least one offset and one index.
  double piecePoints = 0; // of the first Piece: what its Points array must hold
  double pieceCells[4] = {0, 0, 0, 0}; // and its Verts, Lines, Strips, Polys arrays
  static const char* const kCellSections[4] = {"Verts", "Lines", "Strips", "Polys"};
  bool firstPiece = true;
  for (const Tag& piece : tags(data, "Piece")) {
    const double points = count(path, piece.text, "NumberOfPoints");
    if (firstPiece) {
      piecePoints = points;
      for (int k = 0; k < 4; ++k) pieceCells[k] = count(path, piece.text, (std::string("NumberOf") + kCellSections[k]).c_str());
      firstPiece = false;
    }
    double cells = 0;
    for (const char* name : {"NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"}) cells += count(path, piece.text, name);
    if (points * 12.0 > bound) fail(path, "a Piece declares " + attribute(piece.text, "NumberOfPoints") + " points, more than a file of " + std::to_string(data.size()) + " bytes can hold");
    if (cells * 8.0 > bound) fail(path, "a Piece declares more cells than a file of " + std::to_string(data.size()) + " bytes can hold");
  }

  // Where the appended data starts ('_' after <AppendedData>), and how it is encoded.
  std::size_t appended = std::string::npos;
  bool appendedBase64 = false;
  const std::vector<Tag> app = tags(data, "AppendedData");
  if (!app.empty()) {
    appendedBase64 = attribute(app.front().text, "encoding") == "base64";
    // VTK takes the first character after the tag's whitespace as the marker; anything else makes it
    // scan for data elsewhere and read block tables from the wrong place.
    const std::size_t first = data.find_first_not_of(" \t\r\n", app.front().end);
    if (first == std::string::npos || data[first] != '_')
      fail(path, "the <AppendedData> section does not start with its '_' marker");
    appended = first + 1;
  }

  for (const Tag& array : tags(data, "DataArray")) {
    const std::string format = attribute(array.text, "format");
    const std::string name = attribute(array.text, "Name");
    const std::string what = "array '" + name + "'";
    if (format != "ascii" && format != "binary" && format != "appended")
      fail(path, what + " has no format=\"ascii|binary|appended\"" + (format.empty() ? std::string() : " (format=\"" + format + "\")"));
    const int valueSize = typeSize(attribute(array.text, "type"));
    if (valueSize == 0) fail(path, what + " has an unknown type \"" + attribute(array.text, "type") + "\"");
    // The bytes VTK will read for it where the counts say (the points of the first Piece).
    // A cell section's offsets hold one value per cell, its connectivity at least one (the section is
    // the nearest opening tag before the array).
    double needed = name == "Points" ? piecePoints * 3.0 * valueSize : 0.0;
    if (name == "offsets" || name == "connectivity") {
      const std::size_t start = array.end - array.text.size();
      std::size_t nearest = 0;
      int section = -1;
      for (int k = 0; k < 4; ++k) {
        const std::size_t at = data.rfind(std::string("<") + kCellSections[k], start);
        if (at != std::string::npos && at >= nearest) nearest = at, section = k;
      }
      const std::size_t points = data.rfind("<Points", start);
      if (section >= 0 && (points == std::string::npos || points < nearest)) needed = pieceCells[section] * valueSize;
    }
    const double declared = count(path, array.text, "NumberOfTuples") * std::max(1.0, count(path, array.text, "NumberOfComponents"));
    if (declared > bound) fail(path, what + " declares " + attribute(array.text, "NumberOfTuples") + " tuples, more than the file can hold");
    std::size_t at = 0;
    bool base64 = false;
    double available = 0; // bytes of data from `at` to where this array's data must end
    if (format == "appended") {
      if (appended == std::string::npos) fail(path, what + " is appended but the file has no <AppendedData> section");
      const double offset = count(path, array.text, "offset");
      if (static_cast<double>(appended) + offset >= length) fail(path, what + " has offset " + attribute(array.text, "offset") + " beyond the end of the file");
      at = appended + static_cast<std::size_t>(offset);
      base64 = appendedBase64;
    } else if (format == "binary") {
      at = array.end;
      base64 = true;
    } else {
      continue; // ascii: VTK reads the values it finds
    }
    available = length - static_cast<double>(at);
    if (base64) available *= 0.75;
    // The header: [bytes] uncompressed; [blocks, block size, last block size, compressed sizes...] compressed.
    const std::size_t headBytes = static_cast<std::size_t>(headerSize) * (compressed ? 3 : 1);
    std::vector<unsigned char> head;
    if (base64) head = base64Prefix(data, at, headBytes);
    else if (at + headBytes <= data.size()) head.assign(data.begin() + static_cast<std::ptrdiff_t>(at), data.begin() + static_cast<std::ptrdiff_t>(at + headBytes));
    if (head.size() < headBytes) fail(path, what + ": its header runs past the end of the file");
    if (!compressed) {
      const double bytes = word(head.data(), headerSize, bigEndian);
      if (bytes > available) fail(path, what + " declares " + countText(bytes) + " bytes, past the end of the file");
      if (bytes < needed) fail(path, what + " holds " + countText(bytes) + " bytes where " + countText(needed) + " are needed");
      continue;
    }
    const double blocks = word(head.data(), headerSize, bigEndian);
    const double blockSize = word(head.data() + headerSize, headerSize, bigEndian);
    const double lastSize = word(head.data() + 2 * headerSize, headerSize, bigEndian);
    if (blocks * headerSize > available) fail(path, what + " declares " + countText(blocks) + " compressed blocks, more than the file holds");
    // VTK divides offsets by the block size and decompresses the last block into a
    // buffer of one block (a zero block size was a fuzzed SIGFPE in ReadCompressedData).
    if (blocks > 0 && (blockSize < 1 || lastSize > blockSize))
      fail(path, what + " declares blocks of " + countText(blockSize) + " bytes with a last block of " + countText(lastSize) +
                     " (the block size must be positive and the last block no larger)");
    const double uncompressed = blocks > 0 ? (blocks - 1) * blockSize + (lastSize > 0 ? lastSize : blockSize) : 0;
    if (blockSize > bound || lastSize > bound || uncompressed > bound)
      fail(path, what + " declares " + countText(uncompressed) + " uncompressed bytes, more than a file of " + std::to_string(data.size()) + " bytes can expand to");
    if (uncompressed < needed) fail(path, what + " holds " + countText(uncompressed) + " bytes where " + countText(needed) + " are needed");
    // The compressed block sizes, all within the data that follows the table.
    const std::size_t table = static_cast<std::size_t>(blocks) * static_cast<std::size_t>(headerSize);
    std::vector<unsigned char> full;
    if (base64) full = base64Prefix(data, at, headBytes + table);
    else if (at + headBytes + table <= data.size()) full.assign(data.begin() + static_cast<std::ptrdiff_t>(at), data.begin() + static_cast<std::ptrdiff_t>(at + headBytes + table));
    if (full.size() < headBytes + table) fail(path, what + ": its block table runs past the end of the file");
    double compressedBytes = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(blocks); ++k) compressedBytes += word(full.data() + headBytes + k * static_cast<std::size_t>(headerSize), headerSize, bigEndian);
    if (compressedBytes > available - static_cast<double>(headBytes + table))
      fail(path, what + " declares " + countText(compressedBytes) + " compressed bytes, past the end of the file");
  }
}

} // namespace sb
