#include "workbench/app/chart_view.h"

#include <QTableWidget>

#include "evaluation/results_table.h"

#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace sb::app {

ChartView::ChartView(QWidget* parent) : VtkViewWidget(parent) {
  renderWindow()->RemoveRenderer(renderer());
  view_ = vtkSmartPointer<vtkContextView>::New();
  view_->SetRenderWindow(renderWindow());
  view_->SetInteractor(interactor());
  view_->GetRenderer()->SetBackground(1, 1, 1);
  setMinimumSize(200, 160);
}

ChartView::~ChartView() = default;

void ChartView::setChart(const sb::ChartSpec& spec) {
  view_->GetScene()->ClearItems();
  view_->GetScene()->AddItem(sb::makeChart(spec));
  update();
}

int ChartView::plotCount() const {
  if (view_->GetScene()->GetNumberOfItems() == 0) return 0;
  auto* chart = vtkChartXY::SafeDownCast(view_->GetScene()->GetItem(0));
  return chart ? static_cast<int>(chart->GetNumberOfPlots()) : 0;
}

void fillResultsTable(QTableWidget* widget, const sb::ResultsTable& t) {
  widget->clear();
  widget->setColumnCount(static_cast<int>(t.columns.size()));
  widget->setRowCount(static_cast<int>(t.rows.size()));
  QStringList headers;
  for (const auto& c : t.columns) headers << QString::fromStdString(c.name + (c.unit.empty() ? "" : " (" + c.unit + ")"));
  widget->setHorizontalHeaderLabels(headers);
  for (int i = 0; i < static_cast<int>(t.rows.size()); ++i)
    for (int j = 0; j < static_cast<int>(t.rows[static_cast<std::size_t>(i)].size()); ++j)
      widget->setItem(i, j, new QTableWidgetItem(QString::fromStdString(sb::cellToString(t.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]))));
}

} // namespace sb::app
