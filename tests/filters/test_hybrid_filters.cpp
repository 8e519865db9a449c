// The hybrid modeller's filters (thesis ch. 4): primitives, their union, shape
// from shading, the relief mesh, the exponential map and detail transfer, each
// checked against the algorithm it wraps or a known answer.
#include <cmath>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/detail/detail_transfer.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbBox.h"
#include "workbench/filters/vtkSbDetailTransfer.h"
#include "workbench/filters/vtkSbEllipsoid.h"
#include "workbench/filters/vtkSbExponentialMap.h"
#include "workbench/filters/vtkSbPrimitiveUnion.h"
#include "workbench/filters/vtkSbReliefMesh.h"
#include "workbench/filters/vtkSbShapeFromShading.h"
#include "workbench/filters/vtk_conversions.h"

using namespace sb;

namespace {
double field(vtkDataObject* d, const char* name) {
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::nan("");
}
} // namespace

TEST(HybridFilters, EllipsoidAndBoxAreClosedWithTheirShapes) {
  vtkNew<vtkSbEllipsoid> e;
  e->properties().set("A", 2.0);
  e->properties().set("B", 1.0);
  e->properties().set("C", 0.5);
  e->properties().set("CentreX", 3.0);
  updateOrThrow(e, "ellipsoid");
  const TriMesh em = fromPolyData(e->GetOutput());
  EXPECT_TRUE(validateMesh(em).closed());
  for (int v = 0; v < em.vertexCount(); ++v) {
    const double x = (em.V(v, 0) - 3) / 2, y = em.V(v, 1), z = em.V(v, 2) / 0.5;
    EXPECT_NEAR(x * x + y * y + z * z, 1.0, 1e-5) << v; // eq 4.4 (float points)
  }
  vtkNew<vtkSbBox> b;
  b->properties().set("LengthX", 2.0);
  b->properties().set("LengthY", 3.0);
  b->properties().set("LengthZ", 4.0);
  updateOrThrow(b, "box");
  const TriMesh bm = fromPolyData(b->GetOutput());
  EXPECT_EQ(bm.faceCount(), 12);
  EXPECT_NEAR(meshVolume(bm), 24.0, 1e-5);
  EXPECT_THROW(e->properties().set("A", 0.0), Error); // below the range: refused, named
}

// A box and an ellipsoid poking out of it: the union is closed and holds both.
TEST(HybridFilters, PrimitiveUnionIsWatertight) {
  vtkNew<vtkSbBox> b;
  b->properties().set("LengthX", 2.0);
  b->properties().set("LengthY", 2.0);
  b->properties().set("LengthZ", 2.0);
  vtkNew<vtkSbEllipsoid> e;
  e->properties().set("A", 1.5);
  e->properties().set("B", 0.5);
  e->properties().set("C", 0.5);
  e->properties().set("CentreX", 1.2);
  e->properties().set("CentreY", 0.1);
  e->properties().set("CentreZ", 0.05);
  vtkNew<vtkSbPrimitiveUnion> u;
  u->AddInputConnection(b->GetOutputPort());
  u->AddInputConnection(e->GetOutputPort());
  updateOrThrow(u, "union");
  const TriMesh m = fromPolyData(u->GetOutput());
  const MeshReport r = validateMesh(m);
  EXPECT_TRUE(r.closed() && r.manifold());
  const double ve = meshVolume(fromPolyData(e->GetOutput()));
  EXPECT_GT(meshVolume(m), 8.0 + 0.2 * ve); // the ellipsoid's outer part adds to the box
  EXPECT_LT(meshVolume(m), 8.0 + ve);
  EXPECT_EQ(u->GetOutput()->GetFieldData()->GetArray("ms")->GetNumberOfTuples(), 1);
  vtkNew<vtkSbPrimitiveUnion> none;
  none->SetInputData(vtkNew<vtkPolyData>());
  EXPECT_THROW(updateOrThrow(none, "union"), Error);
}

