// The Hybrid workspace's controller (hybrid_controller.h).
#include "workbench/app/hybrid_controller.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/sketch.h"
#include "algorithms/detail/detail_transfer.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "evaluation/report.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/interaction_mode.h"
#include "workbench/app/property_panel.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/status_progress.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/app/workspaces.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb::app {

namespace {

QDoubleSpinBox* spin(double lo, double hi, double value, double step, int decimals, const QString& name) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setValue(value);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setObjectName(name);
  return s;
}

QString primitiveLabel(const sb::PrimitiveSpec& p, int i) {
  if (p.type == "cylinder")
    return QObject::tr("%1: cylinder, %2 controls, level %3").arg(i).arg(p.controls.size()).arg(p.subdivisions);
  return QObject::tr("%1: %2 %3 x %4 x %5").arg(i).arg(QString::fromStdString(p.type)).arg(p.size.x(), 0, 'g', 4)
      .arg(p.size.y(), 0, 'g', 4).arg(p.size.z(), 0, 'g', 4);
}

// A base mesh shown in the 3D view (built here, or detailed from one).
bool isBaseMesh(const QString& name) { return name.startsWith("base mesh"); }

} // namespace

// A primitive tool: each stroke in the sketch pane becomes a primitive of its type.
class HybridController::PrimitiveMode : public InteractionMode {
public:
  PrimitiveMode(HybridController* c, QString type) : c_(c), type_(std::move(type)) {}
  QString name() const override { return type_; }
  const QString& type() const { return type_; }
  SketchInput sketchInput() const override { return SketchInput::Strokes; }
  void enter() override { c_->host_.log(QObject::tr("%1 tool: draw a stroke in the sketch pane").arg(type_), false); }
  bool stroke(const sb::Stroke& s) override {
    c_->addPrimitiveFromStroke(type_, sb::strokePolyline(s));
    return true;
  }

private:
  HybridController* c_;
  QString type_;
};

// Edit vertices: a click on the shown mesh picks the vertex the Vertex edit actions move.
class HybridController::VertexEditMode : public InteractionMode {
public:
  explicit VertexEditMode(HybridController* c) : c_(c) {}
  QString name() const override { return QObject::tr("edit vertices"); }
  void enter() override { c_->host_.log(QObject::tr("vertex edit: click the mesh to pick a vertex, then Hybrid > Vertex edit"), false); }
  void surfaceClick(const Eigen::Vector3d& world) override { c_->pickEditVertex(world); }

private:
  HybridController* c_;
};

// Paint detail region: each click on the shown mesh paints a geodesic disk.
class HybridController::PaintMode : public InteractionMode {
public:
  explicit PaintMode(HybridController* c) : c_(c) {}
  QString name() const override { return QObject::tr("paint detail region"); }
  void enter() override { c_->host_.log(QObject::tr("paint: click the mesh; the first click is the relief's centre"), false); }
  void surfaceClick(const Eigen::Vector3d& world) override { c_->paintDetailAt(world); }

private:
  HybridController* c_;
};

HybridController::HybridController(ControllerHost host) : QObject(host.window), host_(std::move(host)) {
  for (const char* type : {"cylinder", "ellipsoid", "box"}) primitiveModes_.push_back(std::make_unique<PrimitiveMode>(this, type));
  vertexEditMode_ = std::make_unique<VertexEditMode>(this);
  paintMode_ = std::make_unique<PaintMode>(this);
  buildDock();
  buildMenu();
  buildSweepPanel();
  connect(host_.doc, &Document::primitivesChanged, this, [this] { refreshPrimitives(); });
  connect(host_.doc, &Document::meshChanged, this, [this](bool) {
    editVertex_ = -1;
    paintSeed_ = -1;
    painted_.clear();
    refreshPrimitiveMeshes();
    refreshMarkers();
  });
}

HybridController::~HybridController() = default; // the window turns every mode off before its controllers go

