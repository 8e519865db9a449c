// The filter registry (workbench/filters/filter_registry.h): every filter is
// there, constructible, a property provider whose properties start at their
// declared defaults, with its ports read from the filter itself; a filter
// whose method has a schema publishes exactly the schema.
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <vtkAlgorithm.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_strokes.h"
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/suggestive_contours.h"
#include "algorithms/core/camera.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/detail/detail_transfer.h"
#include "algorithms/detail/exponential_map.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/skeleton/joint_pairing.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "algorithms/deformation/template_deformation.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "tests/test_util.h"
#include "workbench/filters/filter_registry.h"

using namespace sb;
using sb::test::expectError;

TEST(FilterRegistry, HoldsEveryFilterOnceWithACategoryAndADoc) {
  std::set<std::string> names;
  for (const auto& f : filterRegistry()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " registered twice";
    EXPECT_FALSE(f.category.empty()) << f.name;
    EXPECT_FALSE(f.doc.empty()) << f.name;
  }
  // The concrete filters of workbench/filters (vtkSbHandleDeform is the abstract base of the three deformations).
  EXPECT_EQ(names.size(), 21u);
  for (const char* n : {"vtkSbMeshClean", "vtkSbShapeFromShading", "vtkSbLaplacianDeform", "vtkSbBoxInference", "vtkSbDetailTransfer"})
    EXPECT_TRUE(names.count(n)) << n;
}

TEST(FilterRegistry, EveryFilterStartsAtItsDeclaredDefaultsAndHasPorts) {
  for (const auto& info : filterRegistry()) {
    vtkSmartPointer<vtkAlgorithm> f = info.create();
    ASSERT_TRUE(f) << info.name;
    EXPECT_EQ(std::string(f->GetClassName()), info.name);
    PropertyTable& t = propertiesOf(f).properties();
    for (const auto& s : t.specs())
      EXPECT_EQ(toString(t.get(s.name)), toString(s.defaultValue)) << info.name << "." << s.name << " starts away from its default";
    const FilterDescription d = describeFilter(info);
    EXPECT_FALSE(d.outputs.empty()) << info.name;
    EXPECT_FALSE(d.displayName.empty()) << info.name;
    for (const auto& p : d.inputs) EXPECT_EQ(p.dataType.rfind("vtk", 0), 0u) << info.name << ": " << p.dataType;
  }
}

TEST(FilterRegistry, TheShapeFromShadingFilterPublishesItsSchema) {
  const FilterDescription d = describeFilter(findFilter("vtkSbShapeFromShading"));
  const auto schema = shapeFromShadingSchema().specs();
  ASSERT_EQ(d.properties.size(), schema.size());
  for (std::size_t i = 0; i < schema.size(); ++i) {
    EXPECT_EQ(d.properties[i].name, schema[i].name);
    EXPECT_EQ(toString(d.properties[i].defaultValue), toString(schema[i].defaultValue)) << schema[i].name;
    EXPECT_EQ(d.properties[i].min, schema[i].min) << schema[i].name;
    EXPECT_EQ(d.properties[i].max, schema[i].max) << schema[i].name;
  }
  ASSERT_EQ(d.inputs.size(), 1u);
  EXPECT_EQ(d.inputs[0].dataType, "vtkImageData");
  EXPECT_EQ(d.outputs[0].dataType, "vtkImageData");
}

TEST(FilterRegistry, AnUnknownFilterIsRefusedNamingTheKnownOnes) {
  expectError(ErrorCode::InvalidArgument, [] { findFilter("vtkSbNope"); }, "no filter 'vtkSbNope' (filters: vtkSbMeshClean, ");
}

namespace {
template <class P> void append(std::vector<PropertySpec>& to, const ParamSchema<P>& schema) {
  for (const auto& s : schema.specs()) to.push_back(s);
}
} // namespace