// SFS filter = the algorithm on the same 8-bit image; its heights feed the relief mesh.
TEST(HybridFilters, ShapeFromShadingAndReliefMeshMatchTheAlgorithms) {
  cv::Mat z, m;
  sphereHeight(40, 16, z, m);
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  cv::Mat shaded = renderShading(z, R), img8;
  shaded.setTo(0, m == 0);
  shaded.convertTo(img8, CV_8U, 255.0);
  img8.setTo(1, (img8 == 0) & (m != 0));
  for (const char* method : {"yang-han", "tsai-shah"}) {
    vtkNew<vtkSbShapeFromShading> f;
    f->SetInputData(toImageData(img8));
    f->properties().set("Method", std::string(method));
    f->properties().set("LightX", 0.3);
    f->properties().set("LightY", 0.2);
    updateOrThrow(f, "sfs");
    cv::Mat image;
    img8.convertTo(image, CV_64F, 1.0 / 255);
    const SfsResult want = std::string(method) == "tsai-shah" ? tsaiShah(image, img8 > 0, R) : yangHan(image, img8 > 0, R);
    const cv::Mat got = toMat(f->GetOutput());
    ASSERT_EQ(got.type(), CV_32F);
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j) EXPECT_NEAR(got.at<float>(i, j), want.height.at<double>(i, j), 1e-5) << method;
    EXPECT_NEAR(field(f->GetOutput(), "energy_last"), want.energy.back(), 1e-9);
    ASSERT_NE(f->GetOutput()->GetPointData()->GetArray("mask"), nullptr);
    vtkNew<vtkSbReliefMesh> relief;
    relief->SetInputConnection(f->GetOutputPort());
    updateOrThrow(relief, "relief");
    EXPECT_EQ(relief->GetOutput()->GetNumberOfPoints(), cv::countNonZero(img8));
    const vtkIdType full = relief->GetOutput()->GetNumberOfPolys();
    // A negative height scale engraves: every point's height is the raised one's, negated.
    const TriMesh raised = fromPolyData(relief->GetOutput());
    relief->properties().set("HeightScale", -1.0);
    updateOrThrow(relief, "relief");
    const TriMesh engraved = fromPolyData(relief->GetOutput());
    ASSERT_EQ(engraved.vertexCount(), raised.vertexCount());
    EXPECT_LT((engraved.V.col(2) + raised.V.col(2)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(raised.V.col(2).cwiseAbs().maxCoeff(), 0.0);
    relief->properties().set("HeightScale", 1.0);
    relief->properties().set("TargetTriangles", 200LL);
    updateOrThrow(relief, "relief");
    EXPECT_LE(relief->GetOutput()->GetNumberOfPolys(), 220);
    EXPECT_LT(relief->GetOutput()->GetNumberOfPolys(), full);
  }
  vtkNew<vtkSbShapeFromShading> bad;
  bad->SetInputData(toImageData(img8));
  bad->properties().set("Mu", 1e-6);
  bad->properties().set("LightZ", 1e-6);
  bad->properties().set("LightX", 5.0);
  EXPECT_NO_THROW(updateOrThrow(bad, "sfs")); // grazing light is allowed
  vtkNew<vtkSbShapeFromShading> dark;
  dark->SetInputData(toImageData(cv::Mat(8, 8, CV_8U, cv::Scalar(0))));
  EXPECT_THROW(updateOrThrow(dark, "sfs"), Error); // an all-black image has an empty mask
}

TEST(HybridFilters, ExponentialMapAndDetailTransferOnAPlane) {
  cv::Mat flat(11, 11, CV_64F, cv::Scalar(0)), all(11, 11, CV_8U, cv::Scalar(255));
  const TriMesh plane = reliefMesh(flat, all);
  vtkNew<vtkSbExponentialMap> dem;
  dem->SetInputData(toPolyData(plane));
  dem->properties().set("Seed", 60LL); // (5, -5), the centre
  dem->properties().set("Radius", 100.0);
  updateOrThrow(dem, "exponential map");
  vtkDataArray* u = dem->GetOutput()->GetPointData()->GetArray("dem_u");
  vtkDataArray* v = dem->GetOutput()->GetPointData()->GetArray("dem_v");
  ASSERT_TRUE(u && v);
  for (int k = 0; k < plane.vertexCount(); ++k) { // the first neighbour of the seed sets the u axis: distances are exact
    EXPECT_NEAR(std::hypot(u->GetTuple1(k), v->GetTuple1(k)), std::hypot(plane.V(k, 0) - 5, plane.V(k, 1) + 5), 1e-9);
  }
  EXPECT_EQ(field(dem->GetOutput(), "mapped"), 121);

  cv::Mat hz, hm;
  sphereHeight(16, 6, hz, hm);
  hm.setTo(255);
  const TriMesh relief = reliefMesh(hz, hm);
  vtkNew<vtkSbDetailTransfer> d;
  d->SetInputData(0, toPolyData(plane));
  d->SetInputData(1, toPolyData(relief));
  d->properties().set("Seed", 60LL);
  d->properties().set("Radius", 3.0);
  updateOrThrow(d, "detail");
  DetailParams p;
  p.seed = 60;
  p.radius = 3.0;
  const DetailResult want = transferDetail(plane, relief, p);
  EXPECT_EQ(d->GetOutput()->GetNumberOfPoints(), want.mesh.vertexCount());
  EXPECT_NEAR(field(d->GetOutput(), "max_displacement"), want.maxDisplacement, 1e-12);
  d->properties().set("Seed", 5000LL);
  EXPECT_THROW(updateOrThrow(d, "detail"), Error);
}
