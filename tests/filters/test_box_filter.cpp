// vtkSbBoxInference: corners with labels in, the closed box mesh out.
#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <vtkCellData.h>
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

#include <vtkCellArray.h>

#include "algorithms/boxes/box_strokes.h"

TEST(BoxInferenceFilter, StrokesInGiveTheBoxTheyDraw) {
  // The nine visible edges of a box as polylines (lines of the input), 3 px past their corners.
  BoxSolution truth;
  truth.rotation = (Eigen::AngleAxisd(0.45, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY())).toRotationMatrix();
  truth.lengths = Eigen::Vector3d(90, 60, 70);
  truth.originPx = Eigen::Vector2d(200, 300);
  const auto c = projectBox(truth.originPx, truth.rotation, truth.lengths);
  char far = 'F';
  for (const auto& [label, p] : c)
    if ((truth.rotation * truth.lengths.cwiseProduct(boxCornerOffset(label).cast<double>())).z() <
        (truth.rotation * truth.lengths.cwiseProduct(boxCornerOffset(far).cast<double>())).z())
      far = label;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (const auto& [a, b] : boxEdgeLabels()) {
    if (a == far || b == far) continue;
    const Eigen::Vector2d d = (c.at(b) - c.at(a)).normalized();
    const Eigen::Vector2d p0 = c.at(a) - 3.0 * d, p1 = c.at(b) + 3.0 * d;
    lines->InsertNextCell(11);
    for (int k = 0; k <= 10; ++k) {
      const Eigen::Vector2d p = p0 + (p1 - p0) * (k / 10.0);
      lines->InsertCellPoint(pts->InsertNextPoint(p.x(), p.y(), 0.0));
    }
  }
  vtkNew<vtkPolyData> in;
  in->SetPoints(pts);
  in->SetLines(lines);
  vtkNew<vtkSbBoxInference> f;
  f->SetInputData(in);
  updateOrThrow(f, "box inference from strokes");
  EXPECT_TRUE(validateMesh(fromPolyData(f->GetOutput())).closed());
  vtkFieldData* fd = f->GetOutput()->GetFieldData();
  EXPECT_EQ(fd->GetArray("edges")->GetTuple1(0), 9.0);
  EXPECT_EQ(fd->GetArray("necker_ambiguous")->GetTuple1(0), 0.0);
  BoxSolution got;
  for (int i = 0; i < 3; ++i) got.lengths(i) = fd->GetArray("lengths")->GetComponent(0, i);
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) got.rotation(r, col) = fd->GetArray("rotation")->GetComponent(0, 3 * r + col);
  EXPECT_LT(compareBoxes(truth.rotation, truth.lengths, got).rotationDeg, 0.05);
  // The schema's stroke parameters are the filter's properties: corners joined only 1 px apart leave no box.
  f->properties().set("JoinPx", 1.0);
  EXPECT_THROW(updateOrThrow(f, "box inference from strokes"), Error);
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

#include "algorithms/boxes/sculpt.h"
#include "workbench/filters/vtkSbBoxSculpt.h"
#include "workbench/filters/vtkSbLineOfAction.h"

namespace {
vtkSmartPointer<vtkPolyData> strokeData(std::initializer_list<std::vector<Eigen::Vector2d>> strokes) {
  std::vector<Polyline3> lines;
  for (const auto& s : strokes) {
    Polyline3 l;
    for (const auto& p : s) l.points.emplace_back(p.x(), p.y(), 0.0);
    lines.push_back(l);
  }
  return polylinesToPolyData(lines);
}
} // namespace

