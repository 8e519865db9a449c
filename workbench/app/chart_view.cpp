#include "workbench/app/chart_view.h"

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

} // namespace sb::app
