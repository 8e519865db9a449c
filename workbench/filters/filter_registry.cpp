#include "workbench/filters/filter_registry.h"

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkInformation.h>

#include "algorithms/core/error.h"
#include "workbench/filters/vtkSbArapDeform.h"
#include "workbench/filters/vtkSbBox.h"
#include "workbench/filters/vtkSbBoxInference.h"
#include "workbench/filters/vtkSbBoxSculpt.h"
#include "workbench/filters/vtkSbCageDeform.h"
#include "workbench/filters/vtkSbContourCorrespondence.h"
#include "workbench/filters/vtkSbDetailTransfer.h"
#include "workbench/filters/vtkSbEllipsoid.h"
#include "workbench/filters/vtkSbExponentialMap.h"
#include "workbench/filters/vtkSbGeneralizedCylinder.h"
#include "workbench/filters/vtkSbLaplacianDeform.h"
#include "workbench/filters/vtkSbLineOfAction.h"
#include "workbench/filters/vtkSbMeanValueDeform.h"
#include "workbench/filters/vtkSbMeshClean.h"
#include "workbench/filters/vtkSbOccludingContours.h"
#include "workbench/filters/vtkSbPrimitiveUnion.h"
#include "workbench/filters/vtkSbModelFromSketch.h"
#include "workbench/filters/vtkSbReliefMesh.h"
#include "workbench/filters/vtkSbShapeFromShading.h"
#include "workbench/filters/vtkSbSkeletonDeform.h"
#include "workbench/filters/vtkSbSuggestiveContours.h"

