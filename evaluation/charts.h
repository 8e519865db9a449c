#pragma once
// Charts, shared by the GUI's evaluation panels and the report: one spec,
// built into a VTK chart (vtkChartXY / vtkChartHistogram2D), shown in a
// context view or rendered offscreen to PNG.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <vtkSmartPointer.h>

class vtkChartXY;

namespace sb {

struct ResultsTable;

enum class ChartType { Line, Bar, Scatter, HeatMap };

struct ChartSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> yError; // Scatter/Line: symmetric error bars (empty = none)
};

struct ChartSpec {
  ChartType type = ChartType::Line;
  std::string title, xLabel, yLabel;
  std::vector<ChartSeries> series;
  std::vector<std::string> categories; // Bar: one label per x = 0, 1, ...
  bool stacked = false;                 // Bar: the series stacked on one another (one bar per x), not side by side
  bool logY = false;
  // HeatMap: values(row, col) drawn as cells, row 0 at the bottom.
  Eigen::MatrixXd heat;
  std::vector<std::string> heatRowLabels, heatColLabels;
};

// Throws sb::Error (InvalidArgument) on inconsistent specs (sizes, no data).
void validateChart(const ChartSpec& spec);
vtkSmartPointer<vtkChartXY> makeChart(const ChartSpec& spec);
// Needs an X display (throws sb::Error NoDisplay otherwise). Atomic write.
void renderChartPng(const ChartSpec& spec, const std::string& path, int width = 900, int height = 520);

// A grouped bar chart: one bar group per distinct value of `categoryColumn`,
// one series per distinct value of `seriesColumn` ("" = one series), heights
// from `valueColumn`.
ChartSpec barChartFromTable(const ResultsTable& table, const std::string& categoryColumn,
                            const std::string& seriesColumn, const std::string& valueColumn, const std::string& title);

} // namespace sb