TEST(BoxSculptFilter, EachOperationGivesAClosedResultWithItsVolume) {
  BoxSolution b;
  b.lengths = Eigen::Vector3d(40, 10, 10); // view frame x 0..40, y 0..10: pixels y -10..0
  vtkNew<vtkSbBoxSculpt> f;
  f->SetInputData(0, toPolyData(boxMesh(b)));
  f->SetInputData(1, strokeData({{{10, -1}, {10, -3}, {10, -5}, {10, -7}, {10, -9}}})); // a vertical cut at x = 10 on the front face
  updateOrThrow(f, "box sculpt");
  const double cut = f->GetOutput()->GetFieldData()->GetArray("volume")->GetTuple1(0);
  // The stroke runs up the view over the front face: normal y x z = +x, the piece kept is x < 10 (10 x 10 x 10).
  EXPECT_NEAR(cut, 1000, 1e-6);
  f->properties().set("Operation", std::string("break"));
  updateOrThrow(f, "box sculpt");
  EXPECT_NEAR(f->GetOutput()->GetFieldData()->GetArray("volume")->GetTuple1(0), 4000, 1e-6);
  ASSERT_NE(f->GetOutput()->GetCellData()->GetArray("piece"), nullptr);
  f->properties().set("Operation", std::string("bend"));
  f->SetInputData(1, strokeData({{{-5, -5}, {20, -5}, {35, -25}}}));
  updateOrThrow(f, "box sculpt");
  EXPECT_NEAR(f->GetOutput()->GetFieldData()->GetArray("volume")->GetTuple1(0), 4000, 1e-6 * 4000);
  EXPECT_TRUE(validateMesh(fromPolyData(f->GetOutput())).closed());
  f->properties().set("Operation", std::string("extrude"));
  f->SetInputData(1, strokeData({{{39, -5}, {55, -5}}})); // the x = 40 end face, edge-on, 16 px out
  updateOrThrow(f, "box sculpt");
  EXPECT_NEAR(f->GetOutput()->GetFieldData()->GetArray("volume")->GetTuple1(0), 4000 + 100 * 16, 1e-6);
  f->properties().set("Operation", std::string("stretch"));
  f->properties().set("Factor", 2.0);
  f->SetInputData(1, strokeData({{{0, -5}, {30, -5}}}));
  updateOrThrow(f, "box sculpt");
  EXPECT_NEAR(f->GetOutput()->GetFieldData()->GetArray("volume")->GetTuple1(0), 8000, 1e-6);
  f->properties().set("Operation", std::string("join"));
  EXPECT_THROW(updateOrThrow(f, "box sculpt"), Error); // no second piece
  EXPECT_THROW(f->properties().set("Operation", std::string("twist")), Error);
}

TEST(LineOfActionFilter, AChainOfBoxMeshesIsPosedAlongTheStroke) {
  vtkNew<vtkSbLineOfAction> f;
  TriMesh chain;
  for (int i = 0; i < 3; ++i) { // three 60 px boxes in a row along x
    BoxSolution b;
    b.lengths = Eigen::Vector3d(60, 20, 20);
    b.originPx = Eigen::Vector2d(100 + 60 * i, 300);
    const TriMesh m = boxMesh(b);
    chain.V.conservativeResize(chain.vertexCount() + 8, 3);
    chain.V.bottomRows(8) = m.V;
    chain.F.conservativeResize(chain.faceCount() + 12, 3);
    chain.F.bottomRows(12) = m.F.array() + 8 * i;
  }
  f->SetInputData(0, toPolyData(chain));
  std::vector<Eigen::Vector2d> down;
  for (int y = 300; y <= 480; y += 5) down.emplace_back(100, y);
  f->SetInputData(1, strokeData({down}));
  updateOrThrow(f, "line of action");
  EXPECT_LT(f->GetOutput()->GetFieldData()->GetArray("fit_err_px")->GetTuple1(0), 1.0);
  const TriMesh posed = fromPolyData(f->GetOutput());
  ASSERT_EQ(posed.vertexCount(), 24);
  for (int i = 0; i < 3; ++i) { // each long edge now vertical
    const Eigen::Vector3d e = posed.V.row(8 * i + 1) - posed.V.row(8 * i);
    EXPECT_GT(std::abs(e.normalized().y()), 0.99);
    EXPECT_NEAR(e.norm(), 60.0, 1e-6);
  }
  TriMesh bad = chain;
  bad.V.conservativeResize(20, 3);
  bad.F.conservativeResize(24, 3);
  bad.F.setZero();
  f->SetInputData(0, toPolyData(bad));
  EXPECT_THROW(updateOrThrow(f, "line of action"), Error);
}

#include "workbench/filters/vtkSbGeneralizedCylinder.h"

TEST(GeneralizedCylinderFilter, AStrokeBecomesAClosedCylinderAndBadInputFails) {
  vtkNew<vtkSbGeneralizedCylinder> f;
  std::vector<Eigen::Vector2d> s;
  for (int k = 0; k <= 20; ++k) s.emplace_back(100 + 6 * k, 200 - 20 * std::sin(0.15 * k));
  f->SetInputData(strokeData({s}));
  f->properties().set("Radius", 6.0);
  f->properties().set("Subdivisions", 2LL);
  updateOrThrow(f, "generalized cylinder");
  const TriMesh m = fromPolyData(f->GetOutput());
  EXPECT_TRUE(validateMesh(m).closed());
  EXPECT_NEAR(f->GetOutput()->GetFieldData()->GetArray("rings")->GetTuple1(0), 3 * 4 + 1, 0.0);
  EXPECT_THROW(f->properties().set("Subdivisions", 6LL), Error); // out of 0..5
  f->SetInputData(strokeData({{{1, 1}}}));
  EXPECT_THROW(updateOrThrow(f, "generalized cylinder"), Error);
}
