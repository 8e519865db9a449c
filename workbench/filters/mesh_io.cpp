#include "workbench/filters/mesh_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <filesystem>
#include <unordered_map>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkGLTFWriter.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "workbench/filters/data_io.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb {

namespace fs = std::filesystem;

namespace {

// A count computed from a file's header, as text (it may exceed every integer
// type: casting it was UB, found by fuzzing mesh_ply).
std::string countText(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

[[noreturn]] void formatError(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::FileFormat, path + ": " + what);
}

// ---------------------------------------------------------------- text scanning
// A cursor over a whole file held in memory; lines are parsed in place.
struct Lines {
  const char* p;
  const char* end;
  int lineNo = 0;
  explicit Lines(const std::string& s) : p(s.data()), end(s.data() + s.size()) {}
  // Next line (without the newline); false at end of file.
  bool next(const char*& b, const char*& e) {
    if (p >= end) return false;
    b = p;
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    e = nl ? static_cast<const char*>(nl) : end;
    p = nl ? e + 1 : end;
    if (e > b && e[-1] == '\r') --e;
    ++lineNo;
    return true;
  }
};

inline const char* skipSpace(const char* b, const char* e) {
  while (b < e && (*b == ' ' || *b == '\t')) ++b;
  return b;
}

// Parses a double at b (strtod needs a terminated buffer: copy the token).
bool parseDouble(const char*& b, const char* e, double& out) {
  b = skipSpace(b, e);
  char buf[64];
  std::size_t n = 0;
  while (b + n < e && n < sizeof(buf) - 1 && b[n] != ' ' && b[n] != '\t') {
    buf[n] = b[n];
    ++n;
  }
  if (n == 0) return false;
  buf[n] = 0;
  char* stop = nullptr;
  out = std::strtod(buf, &stop);
  if (stop != buf + n) return false;
  b += n;
  return true;
}

bool parseLong(const char*& b, const char* e, long long& out) {
  b = skipSpace(b, e);
  const char* s = b;
  bool neg = false;
  if (b < e && (*b == '-' || *b == '+')) neg = *b++ == '-';
  if (b >= e || *b < '0' || *b > '9') {
    b = s;
    return false;
  }
  long long v = 0;
  while (b < e && *b >= '0' && *b <= '9') {
    if (v > (1LL << 40)) return false; // absurd index or count
    v = v * 10 + (*b++ - '0');
  }
  out = neg ? -v : v;
  return true;
}

bool looksBinary(const std::string& data) {
  const std::size_t n = std::min<std::size_t>(data.size(), 4096);
  return std::memchr(data.data(), '\0', n) != nullptr;
}

// -------------------------------------------------------------------- OBJ
PolygonSoup parseObj(const std::string& path, const std::string& data) {
  if (looksBinary(data)) formatError(path, "contains binary data; not an OBJ text file");
  PolygonSoup soup;
  Lines lines(data);
  const char *b, *e;
  std::vector<long long> raw;
  while (lines.next(b, e)) {
    b = skipSpace(b, e);
    if (b + 1 >= e) continue;
    if (b[0] == 'v' && (b[1] == ' ' || b[1] == '\t')) {
      b += 2;
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k)
        if (!parseDouble(b, e, v[k]))
          formatError(path, "line " + std::to_string(lines.lineNo) + ": vertex needs three numbers");
      if (!v.allFinite()) formatError(path, "line " + std::to_string(lines.lineNo) + ": vertex has a NaN or infinite coordinate");
      soup.points.push_back(v);
    } else if (b[0] == 'f' && (b[1] == ' ' || b[1] == '\t')) {
      b += 2;
      std::vector<int> poly;
      const long long nv = static_cast<long long>(soup.points.size());
      while (true) {
        b = skipSpace(b, e);
        if (b >= e) break;
        long long idx = 0;
        if (!parseLong(b, e, idx) || idx == 0)
          formatError(path, "line " + std::to_string(lines.lineNo) + ": bad face index");
        while (b < e && *b != ' ' && *b != '\t') ++b; // skip /vt/vn
        const long long zeroBased = idx > 0 ? idx - 1 : nv + idx; // negative = relative to the end
        if (zeroBased < 0 || zeroBased >= (1LL << 31))
          formatError(path, "line " + std::to_string(lines.lineNo) + ": face index " + std::to_string(idx) + " out of range");
        poly.push_back(static_cast<int>(zeroBased));
      }
      if (poly.size() < 3) formatError(path, "line " + std::to_string(lines.lineNo) + ": face has fewer than 3 corners");
      soup.polygons.push_back(std::move(poly));
    }
    // vt, vn, g, o, s, l, usemtl, mtllib, comments: not part of the geometry.
  }
  return soup;
}