void HybridController::buildDock() {
  // The dock: primitives, new-stroke radius, section editing, vertex edits, SFS and painting.
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  primitiveList_ = new QListWidget;
  primitiveList_->setObjectName("primitiveList");
  primitiveList_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  layout->addWidget(primitiveList_);
  auto* form = new QFormLayout;
  // The new cylinder's radius and subdivision level: range, default and doc from the cylinder
  // filter's schema (vtkSbGeneralizedCylinder's, `sketchbench filter`'s), not typed again here.
  const sb::ParamSpec& radius = sb::cylinderStrokeSchema().field("Radius").spec;
  const sb::ParamSpec& level = sb::cylinderStrokeSchema().field("Subdivisions").spec;
  const double defaultRadius = std::get<double>(radius.defaultValue);
  primRadius_ = spin(radius.min, radius.max, defaultRadius, 1, 1, "primitiveRadius");
  primRadius_->setToolTip(QString::fromStdString(radius.doc));
  form->addRow(tr("New cylinder radius (px)"), primRadius_);
  primLevel_ = new QSpinBox;
  primLevel_->setRange(static_cast<int>(level.min), static_cast<int>(level.max));
  primLevel_->setValue(static_cast<int>(std::get<long long>(level.defaultValue)));
  primLevel_->setToolTip(QString::fromStdString(level.doc));
  primLevel_->setObjectName("primitiveLevel");
  form->addRow(tr("Subdivision level"), primLevel_);
  auto* sectionScale = spin(0.1, 10, 1.0, 0.1, 2, "sectionScale");
  form->addRow(tr("Scale sections of selected"), sectionScale);
  // One cross-section of the selected cylinder (eq 4.2-4.3): its control point, s_u, s_v and theta.
  auto* sectionControl = new QSpinBox;
  sectionControl->setRange(-1, 63);
  sectionControl->setValue(-1);
  sectionControl->setSpecialValueText(tr("all"));
  sectionControl->setObjectName("sectionControl");
  auto* su = spin(0.01, 1e4, defaultRadius, 1, 2, "sectionSu"); // a section of the default radius to start from
  auto* sv = spin(0.01, 1e4, defaultRadius, 1, 2, "sectionSv");
  auto* theta = spin(-180, 180, 0, 5, 1, "sectionTheta");
  auto* applySection = new QPushButton(tr("Set section"));
  applySection->setObjectName("applySection");
  form->addRow(tr("Section at control (-1: all)"), sectionControl);
  form->addRow(tr("Section s_u / s_v"), [&] {
    auto* w = new QWidget;
    auto* l = new QHBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(su);
    l->addWidget(sv);
    return w;
  }());
  form->addRow(tr("Section rotation theta (deg)"), theta);
  form->addRow(QString(), applySection);
  connect(applySection, &QPushButton::clicked, this, [this, sectionControl, su, sv, theta] {
    const auto sel = selectedPrimitives();
    if (sel.size() != 1) {
      host_.log(tr("Set section: select one generalized cylinder"), true);
      return;
    }
    setPrimitiveSection(sel.front(), sectionControl->value(), Eigen::Vector3d(su->value(), sv->value(), theta->value() * M_PI / 180));
  });
  falloffRadius_ = spin(0.01, 1e4, 30, 1, 2, "falloffRadius");
  form->addRow(tr("Vertex edit falloff radius"), falloffRadius_);
  // The relief's height scale: range, default and doc from the relief mesh's schema (as vtkSbReliefMesh's).
  const sb::ParamSpec& heightScale = sb::reliefMeshSchema().field("HeightScale").spec;
  reliefScale_ = spin(heightScale.min, heightScale.max, std::get<double>(heightScale.defaultValue), 0.1, 2, "reliefScale");
  reliefScale_->setToolTip(QString::fromStdString(heightScale.doc));
  form->addRow(tr("Relief height scale"), reliefScale_);
  paintRadius_ = spin(0.01, 1e4, 40, 1, 2, "paintRadius");
  form->addRow(tr("Paint brush radius"), paintRadius_);
  layout->addLayout(form);
  // Shape from shading: the panel generated from its schema, the same
  // parameters (names, defaults, ranges) as the filter and `sketchbench sfs`.
  sfsTable_.addSchema(sb::shapeFromShadingSchema(), &sfsOptions_);
  sfsPanel_ = new PropertyPanel;
  sfsPanel_->setObjectName("sfsProperties");
  sfsPanel_->setTable(&sfsTable_, tr("Shape from shading"));
  connect(sfsPanel_, &PropertyPanel::edited, this, [this](const std::string& name, const sb::PropertyValue& v) {
    guarded(tr("Set %1").arg(QString::fromStdString(name)), [&] { sfsTable_.set(name, v); });
    sfsPanel_->refresh();
  });
  layout->addWidget(sfsPanel_);
  reliefPreview_ = new QLabel(tr("no relief yet: Hybrid > Open photo for relief"));
  reliefPreview_->setObjectName("reliefPreview");
  reliefPreview_->setMinimumHeight(140);
  reliefPreview_->setAlignment(Qt::AlignCenter);
  layout->addWidget(reliefPreview_);
  dock_ = new QDockWidget(tr("Hybrid"), host_.window);
  dock_->setObjectName("hybridDock");
  panel->setObjectName("hybridPanel");
  dock_->setWidget(scrollable(panel));
  connect(primitiveList_, &QListWidget::itemSelectionChanged, this, [this] {
    const auto sel = selectedPrimitives();
    if (sel.size() == 1) {
      const QSignalBlocker block(primLevel_);
      primLevel_->setValue(host_.doc->primitives()[static_cast<std::size_t>(sel.front())].subdivisions);
    }
    refreshPrimitiveMeshes();
    host_.refreshSketchOverlay();
  });
  connect(primLevel_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int level) {
    for (int i : selectedPrimitives()) setPrimitiveSubdivisions(i, level);
  });
  connect(sectionScale, &QDoubleSpinBox::editingFinished, this, [this, sectionScale] {
    const double s = sectionScale->value();
    if (s == 1.0) return;
    for (int i : selectedPrimitives()) {
      const auto& p = host_.doc->primitives()[static_cast<std::size_t>(i)];
      if (p.type != "cylinder") continue;
      for (int k = 0; k < static_cast<int>(p.sections.size()); ++k) {
        const Eigen::Vector3d v = host_.doc->primitives()[static_cast<std::size_t>(i)].sections[static_cast<std::size_t>(k)];
        setPrimitiveSection(i, k, Eigen::Vector3d(v.x() * s, v.y() * s, v.z()));
      }
    }
    const QSignalBlocker block(sectionScale);
    sectionScale->setValue(1.0);
  });
}

