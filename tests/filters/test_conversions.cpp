// vtkPolyData <-> TriMesh and vtkImageData <-> cv::Mat, both ways.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "workbench/filters/vtk_conversions.h"
#include "tests/test_util.h"

using namespace sb;

TEST(Conversions, TriMeshToPolyDataAndBack) {
  TriMesh cube = test::unitCube();
  cube.N = vertexNormals(cube);
  cube.setField("height", cube.V.col(2));
  vtkSmartPointer<vtkPolyData> pd = toPolyData(cube);
  EXPECT_EQ(pd->GetNumberOfPoints(), 8);
  EXPECT_EQ(pd->GetNumberOfPolys(), 12);
  ASSERT_NE(pd->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(pd->GetPointData()->GetArray("height"), nullptr);
  EXPECT_DOUBLE_EQ(pd->GetPointData()->GetArray("height")->GetTuple1(6), 1.0);
  const TriMesh back = fromPolyData(pd);
  EXPECT_EQ(back.V, cube.V);
  EXPECT_EQ(back.F, cube.F);
  ASSERT_TRUE(back.hasNormals());
  EXPECT_LT((back.N - cube.N).cwiseAbs().maxCoeff(), 1e-6); // stored as float
  EXPECT_EQ(back.fields.at("height"), cube.fields.at("height"));
}

TEST(Conversions, PolygonsAndStripsAreTriangulated) {
  vtkNew<vtkPoints> pts;
  for (double x : {0.0, 1.0, 2.0})
    for (double y : {0.0, 1.0}) pts->InsertNextPoint(x, y, 0);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = {0, 2, 3, 1};
  polys->InsertNextCell(4, quad);
  pd->SetPolys(polys);
  vtkNew<vtkCellArray> strips;
  const vtkIdType strip[4] = {2, 4, 3, 5};
  strips->InsertNextCell(4, strip);
  pd->SetStrips(strips);
  const TriMesh m = fromPolyData(pd);
  EXPECT_EQ(m.faceCount(), 4);
  // Strip triangles alternate winding so both face +z like the quad.
  const Eigen::MatrixX3d n = faceNormals(m);
  for (int f = 0; f < 4; ++f) EXPECT_NEAR(n(f, 2), 1.0, 1e-12) << f;
}

TEST(Conversions, ImageRowsFlipBetweenOpenCvAndVtk) {
  cv::Mat img(2, 3, CV_8UC1);
  img.at<uchar>(0, 0) = 10; // top-left in OpenCV
  img.at<uchar>(1, 2) = 99; // bottom-right
  vtkSmartPointer<vtkImageData> vimg = toImageData(img);
  int dims[3];
  vimg->GetDimensions(dims);
  EXPECT_EQ(dims[0], 3);
  EXPECT_EQ(dims[1], 2);
  EXPECT_EQ(*static_cast<unsigned char*>(vimg->GetScalarPointer(0, 1, 0)), 10); // VTK row 1 = top
  EXPECT_EQ(*static_cast<unsigned char*>(vimg->GetScalarPointer(2, 0, 0)), 99);
  const cv::Mat back = toMat(vimg);
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0);
  cv::Mat f(4, 5, CV_32FC3, cv::Scalar(0.25f, 0.5f, 2.0f));
  EXPECT_EQ(cv::norm(toMat(toImageData(f)), f, cv::NORM_INF), 0);
  EXPECT_THROW(toImageData(cv::Mat()), Error);
  EXPECT_THROW(toImageData(cv::Mat(2, 2, CV_64F)), Error);
}
