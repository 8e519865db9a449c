#pragma once
// vtkSbBoxInference: the 3D box of a sketched 2D box (thesis 5.3.1;
// algorithms/boxes). Input: vtkPolyData whose points are the visible corners
// in view pixels (z ignored) with an integer point array "corner" holding the
// labels ('A'..'H', thesis Fig. 69). Output: the box as a closed triangle
// mesh in the view frame (pixel units, x right, y up, z towards the viewer),
// with field data "status" (0 ok, 1 underdetermined), "residual_px",
// "lengths" (3) and "rotation" (9, row-major). Properties: "Fit" (least
// squares over all corners, for sketched corners) and "Solution" (the
// answer or its Necker alternative).
// Or the box drawn as strokes (box_strokes.h): an input without a "corner"
// array whose lines (polylines, view pixels) are the strokes; the
// properties of sb::boxStrokeSchema() apply, "Solution" picks the reading
// or its Necker reversal, and the field data adds "edges" and
// "necker_ambiguous" (1 when all twelve edges were drawn).
#include <vtkPolyDataAlgorithm.h>

class vtkPolyData;

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_strokes.h"
#include "workbench/filters/property_table.h"

class vtkSbBoxInference : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbBoxInference* New();
  vtkTypeMacro(vtkSbBoxInference, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // sb::boxInferenceSchema(): "Fit" and "Solution" (answer | alternative).
  void SetFit(bool fit) { this->Table.set("Fit", fit); }
  bool GetFit() const { return this->Params.fit; }
  void SetUseAlternative(bool alternative) { this->Table.set("Solution", std::string(alternative ? "alternative" : "answer")); }
  bool GetUseAlternative() const { return this->Params.useAlternative; }

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Box inference"; }

protected:
  vtkSbBoxInference();
  ~vtkSbBoxInference() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int InferFromStrokes(vtkPolyData* input, vtkPolyData* output);

  sb::BoxInferenceParams Params;        // behind the property table
  sb::BoxStrokeParams StrokeParams;     // for strokes

private:
  vtkSbBoxInference(const vtkSbBoxInference&) = delete;
  void operator=(const vtkSbBoxInference&) = delete;
  sb::PropertyTable Table;
};