void HybridController::buildMenu() {
  QMenu* hybrid = menu_ = new QMenu(tr("&Hybrid"), host_.window);
  QMenu* tools = hybrid->addMenu(tr("Primitive tool"));
  noPrimitiveTool_ = tools->addAction(tr("None (strokes are sketch strokes)"));
  noPrimitiveTool_->setCheckable(true);
  noPrimitiveTool_->setChecked(true);
  connect(noPrimitiveTool_, &QAction::triggered, this, [this] {
    setPrimitiveTool(QString());
    const QSignalBlocker block(noPrimitiveTool_);
    noPrimitiveTool_->setChecked(true);
  });
  const QString labels[] = {tr("Generalized cylinder"), tr("Ellipsoid"), tr("Box")};
  for (std::size_t i = 0; i < primitiveModes_.size(); ++i) {
    QAction* a = tools->addAction(labels[i]);
    a->setData(primitiveModes_[i]->type());
    host_.modes->bind(a, primitiveModes_[i].get());
  }
  // "None" is checked while no primitive tool is on.
  connect(host_.modes, &ModeSwitch::changed, this, [this] {
    const QSignalBlocker block(noPrimitiveTool_);
    noPrimitiveTool_->setChecked(primitiveTool().isEmpty());
  });
  hybrid->addAction(tr("Mirror selected primitives"), this, [this] { mirrorSelectedPrimitives(); });
  hybrid->addAction(tr("Delete selected primitives"), this, [this] { deleteSelectedPrimitives(); });
  QMenu* transform = hybrid->addMenu(tr("Transform selected"));
  transform->addAction(tr("Move left"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d(-10, 0, 0)); });
  transform->addAction(tr("Move right"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d(10, 0, 0)); });
  transform->addAction(tr("Move up"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d(0, 10, 0)); });
  transform->addAction(tr("Move down"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d(0, -10, 0)); });
  transform->addAction(tr("Move towards the viewer"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d(0, 0, 10)); });
  transform->addAction(tr("Move away"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d(0, 0, -10)); });
  transform->addAction(tr("Grow (x 1.1)"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d::Zero(), 1.1); });
  transform->addAction(tr("Shrink (x 0.9)"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d::Zero(), 1 / 1.1); });
  transform->addAction(tr("Rotate 15 degrees"), this, [this] { transformSelectedPrimitives(Eigen::Vector3d::Zero(), 1.0, 15); });
  hybrid->addAction(tr("Build base mesh (union)"), this, [this] { buildBaseMesh(); });
  hybrid->addSeparator();
  host_.modes->bind(hybrid->addAction(tr("Edit vertices (click the mesh)")), vertexEditMode_.get());
  QMenu* edits = hybrid->addMenu(tr("Vertex edit"));
  const auto normalEdit = [this](double sign) {
    guarded(tr("Edit vertices"), [&] {
      if (editVertex_ < 0) throw sb::Error(sb::ErrorCode::InvalidArgument, "pick a vertex first (Hybrid > Edit vertices, then click the mesh)");
      const sb::TriMesh m = host_.doc->displayedTriMesh();
      const Eigen::Vector3d n = sb::vertexNormals(m).row(editVertex_).transpose();
      sb::FalloffTransform t;
      t.translation = sign * 0.25 * falloffRadius_->value() * n;
      if (!editVertices(t)) throw sb::Error(sb::ErrorCode::Internal, "the edit failed");
    });
  };
  edits->addAction(tr("Pull out"), this, [normalEdit] { normalEdit(1); });
  edits->addAction(tr("Push in"), this, [normalEdit] { normalEdit(-1); });
  edits->addAction(tr("Grow"), this, [this] {
    sb::FalloffTransform t;
    t.scale = 1.2;
    editVertices(t);
  });
  edits->addAction(tr("Shrink"), this, [this] {
    sb::FalloffTransform t;
    t.scale = 1 / 1.2;
    editVertices(t);
  });
  edits->addAction(tr("Twist (20 degrees about the view axis)"), this, [this] {
    sb::FalloffTransform t;
    t.angleRad = 20 * M_PI / 180;
    editVertices(t);
  });
  hybrid->addSeparator();
  hybrid->addAction(tr("Open photo for relief..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(host_.window, tr("Photo for the relief"), QString(), tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.pgm *.bmp *.gif)"));
    if (!path.isEmpty() && openReliefPhoto(path)) computeRelief();
  });
  hybrid->addAction(tr("Compute relief"), this, [this] { computeRelief(); });
  host_.modes->bind(hybrid->addAction(tr("Paint detail region (click the mesh)")), paintMode_.get());
  hybrid->addAction(tr("Clear painted region"), this, [this] { clearPaint(); });
  hybrid->addAction(tr("Transfer detail"), this, [this] { transferDetail(); });
}