// -------------------------------------------------------------------- OFF
PolygonSoup parseOff(const std::string& path, const std::string& data) {
  if (looksBinary(data)) formatError(path, "contains binary data; binary OFF is not supported");
  Lines lines(data);
  const char *b, *e;
  auto nextContent = [&](const char*& lb, const char*& le) {
    while (lines.next(lb, le)) {
      lb = skipSpace(lb, le);
      const char* hash = static_cast<const char*>(std::memchr(lb, '#', static_cast<std::size_t>(le - lb)));
      if (hash) le = hash;
      if (skipSpace(lb, le) < le) return true;
    }
    return false;
  };
  if (!nextContent(b, e)) formatError(path, "empty file");
  // Header keyword: [ST][C][N][4][n]OFF, possibly followed by the counts.
  std::string word;
  while (b < e && *b != ' ' && *b != '\t') word += *b++;
  if (word.size() < 3 || word.compare(word.size() - 3, 3, "OFF") != 0) formatError(path, "does not start with OFF");
  if (word.find('4') != std::string::npos || word.find('n') != std::string::npos)
    formatError(path, "only 3D OFF files are supported (header '" + word + "')");
  const bool hasTexture = word.find("ST") != std::string::npos;
  (void)hasTexture;
  if (skipSpace(b, e) >= e && !nextContent(b, e)) formatError(path, "missing vertex/face counts");
  long long nv = 0, nf = 0, ne = 0;
  if (!parseLong(b, e, nv) || !parseLong(b, e, nf)) formatError(path, "bad vertex/face counts");
  parseLong(b, e, ne);
  if (nv < 0 || nf < 0) formatError(path, "negative vertex or face count");
  // Each vertex line needs at least "0 0 0\n" (6 bytes), each face "3 0 0 0\n" (8).
  const double need = 6.0 * static_cast<double>(nv) + 8.0 * static_cast<double>(nf);
  if (need > static_cast<double>(data.size()))
    formatError(path, "header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                          " faces, more than a file of " + std::to_string(data.size()) + " bytes can hold (truncated?)");
  PolygonSoup soup;
  soup.points.reserve(static_cast<std::size_t>(nv));
  soup.polygons.reserve(static_cast<std::size_t>(nf));
  for (long long v = 0; v < nv; ++v) {
    if (!nextContent(b, e)) formatError(path, "truncated: " + std::to_string(v) + " of " + std::to_string(nv) + " vertices");
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
      if (!parseDouble(b, e, p[k])) formatError(path, "line " + std::to_string(lines.lineNo) + ": vertex needs three numbers");
    if (!p.allFinite()) formatError(path, "line " + std::to_string(lines.lineNo) + ": vertex has a NaN or infinite coordinate");
    soup.points.push_back(p);
  }
  for (long long f = 0; f < nf; ++f) {
    if (!nextContent(b, e)) formatError(path, "truncated: " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    long long n = 0;
    if (!parseLong(b, e, n) || n < 3 || n > 1000000)
      formatError(path, "line " + std::to_string(lines.lineNo) + ": face corner count must be >= 3");
    std::vector<int> poly(static_cast<std::size_t>(n));
    for (long long k = 0; k < n; ++k) {
      long long idx = 0;
      if (!parseLong(b, e, idx)) formatError(path, "line " + std::to_string(lines.lineNo) + ": face has too few indices");
      if (idx < 0 || idx >= nv)
        formatError(path, "line " + std::to_string(lines.lineNo) + ": vertex index " + std::to_string(idx) +
                              " out of range (" + std::to_string(nv) + " vertices)");
      poly[static_cast<std::size_t>(k)] = static_cast<int>(idx);
    }
    soup.polygons.push_back(std::move(poly));
  }
  return soup;
}

// -------------------------------------------------------------------- STL
PolygonSoup parseStl(const std::string& path, const std::string& data) {
  // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle. The size
  // identifies it exactly (ascii files may also begin with "solid").
  PolygonSoup soup;
  std::unordered_map<std::string, int> index; // exact position bytes -> vertex
  auto addVertex = [&](const Eigen::Vector3d& p) {
    const std::string key(reinterpret_cast<const char*>(p.data()), sizeof(double) * 3);
    auto [it, fresh] = index.emplace(key, static_cast<int>(soup.points.size()));
    if (fresh) soup.points.push_back(p);
    return it->second;
  };
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (84ull + 50ull * n == data.size()) {
      soup.polygons.reserve(n);
      for (std::uint32_t t = 0; t < n; ++t) {
        const char* rec = data.data() + 84 + 50ull * t + 12; // skip the normal
        std::vector<int> tri(3);
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, rec + 12 * k, 12);
          const Eigen::Vector3d p(xyz[0], xyz[1], xyz[2]);
          if (!p.allFinite()) formatError(path, "triangle " + std::to_string(t) + " has a NaN or infinite coordinate");
          tri[k] = addVertex(p);
        }
        soup.polygons.push_back(std::move(tri));
      }
      return soup;
    }
  }
  if (data.compare(0, 5, "solid") != 0 || looksBinary(data))
    formatError(path, "neither ascii STL (\"solid ...\") nor binary STL of consistent size (truncated?)");
  Lines lines(data);
  const char *b, *e;
  std::vector<int> tri;
  while (lines.next(b, e)) {
    b = skipSpace(b, e);
    if (e - b >= 6 && std::strncmp(b, "vertex", 6) == 0) {
      b += 6;
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k)
        if (!parseDouble(b, e, p[k])) formatError(path, "line " + std::to_string(lines.lineNo) + ": vertex needs three numbers");
      if (!p.allFinite()) formatError(path, "line " + std::to_string(lines.lineNo) + ": vertex has a NaN or infinite coordinate");
      tri.push_back(addVertex(p));
    } else if (e - b >= 7 && std::strncmp(b, "endloop", 7) == 0) {
      if (tri.size() < 3) formatError(path, "line " + std::to_string(lines.lineNo) + ": facet with fewer than 3 vertices");
      soup.polygons.push_back(tri);
      tri.clear();
    }
  }
  return soup;
}

