#pragma once
// An evaluation chart inside the workbench: the same ChartSpec -> VTK chart
// code the report renders to PNG (evaluation/charts), shown live in a
// vtkContextView on the Qt 6 bridge widget.
#include <vtkSmartPointer.h>

#include "evaluation/charts.h"
#include "workbench/app/vtk_view_widget.h"

class vtkContextView;
class QTableWidget;

namespace sb {
struct ResultsTable;
}

namespace sb::app {

class ChartView : public VtkViewWidget {
  Q_OBJECT
public:
  explicit ChartView(QWidget* parent = nullptr);
  ~ChartView() override;
  void setChart(const sb::ChartSpec& spec);
  int plotCount() const;

private:
  vtkSmartPointer<vtkContextView> view_;
};

// Shows a results table (its columns with units as headers, cells as the report prints them).
void fillResultsTable(QTableWidget* widget, const sb::ResultsTable& table);

} // namespace sb::app
