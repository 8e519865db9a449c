// Mesh I/O: round trips on hand-made meshes and on the CGAL demo meshes, and
// malformed files that must give an sb::Error naming the file and problem.
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "datasets/dataset_paths.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/vtp_check.h"
#include "tests/test_util.h"

using namespace sb;

namespace {

void expectSameMesh(const TriMesh& a, const TriMesh& b, double tol) {
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_EQ(a.faceCount(), b.faceCount());
  EXPECT_LE((a.V - b.V).cwiseAbs().maxCoeff(), tol);
  EXPECT_EQ(a.F, b.F);
}

// Expects readMesh(path) to fail with a message containing the file name and `needle`.
void expectReadError(const std::string& path, const std::string& needle) {
  try {
    readMesh(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(std::filesystem::path(path).filename().string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  }
}

} // namespace

class MeshRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshRoundTrip, CubeSurvivesWriteAndRead) {
  test::TempDir dir;
  const TriMesh cube = test::unitCube();
  const std::string path = dir.file("cube." + GetParam());
  writeMesh(cube, path);
  const TriMesh back = readMesh(path);
  if (GetParam() == "stl") {
    // STL stores triangle soups: the reader merges exact duplicates back.
    EXPECT_EQ(back.vertexCount(), 8);
    EXPECT_EQ(back.faceCount(), 12);
    EXPECT_NEAR(surfaceArea(back), 6.0, 1e-6);
  } else {
    expectSameMesh(cube, back, 1e-7);
  }
}
INSTANTIATE_TEST_SUITE_P(Formats, MeshRoundTrip, ::testing::Values("obj", "off", "ply", "stl", "vtp"));

TEST(MeshIo, GltfIsWrittenAsJson) {
  test::TempDir dir;
  writeMesh(test::unitCube(), dir.file("cube.gltf"));
  const std::string text = readFile(dir.file("cube.gltf"));
  EXPECT_NE(text.find("\"asset\""), std::string::npos);
  EXPECT_NE(text.find("\"meshes\""), std::string::npos);
}

TEST(MeshIo, ObjQuadsNegativeIndicesAndSlashesAreRead) {
  test::TempDir dir;
  const std::string path = dir.write("q.obj",
                                     "# quad with texture/normal indices\n"
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                                     "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
                                     "v 2 0 0\nf -4 -1 -3\n");
  MeshReadInfo info;
  const TriMesh m = readMesh(path, &info);
  EXPECT_EQ(m.vertexCount(), 5);
  EXPECT_EQ(m.faceCount(), 3);
  EXPECT_EQ(info.polygonsTriangulated, 1);
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(1, 4, 2));
}

TEST(MeshIo, OffWithCommentsColoursAndPolygons) {
  test::TempDir dir;
  const std::string path = dir.write("c.off",
                                     "OFF # header comment\n# a comment line\n4 1 0\n"
                                     "0 0 0\n1 0 0 \n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n");
  const TriMesh m = readMesh(path);
  EXPECT_EQ(m.faceCount(), 2);
  EXPECT_NEAR(surfaceArea(m), 1.0, 1e-12);
}