// -------------------------------------------------------------------- PLY
struct PlyProperty {
  std::string name;
  int type = 0;          // byte size of the scalar (1, 2, 4, 8); negative = not set
  bool isFloat = false;
  bool isSigned = false;
  bool isList = false;
  int countType = 0;     // list count scalar size
  bool countSigned = false;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
};

bool plyType(const std::string& t, int& size, bool& isFloat, bool& isSigned) {
  static const std::unordered_map<std::string, std::array<int, 3>> types = {
      {"char", {1, 0, 1}},   {"int8", {1, 0, 1}},   {"uchar", {1, 0, 0}},  {"uint8", {1, 0, 0}},
      {"short", {2, 0, 1}},  {"int16", {2, 0, 1}},  {"ushort", {2, 0, 0}}, {"uint16", {2, 0, 0}},
      {"int", {4, 0, 1}},    {"int32", {4, 0, 1}},  {"uint", {4, 0, 0}},   {"uint32", {4, 0, 0}},
      {"float", {4, 1, 1}},  {"float32", {4, 1, 1}}, {"double", {8, 1, 1}}, {"float64", {8, 1, 1}}};
  auto it = types.find(t);
  if (it == types.end()) return false;
  size = it->second[0];
  isFloat = it->second[1];
  isSigned = it->second[2];
  return true;
}

// Binary scalar reader with bounds checks and optional byte swapping.
struct BinCursor {
  const unsigned char* p;
  const unsigned char* end;
  bool swap;
  const std::string& path;
  double read(int size, bool isFloat, bool isSigned) {
    if (end - p < size) formatError(path, "binary data ends early (truncated?)");
    unsigned char buf[8];
    std::memcpy(buf, p, static_cast<std::size_t>(size));
    p += size;
    if (swap) std::reverse(buf, buf + size);
    switch (size) {
    case 1: return isSigned ? static_cast<double>(static_cast<std::int8_t>(buf[0])) : buf[0];
    case 2: {
      std::uint16_t v;
      std::memcpy(&v, buf, 2);
      return isSigned ? static_cast<double>(static_cast<std::int16_t>(v)) : v;
    }
    case 4: {
      if (isFloat) {
        float f;
        std::memcpy(&f, buf, 4);
        return f;
      }
      std::uint32_t v;
      std::memcpy(&v, buf, 4);
      return isSigned ? static_cast<double>(static_cast<std::int32_t>(v)) : v;
    }
    default: {
      double d;
      std::memcpy(&d, buf, 8);
      return d;
    }
    }
  }
};

