// The filter registry (workbench/filters/filter_registry.h): every filter is
// there, constructible, a property provider whose properties start at their
// declared defaults, with its ports read from the filter itself; a filter
// whose method has a schema publishes exactly the schema.
#include <set>

#include <gtest/gtest.h>
#include <vtkAlgorithm.h>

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
  EXPECT_EQ(names.size(), 20u);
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