// One source per parameter: each filter whose method has a schema publishes
// exactly its schemas' parameters (names, ranges, choices, docs), starting at
// the defaults of the method's Params{} (for the template pipeline's stages,
// TemplateDeformationParams{}: what `sketchbench deform` and the workbench run).
TEST(FilterRegistry, EveryFilterWithASchemaPublishesItAtTheParamsDefaults) {
  std::map<std::string, std::vector<PropertySpec>> expected;
  append(expected["vtkSbShapeFromShading"], shapeFromShadingSchema());
  append(expected["vtkSbMeshClean"], cleanSchema());
  append(expected["vtkSbContourCorrespondence"], correspondenceSchema());
  for (const char* f : {"vtkSbLaplacianDeform", "vtkSbMeanValueDeform", "vtkSbArapDeform"})
    append(expected[f], deformationRegionSchema());
  append(expected["vtkSbLaplacianDeform"], laplacianEditingSchema());
  append(expected["vtkSbMeanValueDeform"], meanValueSchema());
  append(expected["vtkSbArapDeform"], arapSchema());
  append(expected["vtkSbModelFromSketch"], modelFromSketchSchema());
  append(expected["vtkSbModelFromSketch"], deformationRegionSchema());
  for (const char* f : {"vtkSbOccludingContours", "vtkSbSuggestiveContours"}) append(expected[f], viewSpecSchema());
  append(expected["vtkSbOccludingContours"], occludingContourSchema());
  append(expected["vtkSbSuggestiveContours"], suggestiveContourSchema());
  append(expected["vtkSbDetailTransfer"], detailTransferSchema());
  append(expected["vtkSbLineOfAction"], lineOfActionSchema());
  append(expected["vtkSbGeneralizedCylinder"], cylinderStrokeSchema());
  append(expected["vtkSbEllipsoid"], ellipsoidSchema());
  append(expected["vtkSbBox"], boxPrimitiveSchema());
  append(expected["vtkSbExponentialMap"], exponentialMapSchema());
  append(expected["vtkSbReliefMesh"], reliefMeshSchema());
  append(expected["vtkSbBoxInference"], boxInferenceSchema());
  append(expected["vtkSbBoxInference"], boxStrokeSchema());
  append(expected["vtkSbBoxSculpt"], sculptSchema());
  append(expected["vtkSbSkeletonDeform"], skeletonStepSchema());
  // Every filter with parameters publishes a schema: none declares its table by hand.
  for (const FilterInfo& info : filterRegistry())
    if (!describeFilter(info).properties.empty()) {
      EXPECT_TRUE(expected.count(info.name)) << info.name << " has no schema";
    }
  for (const auto& [name, specs] : expected) {
    const FilterDescription d = describeFilter(findFilter(name));
    ASSERT_EQ(d.properties.size(), specs.size()) << name;
    vtkSmartPointer<vtkAlgorithm> f = findFilter(name).create();
    PropertyTable& t = propertiesOf(f).properties();
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const PropertySpec &got = d.properties[i], &want = specs[i];
      EXPECT_EQ(got.name, want.name) << name;
      EXPECT_EQ(got.label, want.label) << name << "." << want.name;
      EXPECT_EQ(got.type, want.type) << name << "." << want.name;
      EXPECT_EQ(got.min, want.min) << name << "." << want.name;
      EXPECT_EQ(got.max, want.max) << name << "." << want.name;
      EXPECT_EQ(got.choices, want.choices) << name << "." << want.name;
      EXPECT_EQ(got.doc, want.doc) << name << "." << want.name;
      EXPECT_EQ(toString(t.get(want.name)), toString(want.defaultValue)) << name << "." << want.name << " starts away from Params{}";
    }
  }
  // The defaults are the Params structs' own, not retyped.
  const TemplateDeformationParams p;
  EXPECT_EQ(toString(laplacianEditingSchema().field("HandleWeight").spec.defaultValue), toString(ParamValue(p.lme.handleWeight)));
  EXPECT_EQ(toString(laplacianEditingSchema().field("CotangentWeights").spec.defaultValue), "true");
  EXPECT_EQ(toString(deformationRegionSchema().field("RoiRadius").spec.defaultValue), toString(ParamValue(p.roiRadius)));
  EXPECT_EQ(toString(cleanSchema().field("MergeTolerance").spec.defaultValue), toString(ParamValue(CleanParams{}.mergeTolerance)));
}
