#pragma once
// vtkSbContourCorrespondence: sketch-to-contour correspondences of a session
// on a template mesh (thesis 3.3.4; algorithms/correspondence). Input: the
// template (vtkPolyData). Output: one point per handle, placed at its target,
// with point data "vertex_id" (the template vertex it moves) and field data
// "correspondence_ms", "merged_points", "match_iterations" (the kraevoy-hmm
// baseline's match-and-deform rounds; 1 for anchors). Feed it to port 1 of a
// vtkSbHandleDeform subclass.
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/core/session.h"
#include "algorithms/deformation/template_deformation.h"
#include "workbench/filters/property_table.h"

class vtkSbContourCorrespondence : public vtkPolyDataAlgorithm, public sb::PropertyProvider, public sb::SessionConsumer {
public:
  static vtkSbContourCorrespondence* New();
  vtkTypeMacro(vtkSbContourCorrespondence, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSession(const sb::Session& session) override;
  const sb::Session* GetSession() const { return this->Session.get(); }

  // sb::correspondenceSchema(): "Method" (anchors: the thesis's anchor-based
  // correspondence; kraevoy-hmm: the Kraevoy 2009 HMM baseline), offset targets
  // (the handle moved by sketch - contour point) or the sketch point itself,
  // applications of the even rule (eq 3.8), the anchor limit, offset smoothing.
  sbPropertyMacro(ContourOffsetTargets, bool);
  sbPropertyMacro(EvenRulePasses, int);
  sbPropertyMacro(MaxAnchors, int);
  sbPropertyMacro(OffsetSmoothingPx, double);
  void SetUseHmmBaseline(bool hmm) { this->properties().set("Method", std::string(hmm ? "kraevoy-hmm" : "anchors")); }
  bool GetUseHmmBaseline() const { return this->Params.correspondenceMethod == sb::CorrespondenceMethod::KraevoyHmm; }
  // Every parameter at once; only the correspondence's part is read.
  void SetParams(const sb::TemplateDeformationParams& params);

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Contour correspondence"; }

protected:
  vtkSbContourCorrespondence();
  ~vtkSbContourCorrespondence() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  sb::TemplateDeformationParams Params; // behind the property table (sb::correspondenceSchema())

private:
  vtkSbContourCorrespondence(const vtkSbContourCorrespondence&) = delete;
  void operator=(const vtkSbContourCorrespondence&) = delete;
  std::unique_ptr<sb::Session> Session;
  sb::PropertyTable Table;
};
