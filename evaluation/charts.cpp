#include "evaluation/charts.h"

#include <algorithm>
#include <cmath>

#include <vtkAxis.h>
#include <vtkChartHistogram2D.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkColor.h>
#include <vtkColorSeries.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotBar.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "evaluation/results_table.h"
#include "workbench/filters/offscreen_renderer.h"

namespace sb {

namespace {

// A colour-blind-safe palette (Okabe & Ito 2008).
const unsigned char kPalette[][3] = {{0, 114, 178},  {230, 159, 0},   {0, 158, 115}, {204, 121, 167},
                                     {86, 180, 233}, {213, 94, 0},    {240, 228, 66}, {0, 0, 0}};

void styleAxis(vtkAxis* axis, const std::string& title) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(14);
  axis->GetLabelProperties()->SetFontSize(12);
}

vtkSmartPointer<vtkTable> seriesTable(const ChartSeries& s) {
  auto t = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("x");
  y->SetName(s.name.empty() ? "y" : s.name.c_str());
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    x->InsertNextValue(s.x[i]);
    y->InsertNextValue(s.y[i]);
  }
  t->AddColumn(x);
  t->AddColumn(y);
  return t;
}

} // namespace

void validateChart(const ChartSpec& spec) {
  if (spec.type == ChartType::HeatMap) {
    if (spec.heat.size() == 0) throw Error(ErrorCode::InvalidArgument, "heat map '" + spec.title + "' has no values");
    if (!spec.heat.allFinite()) throw Error(ErrorCode::InvalidArgument, "heat map '" + spec.title + "' has non-finite values");
    return;
  }
  if (spec.series.empty()) throw Error(ErrorCode::InvalidArgument, "chart '" + spec.title + "' has no series");
  for (const auto& s : spec.series) {
    if (s.x.size() != s.y.size() || s.x.empty())
      throw Error(ErrorCode::InvalidArgument, "chart '" + spec.title + "': series '" + s.name + "' needs equal, non-empty x and y");
    if (spec.stacked && s.x != spec.series.front().x)
      throw Error(ErrorCode::InvalidArgument, "chart '" + spec.title + "': stacked series '" + s.name + "' must share the first series' x");
    if (!s.yError.empty() && s.yError.size() != s.y.size())
      throw Error(ErrorCode::InvalidArgument, "chart '" + spec.title + "': series '" + s.name + "' has a wrong error-bar count");
  }
}