PolygonSoup parsePly(const std::string& path, const std::string& data) {
  if (data.compare(0, 3, "ply") != 0) formatError(path, "does not start with 'ply'");
  Lines lines(data);
  const char *b, *e;
  lines.next(b, e);
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (lines.next(b, e)) {
    const std::string line(b, e);
    std::istringstream in(line);
    std::string kw;
    in >> kw;
    if (kw == "format") {
      in >> format;
    } else if (kw == "element") {
      PlyElement el;
      if (!(in >> el.name >> el.count) || el.count < 0) formatError(path, "bad element line '" + line + "'");
      elements.push_back(el);
    } else if (kw == "property") {
      if (elements.empty()) formatError(path, "property before any element");
      PlyProperty pr;
      std::string t;
      in >> t;
      if (t == "list") {
        std::string ct, it;
        in >> ct >> it >> pr.name;
        bool cf = false;
        if (!plyType(ct, pr.countType, cf, pr.countSigned) || cf || !plyType(it, pr.type, pr.isFloat, pr.isSigned))
          formatError(path, "bad list property '" + line + "'");
        pr.isList = true;
      } else {
        in >> pr.name;
        if (!plyType(t, pr.type, pr.isFloat, pr.isSigned)) formatError(path, "unknown property type in '" + line + "'");
      }
      elements.back().props.push_back(pr);
    } else if (kw == "end_header") {
      ended = true;
      break;
    }
  }
  if (!ended) formatError(path, "header has no end_header");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    formatError(path, "unknown format '" + format + "'");
  const std::size_t bodyOffset = static_cast<std::size_t>(lines.p - data.data());
  const std::size_t bodyBytes = data.size() - bodyOffset;
  // Every element row takes at least one byte (binary) or two characters (ascii):
  // reject counts no file of this size can hold before allocating anything.
  double minBytes = 0;
  for (const auto& el : elements) {
    double row = 0;
    for (const auto& pr : el.props) row += pr.isList ? pr.countType : pr.type;
    minBytes += static_cast<double>(el.count) * (format == "ascii" ? 2.0 : std::max(row, 1.0));
  }
  if (minBytes > static_cast<double>(bodyBytes))
    formatError(path, "header counts need at least " + countText(minBytes) +
                          " bytes of data but the file has " + std::to_string(bodyBytes) + " (truncated?)");

  PolygonSoup soup;
  long long declaredVertices = 0;
  const bool ascii = format == "ascii";
  const bool bigEndianHost = false; // x86-64 / aarch64 Debian
  BinCursor cur{reinterpret_cast<const unsigned char*>(data.data()) + bodyOffset,
                reinterpret_cast<const unsigned char*>(data.data()) + data.size(),
                (format == "binary_big_endian") != bigEndianHost, path};
  Lines asciiLines(data);
  asciiLines.p = data.data() + bodyOffset;
  for (const auto& el : elements) {
    const bool isVertex = el.name == "vertex";
    const bool isFace = el.name == "face";
    int ix = -1, iy = -1, iz = -1, ilist = -1;
    for (int k = 0; k < static_cast<int>(el.props.size()); ++k) {
      const auto& n = el.props[k].name;
      if (n == "x") ix = k;
      if (n == "y") iy = k;
      if (n == "z") iz = k;
      if (el.props[k].isList && (n == "vertex_indices" || n == "vertex_index")) ilist = k;
    }
    if (isVertex) {
      if (ix < 0 || iy < 0 || iz < 0) formatError(path, "vertex element lacks x, y or z");
      declaredVertices = el.count;
      soup.points.reserve(static_cast<std::size_t>(el.count));
    }
    if (isFace) {
      if (ilist < 0) formatError(path, "face element lacks a vertex_indices list");
      soup.polygons.reserve(static_cast<std::size_t>(el.count));
    }
    for (long long r = 0; r < el.count; ++r) {
      const char *lb = nullptr, *le = nullptr;
      if (ascii) {
        do {
          if (!asciiLines.next(lb, le)) formatError(path, "ends after " + std::to_string(r) + " of " +
                                                             std::to_string(el.count) + " " + el.name + " rows");
          lb = skipSpace(lb, le);
        } while (lb >= le);
      }
      Eigen::Vector3d p(0, 0, 0);
      std::vector<int> poly;
      for (int k = 0; k < static_cast<int>(el.props.size()); ++k) {
        const auto& pr = el.props[k];
        auto scalar = [&](int size, bool isFloat, bool isSigned) {
          if (!ascii) return cur.read(size, isFloat, isSigned);
          double v = 0;
          if (!parseDouble(lb, le, v)) formatError(path, "line " + std::to_string(asciiLines.lineNo) + ": expected a number");
          return v;
        };
        if (pr.isList) {
          const double n = scalar(pr.countType, false, pr.countSigned);
          if (!(n >= 0) || n > 1e6 || n != std::floor(n)) formatError(path, el.name + " row " + std::to_string(r) + ": bad list length");
          for (int i = 0; i < static_cast<int>(n); ++i) {
            const double v = scalar(pr.type, pr.isFloat, pr.isSigned);
            if (k == ilist) {
              if (!(v >= 0) || v >= static_cast<double>(declaredVertices) || v != std::floor(v))
                formatError(path, "face " + std::to_string(r) + " uses vertex " + std::to_string(v) + " of " +
                                      std::to_string(declaredVertices));
              poly.push_back(static_cast<int>(v));
            }
          }
        } else {
          const double v = scalar(pr.type, pr.isFloat, pr.isSigned);
          if (k == ix) p.x() = v;
          if (k == iy) p.y() = v;
          if (k == iz) p.z() = v;
        }
      }
      if (isVertex) {
        if (!p.allFinite()) formatError(path, "vertex " + std::to_string(r) + " has a NaN or infinite coordinate");
        soup.points.push_back(p);
      }
      if (isFace) {
        if (poly.size() < 3) formatError(path, "face " + std::to_string(r) + " has fewer than 3 corners");
        soup.polygons.push_back(std::move(poly));
      }
    }
  }
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
    for (int i : soup.polygons[f])
      if (i >= static_cast<int>(soup.points.size()))
        formatError(path, "face " + std::to_string(f) + " uses vertex " + std::to_string(i) + " of " +
                              std::to_string(soup.points.size()));
  return soup;
}