namespace sb {

namespace {
template <class F> FilterInfo entry(const char* name, const char* category, const char* doc) {
  return {name, category, doc, [] { return vtkSmartPointer<vtkAlgorithm>(vtkSmartPointer<F>::New()); }};
}
const char* kMesh = "Mesh";
const char* kTemplate = "Template modelling (thesis ch. 3)";
const char* kHybrid = "Hybrid modelling (thesis ch. 4)";
const char* kBoxes = "Sketch-to-Box (thesis ch. 5)";
} // namespace

const std::vector<FilterInfo>& filterRegistry() {
  static const std::vector<FilterInfo> all = {
      entry<vtkSbMeshClean>("vtkSbMeshClean", kMesh, "validate and clean a mesh: merge duplicates, drop degenerate faces, fix non-manifold"),
      entry<vtkSbOccludingContours>("vtkSbOccludingContours", kTemplate, "occluding contours of a mesh in a camera (thesis 3.3.3, eq 3.6)"),
      entry<vtkSbSuggestiveContours>("vtkSbSuggestiveContours", kTemplate, "suggestive contours of a mesh in a camera (DeCarlo et al. 2003)"),
      entry<vtkSbContourCorrespondence>("vtkSbContourCorrespondence", kTemplate,
                                        "handles from a sketch stroke and its guided contour (thesis 3.3.4, eq 3.7/3.8)"),
      entry<vtkSbSkeletonDeform>("vtkSbSkeletonDeform", kTemplate, "the skeleton step: linear blend skinning to paired joints (thesis 3.3.5.1)"),
      entry<vtkSbLaplacianDeform>("vtkSbLaplacianDeform", kTemplate, "Laplacian mesh editing to handle targets (thesis 3.3.5.3)"),
      entry<vtkSbMeanValueDeform>("vtkSbMeanValueDeform", kTemplate, "mean-value encoding deformation to handle targets (thesis 3.3.5.2)"),
      entry<vtkSbArapDeform>("vtkSbArapDeform", kTemplate, "as-rigid-as-possible deformation to handle targets (CGAL; the baseline)"),
      entry<vtkSbModelFromSketch>("vtkSbModelFromSketch", kTemplate,
                                  "a character from one full-body sketch: placement, skeleton step, silhouette warp, automatic guided contours, "
                                  "final deformation (thesis 3.3)"),
      entry<vtkSbGeneralizedCylinder>("vtkSbGeneralizedCylinder", kHybrid, "a generalized cylinder from a stroke (thesis 4.3.1, eq 4.2-4.3)"),
      entry<vtkSbEllipsoid>("vtkSbEllipsoid", kHybrid, "an ellipsoid primitive (thesis 4.3.1)"),
      entry<vtkSbBox>("vtkSbBox", kHybrid, "a box primitive (thesis 4.3.1)"),
      entry<vtkSbPrimitiveUnion>("vtkSbPrimitiveUnion", kHybrid, "the watertight union of primitives (thesis 4.3.1; CGAL)"),
      entry<vtkSbShapeFromShading>("vtkSbShapeFromShading", kHybrid, "a height map from a shaded image (thesis 4.3.2.1)"),
      entry<vtkSbReliefMesh>("vtkSbReliefMesh", kHybrid, "a relief mesh from a height map (thesis 4.3.2.1)"),
      entry<vtkSbExponentialMap>("vtkSbExponentialMap", kHybrid, "discrete exponential map coordinates about a seed (thesis 4.3.2.2)"),
      entry<vtkSbDetailTransfer>("vtkSbDetailTransfer", kHybrid, "a relief laid onto a target region (thesis 4.3.2.2)"),
      entry<vtkSbBoxInference>("vtkSbBoxInference", kBoxes, "the 3D box of a sketched 2D box, from its corners or its drawn edges (thesis 5.3.1, Fig. 67)"),
      entry<vtkSbLineOfAction>("vtkSbLineOfAction", kBoxes, "boxes posed along a line of action (thesis 5.3.1.8)"),
      entry<vtkSbCageDeform>("vtkSbCageDeform", kBoxes, "a mesh deformed by its cage with 3D mean value coordinates (Ju et al. 2005)"),
      entry<vtkSbBoxSculpt>("vtkSbBoxSculpt", kBoxes, "sketch sculpting of a closed mesh: cut, break, stretch, bend, extrude (thesis 5.3.2.2)"),
  };
  return all;
}

const FilterInfo& findFilter(const std::string& name) {
  for (const auto& f : filterRegistry())
    if (f.name == name) return f;
  std::string known;
  for (const auto& f : filterRegistry()) known += (known.empty() ? "" : ", ") + f.name;
  throw Error(ErrorCode::InvalidArgument, "no filter '" + name + "' (filters: " + known + ")");
}

PropertyProvider& propertiesOf(vtkAlgorithm* filter) {
  auto* p = dynamic_cast<PropertyProvider*>(filter);
  if (!p) throw Error(ErrorCode::Internal, std::string(filter ? filter->GetClassName() : "null") + " has no property table");
  return *p;
}

FilterDescription describeFilter(const FilterInfo& info) {
  FilterDescription d;
  d.info = &info;
  vtkSmartPointer<vtkAlgorithm> f = info.create();
  PropertyProvider& p = propertiesOf(f);
  d.displayName = p.displayName();
  d.properties = p.properties().specs();
  for (int i = 0; i < f->GetNumberOfInputPorts(); ++i) {
    vtkInformation* in = f->GetInputPortInformation(i);
    FilterPort port;
    port.dataType = in->Has(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE()) ? in->Get(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE()) : "vtkDataObject";
    port.optional = in->Has(vtkAlgorithm::INPUT_IS_OPTIONAL()) && in->Get(vtkAlgorithm::INPUT_IS_OPTIONAL());
    port.repeatable = in->Has(vtkAlgorithm::INPUT_IS_REPEATABLE()) && in->Get(vtkAlgorithm::INPUT_IS_REPEATABLE());
    d.inputs.push_back(port);
  }
  for (int i = 0; i < f->GetNumberOfOutputPorts(); ++i) {
    vtkInformation* out = f->GetOutputPortInformation(i);
    FilterPort port;
    port.dataType = out->Has(vtkDataObject::DATA_TYPE_NAME()) ? out->Get(vtkDataObject::DATA_TYPE_NAME()) : "vtkDataObject";
    d.outputs.push_back(port);
  }
  return d;
}

} // namespace sb