void HybridController::buildSweepPanel() {
  // The SFS parameter sweeps panel, beside the other evaluation panels.
  auto* sweep = new QWidget;
  auto* sl = new QVBoxLayout(sweep);
  auto* row = new QHBoxLayout;
  sweepChoice_ = new QComboBox;
  sweepChoice_->addItems({"mu", "iterations", "omega", "light", "noise"});
  sweepChoice_->setObjectName("sweepChoice");
  auto* run = new QPushButton(tr("Run sweep"));
  run->setObjectName("runSweep");
  row->addWidget(new QLabel(tr("Sweep on the sphere:")));
  row->addWidget(sweepChoice_);
  row->addWidget(run);
  row->addStretch();
  sl->addLayout(row);
  sweepChart_ = new ChartView;
  sweepChart_->setObjectName("sweepChart");
  sl->addWidget(sweepChart_, 3);
  sweepTable_ = new QTableWidget;
  sweepTable_->setObjectName("sweepTable");
  sweepTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  sl->addWidget(sweepTable_, 2);
  host_.evaluation->addTab(sweep, tr("SFS parameter sweeps"));
  connect(run, &QPushButton::clicked, this, [this] { runSfsSweep(sweepChoice_->currentText()); });
}

void HybridController::setPrimitiveTool(const QString& type) {
  if (type.isEmpty()) {
    for (const auto& m : primitiveModes_) host_.modes->release(m.get());
    return;
  }
  for (const auto& m : primitiveModes_)
    if (m->type() == type) return host_.modes->set(m.get());
  host_.log(tr("no primitive tool '%1' (cylinder, ellipsoid or box)").arg(type), true);
}

QString HybridController::primitiveTool() const {
  for (const auto& m : primitiveModes_)
    if (host_.modes->isOn(m.get())) return m->type();
  return {};
}

bool HybridController::addPrimitiveFromStroke(const QString& type, const sb::Polyline2& strokePx) {
  return guarded(tr("Add %1").arg(type), [&] {
    std::vector<int> joined;
    const sb::PrimitiveSpec p = sb::drawnPrimitive(type.toStdString(), strokePx, primRadius_->value(), primLevel_->value(), host_.doc->primitives(), &joined);
    std::vector<sb::PrimitiveSpec> all = host_.doc->primitives();
    all.push_back(p);
    host_.undo->push(new SetPrimitivesCommand(host_.doc, all, tr("Add %1").arg(type)));
    QStringList to;
    for (int j : joined) to << QString::number(j);
    log(joined.empty() ? tr("added %1 %2").arg(type).arg(all.size() - 1)
                       : tr("added %1 %2, connected to %3").arg(type).arg(all.size() - 1).arg(to.join(", ")));
  });
}

std::vector<int> HybridController::selectedPrimitives() const {
  std::vector<int> out;
  for (int i = 0; i < primitiveList_->count(); ++i)
    if (primitiveList_->item(i)->isSelected()) out.push_back(i);
  return out;
}

void HybridController::selectPrimitives(const std::vector<int>& primitives) {
  const QSignalBlocker block(primitiveList_);
  for (int i = 0; i < primitiveList_->count(); ++i)
    primitiveList_->item(i)->setSelected(std::find(primitives.begin(), primitives.end(), i) != primitives.end());
  refreshPrimitiveMeshes();
  host_.refreshSketchOverlay();
}