// -------------------------------------------------------------------- VTP
PolygonSoup parseVtp(const std::string& path, const std::string& data) {
  return polygonSoupFromPolyData(parseVtpPolyData(path, data));
}

template <class Writer> void writeWithVtk(Writer* writer, const std::string& path) {
  // VTK writers write in place; write next to the target and rename, so that
  // a failed write never replaces a good file.
  const fs::path target(path);
  // Keep the extension last: vtkPLYWriter appends ".ply" to names that do not end with it.
  const std::string tmp =
      (target.parent_path() / ("." + target.stem().string() + ".tmp" + target.extension().string())).string();
  writer->SetFileName(tmp.c_str());
  std::string errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    if (call) *static_cast<std::string*>(client) += static_cast<const char*>(call);
  });
  writer->AddObserver(vtkCommand::ErrorEvent, onError);
  const int ok = writer->Write();
  std::error_code ec;
  if (!ok || !errors.empty() || !fs::exists(tmp, ec)) {
    fs::remove(tmp, ec);
    throw Error(ErrorCode::IoError, "cannot write " + path + (errors.empty() ? std::string() : ": " + errors));
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(ErrorCode::IoError, "cannot write " + path + ": " + ec.message());
  }
}

std::string formatObj(const TriMesh& m) {
  std::string out;
  out.reserve(static_cast<std::size_t>(m.vertexCount()) * 40 + static_cast<std::size_t>(m.faceCount()) * 24);
  out += "# written by SketchBench\n";
  char buf[128];
  for (int v = 0; v < m.vertexCount(); ++v) {
    const int n = std::snprintf(buf, sizeof(buf), "v %.9g %.9g %.9g\n", m.V(v, 0), m.V(v, 1), m.V(v, 2));
    out.append(buf, static_cast<std::size_t>(n));
  }
  for (int f = 0; f < m.faceCount(); ++f) {
    const int n = std::snprintf(buf, sizeof(buf), "f %d %d %d\n", m.F(f, 0) + 1, m.F(f, 1) + 1, m.F(f, 2) + 1);
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

std::string formatOff(const TriMesh& m) {
  std::string out = "OFF\n" + std::to_string(m.vertexCount()) + " " + std::to_string(m.faceCount()) + " 0\n";
  char buf[128];
  for (int v = 0; v < m.vertexCount(); ++v) {
    const int n = std::snprintf(buf, sizeof(buf), "%.9g %.9g %.9g\n", m.V(v, 0), m.V(v, 1), m.V(v, 2));
    out.append(buf, static_cast<std::size_t>(n));
  }
  for (int f = 0; f < m.faceCount(); ++f) {
    const int n = std::snprintf(buf, sizeof(buf), "3 %d %d %d\n", m.F(f, 0), m.F(f, 1), m.F(f, 2));
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

} // namespace

std::vector<std::string> readableMeshExtensions() { return {"obj", "ply", "stl", "off", "vtp"}; }
std::vector<std::string> writableMeshExtensions() { return {"obj", "ply", "stl", "off", "vtp", "gltf"}; }

PolygonSoup readPolygonSoup(const std::string& path, MeshReadInfo* info) {
  const std::string ext = fileExtension(path);
  const auto readable = readableMeshExtensions();
  if (std::find(readable.begin(), readable.end(), ext) == readable.end())
    throw Error(ErrorCode::FileFormat, path + ": unsupported mesh format '." + ext + "' (readable: obj, ply, stl, off, vtp)");
  const std::string data = readFile(path);
  if (data.empty()) formatError(path, "empty file");
  PolygonSoup soup;
  if (ext == "obj") soup = parseObj(path, data);
  else if (ext == "off") soup = parseOff(path, data);
  else if (ext == "stl") soup = parseStl(path, data);
  else if (ext == "ply") soup = parsePly(path, data);
  else soup = parseVtp(path, data);
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
    for (int i : soup.polygons[f])
      if (i < 0 || i >= static_cast<int>(soup.points.size()))
        formatError(path, "face " + std::to_string(f) + " uses vertex " + std::to_string(i) + " but the file has " +
                              std::to_string(soup.points.size()) + " vertices");
  if (soup.polygons.empty()) formatError(path, "contains no faces");
  if (info) {
    info->format = ext;
    info->bytes = data.size();
  }
  return soup;
}

TriMesh readMesh(const std::string& path, MeshReadInfo* info) {
  const PolygonSoup soup = readPolygonSoup(path, info);
  int split = 0;
  try {
    TriMesh m = triangulate(soup, &split);
    if (info) info->polygonsTriangulated = split;
    return m;
  } catch (const Error& e) {
    formatError(path, e.what());
  }
}

void writeMesh(const TriMesh& mesh, const std::string& path) {
  const std::string ext = fileExtension(path);
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "cannot write " + path + ": the mesh is empty");
  const auto& F = mesh.F;
  if ((F.array() < 0).any() || (F.array() >= mesh.vertexCount()).any())
    throw Error(ErrorCode::InvalidMesh, "cannot write " + path + ": face indices out of range");
  if (ext == "obj") return atomicWriteFile(path, formatObj(mesh));
  if (ext == "off") return atomicWriteFile(path, formatOff(mesh));
  vtkSmartPointer<vtkPolyData> pd = toPolyData(mesh);
  if (ext == "ply") {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(pd);
    w->SetFileTypeToBinary();
    return writeWithVtk(w.Get(), path);
  }
  if (ext == "stl") {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(pd);
    w->SetFileTypeToBinary();
    return writeWithVtk(w.Get(), path);
  }
  if (ext == "vtp") {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    return writeWithVtk(w.Get(), path);
  }
  if (ext == "gltf") {
    // vtkGLTFWriter expects a scene: a multiblock of multiblocks of poly data (one per actor).
    vtkNew<vtkMultiBlockDataSet> node;
    node->SetNumberOfBlocks(1);
    node->SetBlock(0, pd);
    vtkNew<vtkMultiBlockDataSet> mb;
    mb->SetNumberOfBlocks(1);
    mb->SetBlock(0, node);
    vtkNew<vtkGLTFWriter> w;
    w->SetInputData(mb);
    w->InlineDataOn();
    w->SaveNormalOn();
    return writeWithVtk(w.Get(), path);
  }
  throw Error(ErrorCode::FileFormat, "cannot write '." + ext + "' (writable: obj, ply, stl, off, vtp, gltf)");
}

} // namespace sb