vtkSmartPointer<vtkChartXY> makeChart(const ChartSpec& spec) {
  validateChart(spec);
  if (spec.type == ChartType::HeatMap) {
    auto chart = vtkSmartPointer<vtkChartHistogram2D>::New();
    const int rows = static_cast<int>(spec.heat.rows()), cols = static_cast<int>(spec.heat.cols());
    vtkNew<vtkImageData> img;
    img->SetDimensions(cols, rows, 1);
    img->AllocateScalars(VTK_DOUBLE, 1);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) *static_cast<double*>(img->GetScalarPointer(c, r, 0)) = spec.heat(r, c);
    chart->SetInputData(img);
    vtkNew<vtkColorTransferFunction> lut;
    const double lo = spec.heat.minCoeff(), hi = std::max(spec.heat.maxCoeff(), lo + 1e-12);
    lut->AddRGBPoint(lo, 0.27, 0.0, 0.33); // viridis-like ramp
    lut->AddRGBPoint(0.5 * (lo + hi), 0.13, 0.57, 0.55);
    lut->AddRGBPoint(hi, 0.99, 0.91, 0.14);
    chart->SetTransferFunction(lut);
    chart->SetTitle(spec.title);
    styleAxis(chart->GetAxis(vtkAxis::BOTTOM), spec.xLabel);
    styleAxis(chart->GetAxis(vtkAxis::LEFT), spec.yLabel);
    auto labelAxis = [](vtkAxis* axis, const std::vector<std::string>& labels) {
      if (labels.empty()) return;
      vtkNew<vtkDoubleArray> pos;
      vtkNew<vtkStringArray> text;
      for (std::size_t i = 0; i < labels.size(); ++i) {
        pos->InsertNextValue(static_cast<double>(i) + 0.5);
        text->InsertNextValue(labels[i]);
      }
      axis->SetCustomTickPositions(pos, text);
    };
    labelAxis(chart->GetAxis(vtkAxis::BOTTOM), spec.heatColLabels);
    labelAxis(chart->GetAxis(vtkAxis::LEFT), spec.heatRowLabels);
    return chart;
  }

  auto chart = vtkSmartPointer<vtkChartXY>::New();
  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(spec.series.size() > 1);
  styleAxis(chart->GetAxis(vtkAxis::BOTTOM), spec.xLabel);
  styleAxis(chart->GetAxis(vtkAxis::LEFT), spec.yLabel);
  if (spec.logY) chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  if (spec.type == ChartType::Bar && spec.stacked) {
    // One bar plot: the first series as the base, each further one stacked
    // on top (vtkPlotBar's input arrays 2, 3, ...), one label and colour each.
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x;
    x->SetName("x");
    for (double v : spec.series.front().x) x->InsertNextValue(v);
    table->AddColumn(x);
    vtkNew<vtkStringArray> labels;
    vtkNew<vtkColorSeries> colours;
    // A palette of our own (SetColorScheme(CUSTOM) is not a scheme of VTK 9.1's list: it warns "out of range").
    colours->SetColorSchemeByName("SketchBench stacked series");
    colours->ClearColors();
    for (std::size_t si = 0; si < spec.series.size(); ++si) {
      const ChartSeries& s = spec.series[si];
      vtkNew<vtkDoubleArray> y;
      y->SetName(("s" + std::to_string(si)).c_str());
      for (double v : s.y) y->InsertNextValue(v);
      table->AddColumn(y);
      labels->InsertNextValue(s.name);
      const unsigned char* col = kPalette[si % 8];
      colours->AddColor(vtkColor3ub(col[0], col[1], col[2]));
    }
    auto* bar = vtkPlotBar::SafeDownCast(chart->AddPlot(vtkChart::BAR));
    bar->SetInputData(table, "x", "s0");
    for (std::size_t si = 1; si < spec.series.size(); ++si) bar->SetInputArray(static_cast<int>(si) + 1, "s" + std::to_string(si));
    bar->SetColorSeries(colours);
    bar->SetLabels(labels);
    chart->SetShowLegend(true);
  }
  for (std::size_t si = 0; si < spec.series.size() && !(spec.type == ChartType::Bar && spec.stacked); ++si) {
    const ChartSeries& s = spec.series[si];
    const unsigned char* col = kPalette[si % 8];
    vtkSmartPointer<vtkTable> table = seriesTable(s);
    vtkPlot* plot = nullptr;
    switch (spec.type) {
    case ChartType::Line: plot = chart->AddPlot(vtkChart::LINE); break;
    case ChartType::Bar: plot = chart->AddPlot(vtkChart::BAR); break;
    default: plot = chart->AddPlot(vtkChart::POINTS); break;
    }
    plot->SetInputData(table, 0, 1);
    plot->SetColor(col[0], col[1], col[2], 255);
    plot->SetWidth(2.0);
    plot->SetLabel(s.name);
    if (auto* pts = vtkPlotPoints::SafeDownCast(plot); pts && spec.type == ChartType::Scatter)
      pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    // Error bars: one short vertical line per point, in the series' colour.
    for (std::size_t i = 0; i < s.yError.size(); ++i) {
      ChartSeries bar;
      bar.x = {s.x[i], s.x[i]};
      bar.y = {s.y[i] - s.yError[i], s.y[i] + s.yError[i]};
      vtkPlot* e = chart->AddPlot(vtkChart::LINE);
      e->SetInputData(seriesTable(bar), 0, 1);
      e->SetColor(col[0], col[1], col[2], 255);
      e->SetWidth(1.0);
      e->SetLegendVisibility(false);
    }
  }
  if (spec.type == ChartType::Bar && !spec.categories.empty()) {
    vtkNew<vtkDoubleArray> pos;
    vtkNew<vtkStringArray> text;
    for (std::size_t i = 0; i < spec.categories.size(); ++i) {
      pos->InsertNextValue(static_cast<double>(i));
      text->InsertNextValue(spec.categories[i]);
    }
    vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
    x->SetCustomTickPositions(pos, text);
    x->SetBehavior(vtkAxis::FIXED);
    x->SetRange(-0.7, static_cast<double>(spec.categories.size()) - 0.3);
    chart->SetBarWidthFraction(0.8f);
    vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
    double hi = 0;
    for (const auto& s : spec.series)
      for (double v : s.y) hi = std::max(hi, v);
    if (spec.stacked)
      for (std::size_t i = 0; i < spec.series.front().y.size(); ++i) {
        double sum = 0;
        for (const auto& s : spec.series) sum += i < s.y.size() ? s.y[i] : 0.0;
        hi = std::max(hi, sum);
      }
    if (!spec.logY) {
      // Head room above the tallest bar for the legend (drawn inside the plot, top right): about a
      // line of the plot's height per series, so that it does not cover the bars.
      const bool legend = spec.series.size() > 1 || spec.stacked;
      const double room = legend ? 1.15 + 0.045 * static_cast<double>(spec.series.size()) : 1.1;
      y->SetBehavior(vtkAxis::FIXED);
      y->SetRange(0, hi > 0 ? hi * room : 1.0);
    }
  }
  return chart;
}

