#pragma once
// The Hybrid workspace's controller (thesis chapter 4, the workflow of
// Figs. 51-55): the Hybrid dock and menu, the SFS parameter sweeps panel of
// the Evaluation dock, and three interaction modes. With a primitive tool on,
// a stroke in the sketch pane adds a generalized cylinder along it (the dock's
// radius and level), or the ellipsoid / box of its bounding box; a cylinder
// whose end touches another primitive is connected to it. The primitives are
// mirrored, transformed and re-sectioned from the dock, united into one
// watertight base mesh, edited vertex by vertex with a smooth falloff (Edit
// vertices mode: a click picks the vertex), and detailed with a relief
// computed from a photo by shape from shading and transferred onto a region
// painted on the mesh (Paint mode). Every change is an undo command, and the
// primitives are saved in the project.
#include <functional>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>
#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include <opencv2/core.hpp>

#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/primitives/primitive_editing.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/app/controller_host.h"
#include "workbench/filters/property_table.h"

class QAction;
class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QMenu;
class QSpinBox;
class QTableWidget;

namespace sb::app {

class ChartView;
class InteractionMode;
class PropertyPanel;

class HybridController : public QObject {
  Q_OBJECT
public:
  explicit HybridController(ControllerHost host);
  ~HybridController() override;

  QDockWidget* dock() const { return dock_; }
  QMenu* menu() const { return menu_; }
  // The primitives' outlines and cylinder spines, drawn over the sketch.
  void appendOverlay(std::vector<sb::Polyline2>& lines) const;

  // Primitive tools: "" (none: strokes are sketch strokes), "cylinder", "ellipsoid" or "box".
  void setPrimitiveTool(const QString& type);
  QString primitiveTool() const;
  bool addPrimitiveFromStroke(const QString& type, const sb::Polyline2& strokePx);
  std::vector<int> selectedPrimitives() const;
  void selectPrimitives(const std::vector<int>& primitives);
  QListWidget* primitiveList() const { return primitiveList_; }
  bool mirrorSelectedPrimitives(); // across the symmetry plane (x of the centre) of the first unselected primitive
  bool deleteSelectedPrimitives();
  bool transformSelectedPrimitives(const Eigen::Vector3d& translation, double scale = 1.0, double angleDeg = 0.0);
  bool setPrimitiveSection(int primitive, int control, const Eigen::Vector3d& suSvTheta); // control -1: every section
  bool setPrimitiveSubdivisions(int primitive, int level);
  bool buildBaseMesh();
  // Vertex manipulation (4.3.1.4): with Edit vertices on, a click on the shown
  // mesh picks the vertex; the edits move its neighbourhood within the dock's
  // falloff radius. Each edit is one undo step.
  void setVertexEditMode(bool on);
  bool pickEditVertex(const Eigen::Vector3d& world);
  int editVertex() const { return editVertex_; }
  bool editVertices(const sb::FalloffTransform& transform);
  // Detail (4.3.2): a photo's relief by shape from shading (the dock's method
  // and parameters), previewed; painted regions of the shown mesh (clicks in
  // Paint mode: geodesic disks of the dock's radius, the first click the
  // relief's centre) receive it by detail transfer.
  bool openReliefPhoto(const QString& path);
  bool setReliefPhoto(const cv::Mat& gray8, const QString& label); // a photo already read (8-bit grey, black the background)
  // The dock's tool settings, as a user sets them before a stroke or a click.
  void setPrimitiveToolSettings(double radiusPx, int level);
  void setPaintRadius(double radius);
  void setReliefHeightScale(double scale);
  void setSfsOptions(const sb::ShapeFromShadingOptions& options); // the dock's shape-from-shading panel
  const sb::ShapeFromShadingOptions& sfsOptions() const { return sfsOptions_; }
  sb::PropertyTable& sfsProperties() { return sfsTable_; }
  bool computeRelief();
  const sb::TriMesh& reliefMesh() const { return relief_; }
  QLabel* reliefPreview() const { return reliefPreview_; }
  void setPaintMode(bool on);
  bool paintDetailAt(const Eigen::Vector3d& world);
  void clearPaint();
  int paintedVertexCount() const;
  bool transferDetail(double radius = 0); // radius <= 0: the painted region's (paintedRegionRadius)
  // The SFS parameter sweeps panel (Evaluation tab): "mu", "iterations", "omega", "light" or "noise".
  bool runSfsSweep(const QString& sweep);
  ChartView* sweepChart() const { return sweepChart_; }

private:
  ControllerHost host_;
  bool guarded(const QString& what, const std::function<void()>& fn) const { return host_.guarded(what, fn); }
  void log(const QString& text, bool error = false) const { host_.log(text, error); }
  class PrimitiveMode;
  class VertexEditMode;
  class PaintMode;
  std::vector<std::unique_ptr<PrimitiveMode>> primitiveModes_; // cylinder, ellipsoid, box
  std::unique_ptr<VertexEditMode> vertexEditMode_;
  std::unique_ptr<PaintMode> paintMode_;
  QAction* noPrimitiveTool_ = nullptr;

  void buildDock();
  void buildMenu();
  void buildSweepPanel();
  void refreshPrimitives();
  void refreshPrimitiveList();
  void refreshPrimitiveMeshes();
  void refreshMarkers();
  int nearestShownVertex(const Eigen::Vector3d& world) const;

  QDockWidget* dock_ = nullptr;
  QMenu* menu_ = nullptr;
  QListWidget* primitiveList_ = nullptr;
  QDoubleSpinBox *primRadius_ = nullptr, *falloffRadius_ = nullptr, *paintRadius_ = nullptr, *reliefScale_ = nullptr;
  QSpinBox* primLevel_ = nullptr;
  QComboBox* sweepChoice_ = nullptr;
  // Shape from shading's parameters, edited in a panel generated from its schema.
  sb::ShapeFromShadingOptions sfsOptions_;
  sb::PropertyTable sfsTable_;
  PropertyPanel* sfsPanel_ = nullptr;
  QLabel* reliefPreview_ = nullptr;
  vtkSmartPointer<vtkActor> primitiveActor_, selectedPrimitiveActor_, markerActor_;
  cv::Mat photo_;
  sb::TriMesh relief_;
  int editVertex_ = -1, paintSeed_ = -1;
  bool primitivesFramed_ = false;
  std::vector<char> painted_;
  ChartView* sweepChart_ = nullptr;
  QTableWidget* sweepTable_ = nullptr;
};

} // namespace sb::app
