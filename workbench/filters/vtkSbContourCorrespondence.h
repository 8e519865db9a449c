#pragma once
// vtkSbContourCorrespondence: sketch-to-contour correspondences of a session
// on a template mesh (thesis 3.3.4; algorithms/correspondence). Input: the
// template (vtkPolyData). Output: one point per handle, placed at its target,
// with point data "vertex_id" (the template vertex it moves) and field data
// "correspondence_ms", "merged_points". Feed it to port 1 of a
// vtkSbHandleDeform subclass.
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/core/session.h"
#include "workbench/filters/property_table.h"

class vtkSbContourCorrespondence : public vtkPolyDataAlgorithm, public sb::PropertyProvider, public sb::SessionConsumer {
public:
  static vtkSbContourCorrespondence* New();
  vtkTypeMacro(vtkSbContourCorrespondence, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSession(const sb::Session& session) override;
  const sb::Session* GetSession() const { return this->Session.get(); }

  // Applications of the even rule (eq 3.8) after equalising the counts.
  vtkSetClampMacro(EvenRulePasses, int, 0, 20);
  vtkGetMacro(EvenRulePasses, int);
  // true: targets are the handle moved by (sketch - contour point); false: the sketch point itself.
  vtkSetMacro(ContourOffsetTargets, bool);
  vtkGetMacro(ContourOffsetTargets, bool);
  // false: the thesis's anchor-based correspondence; true: the Kraevoy 2009 HMM baseline.
  vtkSetMacro(UseHmmBaseline, bool);
  vtkGetMacro(UseHmmBaseline, bool);

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Contour correspondence"; }

protected:
  vtkSbContourCorrespondence();
  ~vtkSbContourCorrespondence() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int EvenRulePasses = 1;
  bool ContourOffsetTargets = true;
  bool UseHmmBaseline = false;

private:
  vtkSbContourCorrespondence(const vtkSbContourCorrespondence&) = delete;
  void operator=(const vtkSbContourCorrespondence&) = delete;
  std::unique_ptr<sb::Session> Session;
  sb::PropertyTable Table;
};
