// The property-table mechanism, and vtkSbMeshClean as the pattern filter.
#include <gtest/gtest.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "workbench/filters/property_table.h"
#include "workbench/filters/vtkSbLaplacianDeform.h"
#include "workbench/filters/vtkSbMeshClean.h"
#include "workbench/filters/vtk_conversions.h"
#include "tests/test_util.h"

using namespace sb;

TEST(PropertyTable, TypesRangesAndDefaults) {
  double tol = 0.5;
  long long iters = 3;
  bool on = true;
  std::string mode = "a";
  PropertyTable t;
  t.addDouble("Tol", "Tolerance", 0.0, 1.0, 0.5, "px", "doc", [&] { return tol; }, [&](double v) { tol = v; })
      .addInt("Iters", "Iterations", 1, 10, 3, "", "doc", [&] { return iters; }, [&](long long v) { iters = v; })
      .addBool("On", "On", true, "doc", [&] { return on; }, [&](bool v) { on = v; })
      .addEnum("Mode", "Mode", {"a", "b"}, "a", "doc", [&] { return mode; }, [&](const std::string& v) { mode = v; });
  ASSERT_EQ(t.specs().size(), 4u);
  EXPECT_EQ(t.spec("Tol").unit, "px");
  t.set("Tol", 0.25);
  EXPECT_DOUBLE_EQ(tol, 0.25);
  t.set("Tol", 1LL); // an integer is a valid double
  EXPECT_DOUBLE_EQ(tol, 1.0);
  EXPECT_THROW(t.set("Tol", 1.5), Error);
  EXPECT_DOUBLE_EQ(tol, 1.0) << "a rejected value changes nothing";
  EXPECT_THROW(t.set("Iters", 0LL), Error);
  EXPECT_THROW(t.set("Iters", 2.0), Error);
  EXPECT_THROW(t.set("Mode", std::string("c")), Error);
  EXPECT_THROW(t.set("Nope", true), Error);
  t.setFromString("Iters", "7");
  t.setFromString("On", "false");
  t.setFromString("Mode", "b");
  EXPECT_EQ(iters, 7);
  EXPECT_FALSE(on);
  EXPECT_EQ(mode, "b");
  EXPECT_THROW(t.setFromString("Iters", "7x"), Error);
  EXPECT_THROW(t.setFromString("On", "maybe"), Error);
  t.resetToDefaults();
  EXPECT_DOUBLE_EQ(tol, 0.5);
  EXPECT_EQ(iters, 3);
  EXPECT_TRUE(on);
  EXPECT_EQ(mode, "a");
  EXPECT_EQ(toString(t.get("Iters")), "3");
}

TEST(MeshCleanFilter, PropertiesDriveTheFilter) {
  vtkNew<vtkSbMeshClean> f;
  PropertyTable& t = f->properties();
  EXPECT_TRUE(t.has("MergeTolerance"));
  const vtkMTimeType before = f->GetMTime();
  t.set("MergeTolerance", 0.01);
  EXPECT_DOUBLE_EQ(f->GetMergeTolerance(), 0.01);
  EXPECT_GT(f->GetMTime(), before) << "setting a property marks the filter modified";
  EXPECT_EQ(f->displayName(), "Mesh clean");
  // The VTK-style setters go through the same checks: out of range is refused, nothing changes.
  EXPECT_THROW(f->SetMergeTolerance(0.5), Error);
  EXPECT_DOUBLE_EQ(f->GetMergeTolerance(), 0.01);
  f->SetRemoveNonManifoldFaces(false);
  EXPECT_EQ(toString(t.get("RemoveNonManifoldFaces")), "false");
}

TEST(HandleDeformFilter, SetParamsMarksItModifiedOnlyWhenItsOwnPartChanges) {
  vtkNew<vtkSbLaplacianDeform> f;
  TemplateDeformationParams p;
  f->SetParams(p);
  const vtkMTimeType t0 = f->GetMTime();
  p.mvc.iterations = 2; // MVC's: not this filter's
  p.correspondence.maxAnchors = 3;
  f->SetParams(p);
  EXPECT_EQ(f->GetMTime(), t0) << "a change outside LME's parameters costs no new factorisation";
  p.lme.handleWeight = 20;
  f->SetParams(p);
  EXPECT_GT(f->GetMTime(), t0);
  EXPECT_DOUBLE_EQ(f->GetHandleWeight(), 20);
  EXPECT_THROW(f->SetRotationIterations(-1), Error);
  EXPECT_EQ(f->GetRotationIterations(), 0);
}

TEST(MeshCleanFilter, RepairsAndReportsAsFieldData) {
  // A square as a soup with duplicated corner vertices and one repeated face.
  PolygonSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.polygons = {{0, 1, 2}, {3, 4, 5}, {0, 1, 2}};
  TriMesh raw;
  raw.V.resize(6, 3);
  for (int i = 0; i < 6; ++i) raw.V.row(i) = s.points[static_cast<std::size_t>(i)];
  raw.F.resize(3, 3);
  raw.F << 0, 1, 2, 3, 4, 5, 0, 1, 2;
  vtkNew<vtkSbMeshClean> f;
  f->SetInputData(toPolyData(raw));
  f->Update();
  vtkPolyData* out = f->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 4);
  EXPECT_EQ(out->GetNumberOfPolys(), 2);
  auto count = [&](const char* name) {
    auto* a = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray(name));
    return a ? a->GetValue(0) : -1;
  };
  EXPECT_EQ(count("clean.merged_vertices"), 2);
  EXPECT_EQ(count("clean.duplicate_faces_removed"), 1);
  EXPECT_EQ(count("validate.boundary_loops"), 1);
  EXPECT_EQ(f->GetChanges().size(), 2u);
  EXPECT_TRUE(f->GetRemainingProblems().empty());
}