void renderChartPng(const ChartSpec& spec, const std::string& path, int width, int height) {
  requireDisplay("chart rendering");
  vtkSmartPointer<vtkChartXY> chart = makeChart(spec);
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetScene()->AddItem(chart);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->WriteToMemoryOn();
  png->Write();
  vtkUnsignedCharArray* bytes = png->GetResult();
  if (!bytes || bytes->GetNumberOfTuples() == 0) throw Error(ErrorCode::IoError, "cannot encode chart " + path);
  atomicWriteFile(path, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                    static_cast<std::size_t>(bytes->GetNumberOfTuples())));
  view->GetRenderWindow()->Finalize();
}

ChartSpec barChartFromTable(const ResultsTable& table, const std::string& categoryColumn,
                            const std::string& seriesColumn, const std::string& valueColumn, const std::string& title) {
  ChartSpec spec;
  spec.type = ChartType::Bar;
  spec.title = title;
  spec.xLabel = categoryColumn;
  const auto& vcol = table.columns[static_cast<std::size_t>(table.columnIndex(valueColumn))];
  spec.yLabel = valueColumn + (vcol.unit.empty() ? "" : " (" + vcol.unit + ")");
  std::vector<std::string> seriesNames;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string c = cellToString(table.at(r, categoryColumn));
    if (std::find(spec.categories.begin(), spec.categories.end(), c) == spec.categories.end()) spec.categories.push_back(c);
    const std::string s = seriesColumn.empty() ? valueColumn : cellToString(table.at(r, seriesColumn));
    if (std::find(seriesNames.begin(), seriesNames.end(), s) == seriesNames.end()) seriesNames.push_back(s);
  }
  for (const auto& sname : seriesNames) {
    ChartSeries s;
    s.name = sname;
    for (std::size_t ci = 0; ci < spec.categories.size(); ++ci) {
      double v = 0;
      for (std::size_t r = 0; r < table.rows.size(); ++r)
        if (cellToString(table.at(r, categoryColumn)) == spec.categories[ci] &&
            (seriesColumn.empty() || cellToString(table.at(r, seriesColumn)) == sname))
          v = table.number(r, valueColumn);
      s.x.push_back(static_cast<double>(ci));
      s.y.push_back(v);
    }
    spec.series.push_back(s);
  }
  return spec;
}

} // namespace sb