TEST(MeshIo, AsciiPlyAndAsciiStl) {
  test::TempDir dir;
  const std::string ply = dir.write("a.ply",
                                    "ply\nformat ascii 1.0\ncomment x\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n"
                                    "0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2\n");
  EXPECT_EQ(readMesh(ply).faceCount(), 1);
  const std::string stl = dir.write("a.stl",
                                    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                    "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  const TriMesh m = readMesh(stl);
  EXPECT_EQ(m.vertexCount(), 3);
  EXPECT_EQ(m.faceCount(), 1);
}

TEST(MeshIo, MalformedFilesGiveNamedErrors) {
  test::TempDir dir;
  expectReadError(dir.write("empty.obj", ""), "empty file");
  expectReadError(dir.write("nofaces.obj", "v 0 0 0\n"), "no faces");
  expectReadError(dir.write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "uses vertex 3");
  expectReadError(dir.write("nan.obj", "v 0 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "NaN");
  expectReadError(dir.write("short.obj", "v 0 0\nf 1 2 3\n"), "three numbers");
  expectReadError(dir.write("bin.obj", std::string("v 0 0 0\n\0\0\x01garbage", 18)), "binary");
  expectReadError(dir.write("head.off", "PFF\n"), "does not start with OFF");
  expectReadError(dir.write("huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n"), "more than a file");
  expectReadError(dir.write("trunc.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n"),
                  "face corner count");
  expectReadError(dir.write("idx.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"), "out of range");
  expectReadError(dir.write("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\n"
                                        "property float x\nproperty float y\nproperty float z\nend_header\n"),
                  "truncated");
  expectReadError(dir.write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"), "end_header");
  expectReadError(dir.write("bad.stl", "not an stl at all, and not the right size either........"), "neither ascii");
  expectReadError(dir.write("bad.vtp", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><broken"), "VTK XML");
  expectReadError(dir.write("x.xyz", "1 2 3"), "unsupported mesh format");
  try {
    readMesh(dir.file("missing.obj"));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileNotFound);
  }
}

// VTK's XML reader allocates what a VTP declares before reading it (a fuzzed
// file made it ask for 6.5 GB); checkVtpSizes refuses impossible sizes first.
TEST(MeshIo, VtpSizesAreCheckedBeforeVtkReadsThem) {
  test::TempDir dir;
  const std::string good = dir.file("cube.vtp");
  writeMesh(test::unitCube(), good); // VTK's default: zlib-compressed appended raw arrays
  const std::string text = readFile(good);
  ASSERT_NE(text.find("compressor="), std::string::npos);
  ASSERT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NO_THROW(checkVtpSizes(good, text));
  // A Piece with 10^11 points in a file of a few KB.
  std::string huge = text;
  const std::size_t at = huge.find("NumberOfPoints=\"");
  ASSERT_NE(at, std::string::npos);
  huge.replace(at, std::strlen("NumberOfPoints=\"8"), "NumberOfPoints=\"100000000000");
  expectReadError(dir.write("huge.vtp", huge), "points, more than a file");
  // The block table of the first appended array overwritten: 0xffffffff blocks.
  std::string blocks = text;
  const std::size_t data = blocks.find('_', blocks.find("<AppendedData")) + 1;
  for (int k = 0; k < 4; ++k) blocks[data + static_cast<std::size_t>(k)] = '\xff';
  expectReadError(dir.write("blocks.vtp", blocks), "compressed blocks");
  // A block size beyond any expansion of the file (the second header word).
  const std::size_t word = text.find("header_type=\"UInt64\"") != std::string::npos ? 8 : 4;
  std::string size = text;
  for (std::size_t k = word; k < 2 * word; ++k) size[data + k] = '\x7f';
  expectReadError(dir.write("size.vtp", size), "uncompressed bytes");
  // No blocks where the Points array needs 8 points (VTK 9.1 then reads through a null block table: SEGV).
  std::string empty = text;
  for (std::size_t k = 0; k < word; ++k) empty[data + k] = '\0';
  expectReadError(dir.write("empty.vtp", empty), "are needed");
  // A mangled format attribute (VTK still reads the array as appended).
  std::string format = text;
  const std::size_t f = format.find("format=\"appended\"");
  format.replace(f, std::strlen("format=\"appended\""), "formt=\"aappended\"");
  expectReadError(dir.write("format.vtp", format), "has no format");
  // Something before the appended data's '_' marker (VTK then reads the block tables from elsewhere: 7.5 GB asked).
  std::string marker = text;
  marker.insert(data - 1, "<x/>");
  expectReadError(dir.write("marker.vtp", marker), "'_' marker");
  // An offset past the end, and an appended array without an appended section.
  std::string offset = text;
  const std::size_t o = offset.find("offset=\"0\"");
  ASSERT_NE(o, std::string::npos);
  offset.replace(o, std::strlen("offset=\"0\""), "offset=\"99999999\"");
  expectReadError(dir.write("offset.vtp", offset), "beyond the end");
  std::string noSection = text.substr(0, text.find("<AppendedData")) + "</VTKFile>\n";
  expectReadError(dir.write("nosection.vtp", noSection), "no <AppendedData>");
  // A block size of zero (VTK divides by it: SIGFPE in ReadCompressedData).
  std::string zeroBlock = text;
  for (std::size_t k = word; k < 2 * word; ++k) zeroBlock[data + k] = '\0';
  expectReadError(dir.write("zeroblock.vtp", zeroBlock), "block size must be positive");
  // The polygons' offsets array emptied (no blocks) while the Piece has 12 polygons:
  // VTK 9.1 then reads through a null block table (SEGV in ReadCellArray).
  std::string cells = text;
  const std::size_t polys = cells.find("<Polys>");
  const std::size_t offsets = cells.find("Name=\"offsets\"", polys);
  ASSERT_NE(offsets, std::string::npos);
  const std::size_t attr = cells.find("offset=\"", offsets) + std::strlen("offset=\"");
  const std::size_t cellData = data + std::stoul(cells.substr(attr, cells.find('"', attr) - attr));
  for (std::size_t k = 0; k < word; ++k) cells[cellData + k] = '\0';
  expectReadError(dir.write("cells.vtp", cells), "are needed");
  // A count that is not a number.
  std::string negative = text;
  negative.replace(at, std::strlen("NumberOfPoints=\"8"), "NumberOfPoints=\"-8");
  expectReadError(dir.write("negative.vtp", negative), "is not a count");
}

TEST(MeshIo, TruncatedBinaryPlyIsCaught) {
  test::TempDir dir;
  writeMesh(test::unitCube(), dir.file("c.ply"));
  std::string bytes = readFile(dir.file("c.ply"));
  const std::string cut = dir.write("cut.ply", bytes.substr(0, bytes.size() - 20));
  EXPECT_THROW(readMesh(cut), Error);
}

TEST(MeshIo, WritingAnEmptyMeshFailsWithoutCreatingTheFile) {
  test::TempDir dir;
  EXPECT_THROW(writeMesh(TriMesh{}, dir.file("e.obj")), Error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("e.obj")));
  EXPECT_THROW(writeMesh(test::unitCube(), dir.file("e.xyz")), Error);
}

TEST(MeshIo, CgalDemoMeshesRoundTrip) {
  const std::string man = cgalDataDir() + "/man.off";
  if (!std::filesystem::exists(man)) GTEST_SKIP() << "CGAL demo meshes absent: run ./run setup";
  const TriMesh m = readMesh(man);
  EXPECT_EQ(m.vertexCount(), 17495);
  EXPECT_EQ(m.faceCount(), 34986);
  test::TempDir dir;
  for (const char* ext : {"obj", "ply", "vtp"}) {
    const std::string p = dir.file(std::string("man.") + ext);
    writeMesh(m, p);
    expectSameMesh(m, readMesh(p), 1e-6 * boundingBox(m).diagonal());
  }
  for (const auto& path : cgalDemoMeshes()) EXPECT_GT(readMesh(path).faceCount(), 0) << path;
}
