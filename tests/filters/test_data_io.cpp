// Pipeline data in files (workbench/filters/data_io.h) and the error class a
// failing filter keeps through a pipeline (pipeline_util.h: failRequest,
// updateOrThrow).
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "tests/test_util.h"
#include "workbench/filters/data_io.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbBoxInference.h"
#include "workbench/filters/vtkSbMeshClean.h"
#include "workbench/filters/vtkSbReliefMesh.h"
#include "workbench/filters/vtk_conversions.h"

using namespace sb;
using sb::test::expectError;

namespace {
// Two polylines (3 and 2 points) with a point array, a cell array and a field array.
vtkSmartPointer<vtkPolyData> twoLines() {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 5; ++i) pts->InsertNextPoint(i, i * i, -i);
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> lines;
  const vtkIdType a[3] = {0, 1, 2}, b[2] = {3, 4};
  lines->InsertNextCell(3, a);
  lines->InsertNextCell(2, b);
  pd->SetLines(lines);
  vtkNew<vtkDoubleArray> w;
  w->SetName("weight");
  for (int i = 0; i < 5; ++i) w->InsertNextValue(0.5 * i);
  pd->GetPointData()->AddArray(w);
  vtkNew<vtkIntArray> id;
  id->SetName("curve");
  id->InsertNextValue(7);
  id->InsertNextValue(9);
  pd->GetCellData()->AddArray(id);
  addFieldValues(pd, "ms", {12.5});
  return pd;
}
} // namespace

TEST(DataIo, VtpKeepsLinesAndEveryArray) {
  sb::test::TempDir dir;
  writePolyDataFile(twoLines(), dir.file("l.vtp"));
  vtkSmartPointer<vtkPolyData> back = readPolyDataFile(dir.file("l.vtp"));
  ASSERT_EQ(back->GetNumberOfPoints(), 5);
  EXPECT_EQ(back->GetNumberOfLines(), 2);
  double p[3];
  back->GetPoint(3, p);
  EXPECT_DOUBLE_EQ(p[1], 9.0);
  ASSERT_TRUE(back->GetPointData()->GetArray("weight"));
  EXPECT_DOUBLE_EQ(back->GetPointData()->GetArray("weight")->GetTuple1(4), 2.0);
  ASSERT_TRUE(back->GetCellData()->GetArray("curve"));
  EXPECT_EQ(back->GetCellData()->GetArray("curve")->GetTuple1(1), 9.0);
  ASSERT_TRUE(back->GetFieldData()->GetArray("ms"));
  EXPECT_DOUBLE_EQ(back->GetFieldData()->GetArray("ms")->GetTuple1(0), 12.5);
}

TEST(DataIo, MeshFormatsTakeTriangleMeshesOnly) {
  sb::test::TempDir dir;
  writePolyDataFile(toPolyData(sb::test::unitCube()), dir.file("cube.off"));
  vtkSmartPointer<vtkPolyData> cube = readPolyDataFile(dir.file("cube.off"));
  EXPECT_EQ(cube->GetNumberOfPoints(), 8);
  EXPECT_EQ(cube->GetNumberOfPolys(), 12);
  expectError(ErrorCode::InvalidArgument, [&] { writePolyDataFile(twoLines(), dir.file("l.obj")); }, "not a triangle mesh");
  EXPECT_FALSE(std::filesystem::exists(dir.file("l.obj")));
}

TEST(DataIo, VtiKeepsEveryPointArrayAndRefusesImpossibleExtents) {
  sb::test::TempDir dir;
  cv::Mat h(3, 4, CV_32F);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) h.at<float>(y, x) = 0.25f * x + y;
  vtkSmartPointer<vtkImageData> img = toImageData(h);
  cv::Mat m(3, 4, CV_8U, cv::Scalar(255));
  m.at<unsigned char>(0, 0) = 0;
  vtkSmartPointer<vtkImageData> mi = toImageData(m);
  vtkDataArray* mask = mi->GetPointData()->GetScalars();
  mask->SetName("mask");
  img->GetPointData()->AddArray(mask);
  writeImageDataFile(img, dir.file("h.vti"));
  vtkSmartPointer<vtkImageData> back = readImageDataFile(dir.file("h.vti"));
  EXPECT_EQ(cv::norm(toMat(back), h, cv::NORM_INF), 0.0);
  ASSERT_TRUE(back->GetPointData()->GetArray("mask"));
  // Row 0 of the cv::Mat is VTK's top row (index 2 of 3).
  EXPECT_EQ(back->GetPointData()->GetArray("mask")->GetTuple1(2 * 4 + 0), 0.0);

  // A float image is no PNG; a 12-byte file cannot hold a billion points.
  expectError(ErrorCode::InvalidArgument, [&] { writeImageDataFile(img, dir.file("h.png")); }, "floating point");
  const std::string huge = dir.write("huge.vti", "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 99999 0 99999 0 0\">");
  expectError(ErrorCode::FileFormat, [&] { readImageDataFile(huge); }, "more than a file of");
  expectError(ErrorCode::FileFormat, [&] { readImageDataFile(dir.write("p.vti", "<VTKFile type=\"PolyData\">")); }, "not a VTK XML ImageData");
  expectError(ErrorCode::InvalidArgument, [&] { readDataFile(dir.file("h.vti"), "vtkTable"); }, "vtkTable");
}

TEST(PipelineErrors, AFiltersErrorClassSurvivesThePipeline) {
  // An invalid sketch (a corner given twice) stays an invalid sketch, downstream too.
  vtkNew<vtkPolyData> corners;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIntArray> label;
  label->SetName("corner");
  for (char c : std::string("ABA")) {
    pts->InsertNextPoint(10.0 * pts->GetNumberOfPoints(), 0, 0);
    label->InsertNextValue(c);
  }
  corners->SetPoints(pts);
  corners->GetPointData()->AddArray(label);
  vtkNew<vtkSbBoxInference> box;
  box->SetInputData(corners);
  vtkNew<vtkSbMeshClean> clean;
  clean->SetInputConnection(box->GetOutputPort());
  expectError(ErrorCode::InvalidSketch, [&] { updateOrThrow(clean, "boxes"); }, "box corner A is given twice");
  EXPECT_EQ(box->lastFailure(), ErrorCode::InvalidSketch);

  // A mesh without faces is an invalid mesh for mesh clean.
  vtkNew<vtkSbMeshClean> lines;
  lines->SetInputData(twoLines());
  expectError(ErrorCode::InvalidMesh, [&] { updateOrThrow(lines, "clean"); }, "no faces");

  // A failing VTK reader upstream is a malformed file.
  sb::test::TempDir dir;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(dir.write("broken.vtp", "<VTKFile type=\"PolyData\" version=\"1.0\"><PolyData><Piece").c_str());
  vtkNew<vtkSbMeshClean> after;
  after->SetInputConnection(reader->GetOutputPort());
  try {
    updateOrThrow(after, "read");
    ADD_FAILURE() << "a broken file passed";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileFormat) << e.what();
  }
}
