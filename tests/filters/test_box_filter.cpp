// vtkSbBoxInference: corners with labels in, the closed box mesh out.
#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbBoxInference.h"
#include "workbench/filters/vtk_conversions.h"

using namespace sb;

namespace {
vtkSmartPointer<vtkPolyData> cornerData(const std::map<char, Eigen::Vector2d>& corners) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble(); // float points would cost 1e-5 px
  vtkNew<vtkIntArray> labels;
  labels->SetName("corner");
  for (const auto& [c, p] : corners) {
    pts->InsertNextPoint(p.x(), p.y(), 0.0);
    labels->InsertNextValue(c);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(labels);
  return pd;
}
} // namespace

TEST(BoxInferenceFilter, SevenCornersGiveTheClosedBoxWithItsFigures) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0.3).normalized()).toRotationMatrix();
  auto corners = projectBox({200, 200}, R, {50, 70, 30});
  corners.erase('D');
  vtkNew<vtkSbBoxInference> f;
  f->SetInputData(cornerData(corners));
  updateOrThrow(f, "box inference");
  const TriMesh m = fromPolyData(f->GetOutput());
  EXPECT_EQ(m.faceCount(), 12);
  EXPECT_TRUE(validateMesh(m).closed());
  vtkDataArray* len = f->GetOutput()->GetFieldData()->GetArray("lengths");
  ASSERT_NE(len, nullptr);
  EXPECT_NEAR(len->GetComponent(1, 0), 70.0, 1e-6);
  EXPECT_NEAR(f->GetOutput()->GetFieldData()->GetArray("status")->GetTuple1(0), 0.0, 0.0);
  // The alternative through the property table.
  f->properties().set("Solution", std::string("alternative"));
  updateOrThrow(f, "box inference");
  EXPECT_NEAR(f->GetOutput()->GetFieldData()->GetArray("lengths")->GetComponent(0, 0), 70.0, 1e-6); // x and y swapped
}

TEST(BoxInferenceFilter, BadCornersFailTheUpdateWithTheReason) {
  vtkNew<vtkSbBoxInference> f;
  f->SetInputData(cornerData({{'F', {0, 0}}, {'G', {30, 0}}, {'E', {0, -40}}, {'B', {0, 0}}}));
  try {
    updateOrThrow(f, "box inference");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos) << e.what();
  }
}

#include "workbench/filters/vtkSbCageDeform.h"
#include "tests/test_util.h"

TEST(CageDeformFilter, StretchingTheBoxCageStretchesTheMeshAndEncodesOnce) {
  BoxSolution b;
  b.lengths = Eigen::Vector3d(2, 2, 2);
  const TriMesh cage = boxMesh(b);
  TriMesh inner = test::uvSphere(0.5, 8, 12);
  inner.V.rowwise() += Eigen::RowVector3d(1, 1, 1);
  TriMesh stretched = cage;
  stretched.V.col(0) *= 3.0; // the box three times as long in x
  vtkNew<vtkSbCageDeform> f;
  f->SetInputData(0, toPolyData(inner));
  f->SetInputData(1, toPolyData(cage));
  auto movedPd = toPolyData(stretched);
  f->SetInputData(2, movedPd);
  updateOrThrow(f, "cage");
  TriMesh out = fromPolyData(f->GetOutput());
  for (int v = 0; v < inner.vertexCount(); ++v) {
    EXPECT_NEAR(out.V(v, 0), 3.0 * inner.V(v, 0), 1e-5); // float points in VTK
    EXPECT_NEAR(out.V(v, 1), inner.V(v, 1), 1e-5);
  }
  // Moving the cage again reuses the coordinates.
  stretched.V.col(1) *= 2.0;
  f->SetInputData(2, toPolyData(stretched));
  updateOrThrow(f, "cage");
  EXPECT_EQ(f->GetEncodeCount(), 1);
  EXPECT_EQ(f->GetOutput()->GetFieldData()->GetArray("encoded")->GetTuple1(0), 0.0);
  out = fromPolyData(f->GetOutput());
  EXPECT_NEAR(out.V(0, 1), 2.0 * inner.V(0, 1), 1e-5);
}
