// The template-modelling filters: contours, correspondence and the three
// handle-deformation filters in a VTK pipeline, with factor-once re-use.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/deformation/laplacian_editing.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbHandleDeform.h"
#include "workbench/filters/vtkSbLaplacianDeform.h"
#include "workbench/filters/vtkSbOccludingContours.h"
#include "workbench/filters/vtkSbSkeletonDeform.h"
#include "workbench/filters/vtkSbSuggestiveContours.h"
#include "workbench/filters/vtk_conversions.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
vtkSmartPointer<vtkPolyData> handlesData(const std::vector<int>& ids, const Eigen::MatrixX3d& targets) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkIdTypeArray> id;
  id->SetName("vertex_id");
  for (std::size_t i = 0; i < ids.size(); ++i) {
    pts->InsertNextPoint(targets(static_cast<Eigen::Index>(i), 0), targets(static_cast<Eigen::Index>(i), 1),
                         targets(static_cast<Eigen::Index>(i), 2));
    id->InsertNextValue(ids[i]);
  }
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(id);
  return pd;
}
double field(vtkPolyData* pd, const char* name) { return pd->GetFieldData()->GetArray(name)->GetTuple1(0); }
} // namespace

TEST(OccludingContoursFilter, EquatorLineAndBandFlags) {
  TriMesh s = test::uvSphere(1, 15, 24);
  vtkNew<vtkSbOccludingContours> f;
  f->SetInputData(toPolyData(s));
  f->properties().set("Azimuth", 0.0);
  f->properties().set("Elevation", 0.0);
  updateOrThrow(f, "contours");
  vtkPolyData* lines = f->GetOutput(0);
  EXPECT_EQ(lines->GetNumberOfLines(), 1);
  EXPECT_EQ(lines->GetNumberOfPoints(), 48);
  vtkPolyData* band = vtkPolyData::SafeDownCast(f->GetOutputDataObject(1));
  vtkDataArray* flags = band->GetPointData()->GetArray("contour_band");
  ASSERT_NE(flags, nullptr);
  int n = 0;
  for (vtkIdType i = 0; i < flags->GetNumberOfTuples(); ++i) n += flags->GetTuple1(i) > 0 ? 1 : 0;
  EXPECT_EQ(n, 2 * 24); // the two rings next to the equator
}

TEST(HandleDeformFilter, MatchesTheAlgorithmAndFactorsOnce) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  const std::vector<int> ids = {0, 1, 2, 3};
  Eigen::MatrixX3d targets(4, 3);
  for (int i = 0; i < 4; ++i) targets.row(i) = s.V.row(ids[static_cast<std::size_t>(i)]) + Eigen::RowVector3d(0, 0, 0.2);
  vtkNew<vtkSbLaplacianDeform> f;
  f->SetRoiRadius(0); // whole component, as the algorithm's default
  f->SetInputData(0, toPolyData(s));
  vtkSmartPointer<vtkPolyData> h = handlesData(ids, targets);
  f->SetInputData(1, h);
  updateOrThrow(f, "lme");
  LaplacianEditParams cot; // the filter's default: cotangent weights
  cot.weights = LaplacianWeights::Cotangent;
  const Eigen::MatrixX3d expected = laplacianEdit(s, ids, targets, cot);
  EXPECT_LT((fromPolyData(f->GetOutput()).V - expected).cwiseAbs().maxCoeff(), 1e-6); // targets pass through float points
  EXPECT_EQ(f->GetSetupCount(), 1);
  EXPECT_EQ(field(f->GetOutput(), "refactored"), 1);
  // A drag: only the targets move -> the stored factorisation is re-used.
  h->GetPoints()->SetPoint(0, 0, 0, 1.5);
  h->Modified();
  updateOrThrow(f, "lme");
  EXPECT_EQ(f->GetSetupCount(), 1);
  EXPECT_EQ(field(f->GetOutput(), "refactored"), 0);
  EXPECT_NEAR(f->GetOutput()->GetPoint(0)[2], 1.5, 0.05);
  // A parameter change factors again.
  f->properties().set("CotangentWeights", false);
  updateOrThrow(f, "lme");
  EXPECT_EQ(f->GetSetupCount(), 2);
}

TEST(HandleDeformFilter, EveryMethodFromTheFactoryRunsAndBadHandlesFail) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  Eigen::MatrixX3d targets(1, 3);
  targets.row(0) = s.V.row(0) + Eigen::RowVector3d(0.1, 0, 0);
  for (const char* m : {"lme", "mvc", "arap"}) {
    vtkSmartPointer<vtkSbHandleDeform> f = newHandleDeformFilter(m);
    f->SetInputData(0, toPolyData(s));
    f->SetInputData(1, handlesData({0}, targets));
    updateOrThrow(f, m);
    EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), s.vertexCount()) << m;
    EXPECT_GT(f->GetOutput()->GetPoint(0)[0], 0.05) << m;
    EXPECT_FALSE(f->properties().specs().empty());
    vtkSmartPointer<vtkSbHandleDeform> bad = newHandleDeformFilter(m);
    bad->SetInputData(0, toPolyData(s));
    bad->SetInputData(1, handlesData({9999}, targets));
    EXPECT_THROW(updateOrThrow(bad, m), Error) << m;
  }
  EXPECT_THROW(newHandleDeformFilter("nope"), Error);
}

TEST(SuggestiveContoursFilter, NoneOnASphereAndCachedCurvatures) {
  vtkNew<vtkSbSuggestiveContours> f;
  f->SetInputData(toPolyData(test::uvSphere(1, 20, 40)));
  f->properties().set("Azimuth", 30.0);
  updateOrThrow(f, "suggestive");
  EXPECT_EQ(f->GetOutput()->GetNumberOfLines(), 0);
  f->properties().set("Elevation", 20.0); // a new view re-uses the cached curvatures
  updateOrThrow(f, "suggestive");
  EXPECT_EQ(f->GetOutput()->GetNumberOfLines(), 0);
}

TEST(SkeletonDeformFilter, PassesThroughWithoutJointsAndSkinsWithThem) {
  const TriMesh sq = test::unitSquare();
  Rig rig;
  rig.bones.push_back({"b", -1, {0, 0, 0}, {1, 0, 0}});
  rig.weights.resize(4, 1);
  for (int v = 0; v < 4; ++v) rig.weights.insert(v, 0) = 1.0;
  Session s;
  s.camera = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 2.0, 512);
  vtkNew<vtkSbSkeletonDeform> f;
  f->SetInputData(toPolyData(sq));
  f->SetSession(s);
  updateOrThrow(f, "skeleton");
  EXPECT_EQ(field(f->GetOutput(), "skeleton_applied"), 0);
  EXPECT_EQ(fromPolyData(f->GetOutput()).V, sq.V);
  // Pair the bone's tail with a sketch joint straight above the origin: a quarter turn.
  s.sketch.joints.push_back({"j", s.camera.project({0, 1, 0})});
  s.jointPairs.push_back({"b:tail", "j"});
  f->SetSession(s);
  EXPECT_THROW(updateOrThrow(f, "skeleton"), Error); // no rig yet
  f->SetRig(rig);
  updateOrThrow(f, "skeleton");
  EXPECT_EQ(field(f->GetOutput(), "skeleton_applied"), 1);
  const TriMesh out = fromPolyData(f->GetOutput());
  EXPECT_LT((out.V.row(1) - Eigen::RowVector3d(0, 1, 0)).norm(), 1e-9); // (1,0,0) turned onto +y
}