bool HybridController::mirrorSelectedPrimitives() {
  return guarded(tr("Mirror primitives"), [&] {
    const auto sel = selectedPrimitives();
    if (sel.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "select the primitives to mirror");
    const auto& prims = host_.doc->primitives();
    const int plane = sb::mirrorPlanePrimitive(prims, sel);
    const double x = sb::primitiveCentre(prims[static_cast<std::size_t>(plane)]).x();
    std::vector<sb::PrimitiveSpec> all = prims;
    for (int i : sel) all.push_back(sb::mirrorPrimitive(prims[static_cast<std::size_t>(i)], x));
    host_.undo->push(new SetPrimitivesCommand(host_.doc, all, tr("Mirror %1 primitives").arg(sel.size())));
    log(tr("mirrored %1 primitives across x = %2 (the symmetry plane of primitive %3)").arg(sel.size()).arg(x).arg(plane));
  });
}

bool HybridController::deleteSelectedPrimitives() {
  return guarded(tr("Delete primitives"), [&] {
    const auto sel = selectedPrimitives();
    if (sel.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "select the primitives to delete");
    std::vector<sb::PrimitiveSpec> kept;
    for (int i = 0; i < static_cast<int>(host_.doc->primitives().size()); ++i)
      if (std::find(sel.begin(), sel.end(), i) == sel.end()) kept.push_back(host_.doc->primitives()[static_cast<std::size_t>(i)]);
    host_.undo->push(new SetPrimitivesCommand(host_.doc, kept, tr("Delete %1 primitives").arg(sel.size())));
  });
}

