// vtkSbModelFromSketch: the online phase as one pipeline node gives what the
// algorithm gives, publishes its schema, and refuses a missing session by
// name. On the CGAL man and the default project's sample sketch.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include "algorithms/core/file_util.h"
#include "algorithms/core/sketch.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "datasets/rig_cache.h"
#include "tests/test_util.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbModelFromSketch.h"
#include "workbench/filters/vtk_conversions.h"

using namespace sb;
using sb::test::expectError;

TEST(ModelFromSketchFilter, GivesTheAlgorithmsModelAndItsSkeletonStepOnTwoPorts) {
  const std::string man = cgalMesh("man.off");
  if (!std::filesystem::exists(man)) GTEST_SKIP() << "CGAL demo meshes absent: run ./run setup";
  const TriMesh mesh = readMesh(man);
  const Rig rig = cachedCurveSkeletonRig(mesh); // one rig for both runs (CGAL's skeleton differs between fresh builds)
  Session session;
  session.sketch = sketchFromJson(nlohmann::json::parse(readFile(std::string(SB_SOURCE_DIR) + "/datasets/default/sample_sketch.json")));
  const BoundingBox box = boundingBox(mesh);
  session.camera = cameraForView(parseViewSpec("0,0"), box.center(), 0.5 * box.diagonal(), 1024, modelFrameOfFile(man));

  ModelFromSketchParams params;
  params.deformation.method = DeformationMethod::Arap;
  const ModelFromSketchResult direct = modelFromSketch(mesh, &rig, session.camera, session.sketch, params);

  vtkNew<vtkSbModelFromSketch> f;
  f->SetInputData(toPolyData(mesh));
  expectError(ErrorCode::InvalidArgument, [&] { updateOrThrow(f, "model"); }, "no session");
  f->SetSession(session);
  f->SetRig(rig);
  f->properties().set("Method", std::string("arap"));
  updateOrThrow(f, "model");
  const TriMesh model = fromPolyData(vtkPolyData::SafeDownCast(f->GetOutputDataObject(0)));
  const TriMesh skinned = fromPolyData(vtkPolyData::SafeDownCast(f->GetOutputDataObject(1)));
  ASSERT_EQ(model.vertexCount(), direct.mesh.vertexCount());
  EXPECT_LT((model.V - direct.mesh.V).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((skinned.V - direct.skinned.V).cwiseAbs().maxCoeff(), 1e-9);
  vtkFieldData* fd = f->GetOutput(0)->GetFieldData();
  EXPECT_EQ(fd->GetArray("curves")->GetTuple1(0), double(direct.session.curves.size()));
  EXPECT_EQ(fd->GetArray("skeleton_applied")->GetTuple1(0), direct.skeletonApplied ? 1.0 : 0.0);
  ASSERT_TRUE(f->GetResultSession());
  EXPECT_EQ(f->GetResultSession()->curves.size(), direct.session.curves.size());

  // A cancel through VTK's abort flag reaches inside: the request fails as cancelled.
  f->properties().set("FoldReleaseRounds", sb::ParamValue(0LL)); // a change, so it runs again
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*) { vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1); });
  const unsigned long tag = f->AddObserver(vtkCommand::ProgressEvent, abort);
  expectError(ErrorCode::Cancelled, [&] { updateOrThrow(f, "model"); }, "cancelled");
  f->RemoveObserver(tag);
}