bool HybridController::transformSelectedPrimitives(const Eigen::Vector3d& translation, double scale, double angleDeg) {
  return guarded(tr("Transform primitives"), [&] {
    const auto sel = selectedPrimitives();
    if (sel.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "select the primitives to transform");
    std::vector<sb::PrimitiveSpec> all = host_.doc->primitives();
    for (int i : sel) {
      sb::PrimitiveSpec& p = all[static_cast<std::size_t>(i)];
      if (angleDeg != 0) sb::rotatePrimitive(p, Eigen::AngleAxisd(angleDeg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix());
      if (scale != 1) sb::scalePrimitive(p, scale);
      sb::translatePrimitive(p, translation);
      (void)sb::primitiveMesh(p);
    }
    host_.undo->push(new SetPrimitivesCommand(host_.doc, all, tr("Transform %1 primitives").arg(sel.size())));
    selectPrimitives(sel);
  });
}

bool HybridController::setPrimitiveSection(int primitive, int control, const Eigen::Vector3d& s) {
  return guarded(tr("Set section"), [&] {
    std::vector<sb::PrimitiveSpec> all = host_.doc->primitives();
    if (primitive < 0 || primitive >= static_cast<int>(all.size())) throw sb::Error(sb::ErrorCode::InvalidArgument, "no such primitive");
    sb::setPrimitiveSection(all[static_cast<std::size_t>(primitive)], control, s);
    const auto sel = selectedPrimitives();
    host_.undo->push(new SetPrimitivesCommand(host_.doc, all, tr("Section of primitive %1").arg(primitive)));
    selectPrimitives(sel);
  });
}

bool HybridController::setPrimitiveSubdivisions(int primitive, int level) {
  return guarded(tr("Set subdivision level"), [&] {
    std::vector<sb::PrimitiveSpec> all = host_.doc->primitives();
    if (primitive < 0 || primitive >= static_cast<int>(all.size())) throw sb::Error(sb::ErrorCode::InvalidArgument, "no such primitive");
    all[static_cast<std::size_t>(primitive)].subdivisions = level;
    (void)sb::primitiveMesh(all[static_cast<std::size_t>(primitive)]);
    const auto sel = selectedPrimitives();
    host_.undo->push(new SetPrimitivesCommand(host_.doc, all, tr("Subdivision level %1").arg(level)));
    selectPrimitives(sel);
  });
}

bool HybridController::buildBaseMesh() {
  return guarded(tr("Build base mesh"), [&] {
    const StatusProgress::Task task = host_.progress->begin(tr("Building the base mesh"));
    const sb::BaseMeshResult b = sb::baseMesh(host_.doc->primitives(), task.progress());
    host_.undo->push(new ReplaceMeshCommand(host_.doc, b.mesh, "base mesh", QString(), true, tr("Build base mesh")));
    vtkCamera* cam = host_.view->renderer()->GetActiveCamera(); // the front view the primitives were drawn in
    cam->SetPosition(0, 0, 1);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    host_.view->renderer()->ResetCamera();
    host_.view->update();
    log(tr("base mesh: the union of %1 primitives, %2 triangles, in %3 ms%4")
            .arg(host_.doc->primitives().size()).arg(b.mesh.faceCount()).arg(b.ms, 0, 'f', 1)
            .arg(b.perturbed ? tr(" (%1 unions retried with a 1e-5 rad turn)").arg(b.perturbed) : QString()));
  });
}

int HybridController::nearestShownVertex(const Eigen::Vector3d& world) const {
  const sb::TriMesh& m = host_.doc->sourceMesh();
  if (m.vertexCount() == 0) return -1;
  int best = 0;
  (m.V.rowwise() - world.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

void HybridController::setVertexEditMode(bool on) {
  if (on) host_.modes->set(vertexEditMode_.get());
  else host_.modes->release(vertexEditMode_.get());
}

bool HybridController::pickEditVertex(const Eigen::Vector3d& world) {
  return guarded(tr("Pick vertex"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no mesh to edit");
    editVertex_ = nearestShownVertex(world);
    refreshMarkers();
    log(tr("vertex %1 picked").arg(editVertex_));
  });
}

bool HybridController::editVertices(const sb::FalloffTransform& transform) {
  return guarded(tr("Edit vertices"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no mesh to edit");
    if (editVertex_ < 0) throw sb::Error(sb::ErrorCode::InvalidArgument, "pick a vertex first (Hybrid > Edit vertices, then click the mesh)");
    const int vertex = editVertex_;
    std::vector<double> w;
    const sb::TriMesh out = sb::falloffEdit(host_.doc->sourceMesh(), vertex, falloffRadius_->value(), transform, &w);
    const long moved = std::count_if(w.begin(), w.end(), [](double x) { return x > 0; });
    host_.undo->push(new ReplaceMeshCommand(host_.doc, out, host_.doc->meshName(), host_.doc->meshPath(), false, tr("Edit vertices")));
    editVertex_ = vertex; // the mesh keeps its vertices: keep editing the same one
    refreshMarkers();
    log(tr("moved %1 vertices around vertex %2").arg(moved).arg(vertex));
  });
}

bool HybridController::openReliefPhoto(const QString& path) {
  return guarded(tr("Open photo %1").arg(path), [&] {
    const cv::Mat img = sb::readImage(path.toStdString(), sb::ImageReadMode::Gray8);
    if (cv::countNonZero(img) == 0) throw sb::Error(sb::ErrorCode::InvalidArgument, path.toStdString() + ": the photo is black (no object pixels)");
    photo_ = img;
    log(tr("photo %1: %2 x %3").arg(path).arg(img.cols).arg(img.rows));
  });
}

bool HybridController::setReliefPhoto(const cv::Mat& gray8, const QString& label) {
  return guarded(tr("Open photo %1").arg(label), [&] {
    if (gray8.empty() || gray8.type() != CV_8U) throw sb::Error(sb::ErrorCode::InvalidArgument, label.toStdString() + ": an 8-bit grey photo is needed");
    if (cv::countNonZero(gray8) == 0) throw sb::Error(sb::ErrorCode::InvalidArgument, label.toStdString() + ": the photo is black (no object pixels)");
    photo_ = gray8.clone();
    log(tr("photo %1: %2 x %3").arg(label).arg(gray8.cols).arg(gray8.rows));
  });
}

void HybridController::setPrimitiveToolSettings(double radiusPx, int level) {
  primRadius_->setValue(radiusPx);
  const QSignalBlocker block(primLevel_); // the level of new primitives, not of the selected ones
  primLevel_->setValue(level);
}

void HybridController::setPaintRadius(double radius) { paintRadius_->setValue(radius); }

void HybridController::setReliefHeightScale(double scale) { reliefScale_->setValue(scale); }

void HybridController::setSfsOptions(const sb::ShapeFromShadingOptions& options) {
  sfsOptions_ = options;
  sfsPanel_->refresh();
}

bool HybridController::computeRelief() {
  return guarded(tr("Compute relief"), [&] {
    if (photo_.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "open a photo first (Hybrid > Open photo for relief)");
    cv::Mat image;
    photo_.convertTo(image, CV_64F, 1.0 / 255);
    const cv::Mat mask = photo_ > 0;
    const StatusProgress::Task task = host_.progress->begin(tr("Computing the relief"));
    const sb::SfsResult r = sb::shapeFromShading(image, mask, sfsOptions_, task.progress());
    relief_ = sb::reliefMesh(r.height, mask, reliefScale_->value());
    const cv::Mat g = sb::heightPreview(r.height, mask);
    const QImage img(g.data, g.cols, g.rows, static_cast<int>(g.step), QImage::Format_Grayscale8);
    reliefPreview_->setPixmap(QPixmap::fromImage(img.copy()).scaled(200, 200, Qt::KeepAspectRatio, Qt::FastTransformation));
    log(tr("relief (%1): %2 x %3 px, %4 triangles, energy %5 -> %6, %7 ms")
            .arg(QString::fromStdString(sfsOptions_.method)).arg(photo_.cols).arg(photo_.rows).arg(relief_.faceCount())
            .arg(r.energy.front(), 0, 'g', 4).arg(r.energy.back(), 0, 'g', 4).arg(r.ms, 0, 'f', 1));
  });
}

void HybridController::setPaintMode(bool on) {
  if (on) host_.modes->set(paintMode_.get());
  else host_.modes->release(paintMode_.get());
}

bool HybridController::paintDetailAt(const Eigen::Vector3d& world) {
  return guarded(tr("Paint region"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no mesh to paint");
    const sb::TriMesh& m = host_.doc->sourceMesh();
    const int v = nearestShownVertex(world);
    if (static_cast<int>(painted_.size()) != m.vertexCount()) painted_.assign(m.vertexCount(), 0);
    if (paintSeed_ < 0) paintSeed_ = v;
    for (int u : sb::geodesicRegion(m, {v}, paintRadius_->value())) painted_[u] = 1;
    refreshMarkers();
    log(tr("painted %1 vertices (centre: vertex %2)").arg(paintedVertexCount()).arg(paintSeed_));
  });
}

void HybridController::clearPaint() {
  painted_.clear();
  paintSeed_ = -1;
  refreshMarkers();
}

int HybridController::paintedVertexCount() const { return static_cast<int>(std::count(painted_.begin(), painted_.end(), 1)); }

bool HybridController::transferDetail(double radius) {
  return guarded(tr("Transfer detail"), [&] {
    if (relief_.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "compute a relief first (Hybrid > Open photo for relief)");
    if (paintSeed_ < 0 || paintedVertexCount() == 0) throw sb::Error(sb::ErrorCode::InvalidArgument, "paint the region first (Hybrid > Paint detail region)");
    const sb::TriMesh& m = host_.doc->sourceMesh();
    sb::DetailParams p;
    p.seed = paintSeed_;
    p.painted = painted_;
    // The region's radius: the farthest painted vertex from the centre along the mesh (or the caller's).
    p.radius = radius > 0 ? radius : sb::paintedRegionRadius(m, paintSeed_, painted_);
    // The photo upright as the view shows the region: its columns along the view's horizontal.
    vtkCamera* cam = host_.view->renderer()->GetActiveCamera();
    double dir[3], up[3];
    cam->GetDirectionOfProjection(dir);
    cam->GetViewUp(up);
    p.tangent = Eigen::Vector3d(dir[0], dir[1], dir[2]).cross(Eigen::Vector3d(up[0], up[1], up[2]));
    const sb::DetailResult out = sb::transferDetail(m, relief_, p);
    const QString name = isBaseMesh(host_.doc->meshName()) && !host_.doc->meshName().endsWith("(detailed)") ? host_.doc->meshName() + " (detailed)" : host_.doc->meshName();
    host_.undo->push(new ReplaceMeshCommand(host_.doc, out.mesh, name, QString(), false, tr("Transfer detail")));
    log(tr("detail: %1 vertices added by refinement, %2 displaced (max %3), %4 ms")
            .arg(out.addedVertices).arg(out.displaced).arg(out.maxDisplacement, 0, 'g', 4)
            .arg(out.msRefine + out.msMap + out.msDisplace, 0, 'f', 1));
  });
}

bool HybridController::runSfsSweep(const QString& sweep) {
  return guarded(tr("SFS sweep"), [&] {
    const QStringList known = {"mu", "iterations", "omega", "light", "noise"};
    if (!known.contains(sweep))
      throw sb::Error(sb::ErrorCode::InvalidArgument, "unknown sweep '" + sweep.toStdString() + "' (mu, iterations, omega, light, noise)");
    const StatusProgress::Task task = host_.progress->begin(tr("Running the SFS sweeps"));
    sb::ReportContext ctx;
    ctx.quick = true;
    ctx.command = "workbench: SFS parameter sweeps";
    ctx.progress = task.progress();
    const sb::SectionResult r = sb::sfsSection(ctx);
    const std::string file = "sfs_sweep_" + sweep.toStdString() + ".png", table = "sweep_" + sweep.toStdString();
    for (const auto& c : r.charts)
      if (c.file == file) sweepChart_->setChart(c.spec);
    for (const auto& t : r.tables)
      if (t.name == table) fillResultsTable(sweepTable_, t);
    host_.showEvaluationPanel(sweepChart_);
    log(tr("SFS sweep of %1 done").arg(sweep));
  });
}

void HybridController::appendOverlay(std::vector<sb::Polyline2>& lines) const {
  for (const auto& p : host_.doc->primitives()) {
    try {
      lines.push_back(sb::primitiveOutlinePx(p));
      if (p.type == "cylinder") { // the spine's control polygon
        sb::Polyline2 spine;
        for (const auto& c : p.controls) spine.points.emplace_back(c.x(), -c.y());
        lines.push_back(spine);
      }
    } catch (const sb::Error&) {
      // a primitive that cannot be built has no outline; the log said why when it was made
    }
  }
}

void HybridController::refreshPrimitiveList() {
  const auto sel = selectedPrimitives();
  const QSignalBlocker block(primitiveList_);
  primitiveList_->clear();
  for (int i = 0; i < static_cast<int>(host_.doc->primitives().size()); ++i) {
    primitiveList_->addItem(primitiveLabel(host_.doc->primitives()[static_cast<std::size_t>(i)], i));
    if (std::find(sel.begin(), sel.end(), i) != sel.end()) primitiveList_->item(i)->setSelected(true);
  }
}

void HybridController::refreshPrimitiveMeshes() {
  if (!primitiveActor_) primitiveActor_ = host_.addSceneActor(0.62, 0.80, 0.62);
  if (!selectedPrimitiveActor_) selectedPrimitiveActor_ = host_.addSceneActor(0.98, 0.62, 0.25);
  // The primitives stand in for the shown mesh until it is their base mesh.
  const bool show = !host_.doc->primitives().empty() && !isBaseMesh(host_.doc->meshName());
  std::vector<sb::TriMesh> plain, selected;
  if (show) {
    const auto sel = selectedPrimitives();
    for (int i = 0; i < static_cast<int>(host_.doc->primitives().size()); ++i) {
      try {
        (std::find(sel.begin(), sel.end(), i) != sel.end() ? selected : plain).push_back(sb::primitiveMesh(host_.doc->primitives()[static_cast<std::size_t>(i)]));
      } catch (const sb::Error&) {
        // not buildable: left out of the view
      }
    }
  }
  vtkPolyDataMapper::SafeDownCast(primitiveActor_->GetMapper())->SetInputData(sb::toPolyData(concatenateMeshes(plain)));
  vtkPolyDataMapper::SafeDownCast(selectedPrimitiveActor_->GetMapper())->SetInputData(sb::toPolyData(concatenateMeshes(selected)));
  primitiveActor_->SetVisibility(!plain.empty());
  selectedPrimitiveActor_->SetVisibility(!selected.empty());
  if (show) host_.meshActor->VisibilityOff();
  else host_.meshActor->SetVisibility(host_.doc->hasMesh());
  host_.view->renderer()->ResetCameraClippingRange();
  host_.view->update();
}

void HybridController::refreshMarkers() {
  if (!markerActor_) {
    markerActor_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> m;
    markerActor_->SetMapper(m);
    markerActor_->GetProperty()->SetRepresentationToPoints();
    markerActor_->GetProperty()->SetPointSize(5);
    markerActor_->GetProperty()->SetColor(0.85, 0.2, 0.6);
    markerActor_->GetProperty()->LightingOff();
    host_.view->renderer()->AddActor(markerActor_);
  }
  const sb::TriMesh& m = host_.doc->sourceMesh();
  std::vector<int> ids;
  for (int v = 0; v < static_cast<int>(painted_.size()) && v < m.vertexCount(); ++v)
    if (painted_[v]) ids.push_back(v);
  if (editVertex_ >= 0 && editVertex_ < m.vertexCount()) ids.push_back(editVertex_);
  sb::TriMesh pts;
  pts.V.resize(static_cast<int>(ids.size()), 3);
  for (std::size_t k = 0; k < ids.size(); ++k) pts.V.row(static_cast<int>(k)) = m.V.row(ids[k]);
  vtkSmartPointer<vtkPolyData> pd = sb::toPolyData(pts);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType k = 0; k < static_cast<vtkIdType>(ids.size()); ++k) verts->InsertNextCell(1, &k);
  pd->SetVerts(verts);
  vtkPolyDataMapper::SafeDownCast(markerActor_->GetMapper())->SetInputData(pd);
  markerActor_->SetVisibility(!ids.empty());
  host_.view->update();
}

void HybridController::refreshPrimitives() {
  refreshPrimitiveList();
  refreshPrimitiveMeshes();
  host_.refreshSketchOverlay();
  if (!host_.doc->primitives().empty() && !primitivesFramed_) { // frame the scene on the first primitive
    primitivesFramed_ = true;
    vtkCamera* cam = host_.view->renderer()->GetActiveCamera();
    cam->SetPosition(0, 0, 1);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    host_.view->renderer()->ResetCamera();
  }
  if (host_.doc->primitives().empty()) primitivesFramed_ = false;
}

} // namespace sb::app
