#include "workbench/app/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QInputDialog>
#include <QLineEdit>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QScreen>
#include <QShowEvent>
#include <QTabBar>
#include <QToolButton>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUndoView>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/silhouette.h"
#include "algorithms/core/error.h"
#include "algorithms/core/session.h"
#include "algorithms/core/timer.h"
#include "algorithms/correspondence/guided_contour.h"
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/skeleton/joint_pairing.h"
#include "algorithms/skeleton/skin_weights.h"
#include "datasets/dataset_paths.h"
#include "datasets/makehuman.h"
#include "datasets/rig_cache.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "evaluation/modelling_metrics.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "workbench/filters/offscreen_renderer.h"
#include <opencv2/imgproc.hpp>
#include <QDialog>
#include <QScreen>
#include <QScrollArea>
#include <QVBoxLayout>
#include <QLabel>
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/template_pipeline.h"
#include "workbench/filters/vtkSbModelFromSketch.h"
#include "workbench/filters/vtkSbHandleDeform.h"
#include <QApplication>
#include <Eigen/Geometry>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <QMouseEvent>
#include <vtkTransform.h>
#include "evaluation/mesh_quality.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/boxes_controller.h"
#include "workbench/app/hybrid_controller.h"
#include "workbench/app/interaction_mode.h"
#include "workbench/app/pipeline_controller.h"
#include "workbench/app/retrieval_controller.h"
#include "workbench/app/scenario_player.h"
#include "workbench/app/property_panel.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/app/workspaces.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/vtk_camera.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb::app {

namespace {
// The busy cursor for the duration of a scope (restored on every exit, errors included).
struct WaitCursor {
  WaitCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QApplication::restoreOverrideCursor(); }
  WaitCursor(const WaitCursor&) = delete;
  WaitCursor& operator=(const WaitCursor&) = delete;
};
} // namespace

// Template > Draw guided contour on the mesh (3.3.3): a left drag over the
// template in the 3D view (Ctrl+drag still moves LME handles).
class MainWindow::GuidedContourMode : public InteractionMode {
public:
  explicit GuidedContourMode(MainWindow* w) : w_(w) {}
  QString name() const override { return QObject::tr("draw guided contour"); }
  void enter() override { w_->log(QObject::tr("guided contour: left-drag over the template in the 3D view (Ctrl+drag still moves handles)")); }
  void leave() override { drawing_ = false; }
  bool viewMouse(const QMouseEvent& e, const Eigen::Vector2d& px) override {
    if (e.modifiers() & Qt::ControlModifier) return false;
    if (e.type() == QEvent::MouseButtonPress && e.button() == Qt::LeftButton) {
      drawing_ = true;
      stroke_.points = {px};
      return true;
    }
    if (drawing_ && e.type() == QEvent::MouseMove) {
      if ((px - stroke_.points.back()).norm() >= 1.0) stroke_.points.push_back(px);
      return true;
    }
    if (drawing_ && e.type() == QEvent::MouseButtonRelease) {
      drawing_ = false;
      w_->addGuidedContour(stroke_);
      return true;
    }
    return false;
  }

private:
  MainWindow* w_;
  bool drawing_ = false;
  sb::Polyline2 stroke_;
};

// Template > Add anchor pairs (3.3.4) and Pair joints (3.3.5.1): a click in
// the sketch pane, then the matching click in the 3D view.
class MainWindow::PairingMode : public InteractionMode {
public:
  enum class Kind { Anchors, Joints };
  PairingMode(MainWindow* w, Kind kind) : w_(w), kind_(kind) {}
  QString name() const override { return kind_ == Kind::Anchors ? QObject::tr("add anchor pairs") : QObject::tr("pair joints"); }
  SketchInput sketchInput() const override { return SketchInput::Clicks; }
  void enter() override {
    pending_.reset();
    if (kind_ == Kind::Anchors) {
      w_->log(QObject::tr("anchor pairs: click a sketch stroke, then the matching point of its guided contour in the 3D view"));
      return;
    }
    w_->guarded(QObject::tr("Pair joints"), [&] {
      if (!w_->doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
      w_->templateRig();
    });
    w_->log(QObject::tr("joint pairs: click in the sketch where a joint is, then the template joint (a dot) in the 3D view"));
    w_->refreshJointMarkers();
  }
  void leave() override {
    pending_.reset();
    if (kind_ == Kind::Joints) w_->refreshJointMarkers();
  }
  void sketchClick(const Eigen::Vector2d& canvasPx) override {
    pending_ = canvasPx;
    w_->log(kind_ == Kind::Joints ? QObject::tr("joint: now click the template joint (a dot) it pairs with in the 3D view")
                                  : QObject::tr("anchor: now click the matching point of the guided contour in the 3D view"));
  }
  bool viewMouse(const QMouseEvent& e, const Eigen::Vector2d& px) override {
    if (e.type() != QEvent::MouseButtonPress || e.button() != Qt::LeftButton || !pending_) return false;
    if (kind_ == Kind::Anchors) w_->addAnchorPair(*pending_, px);
    else w_->addJointPair(*pending_, px);
    pending_.reset();
    return true;
  }

private:
  MainWindow* w_;
  Kind kind_;
  std::optional<Eigen::Vector2d> pending_; // the sketch point waiting for its 3D click
};

// Not a tool but the 3D view's default: after an LME deformation, Ctrl+drag
// moves the nearest handle's target and re-solves; the release is one undo step.
class MainWindow::HandleDragMode : public InteractionMode {
public:
  explicit HandleDragMode(MainWindow* w) : w_(w) {}
  QString name() const override { return QObject::tr("drag LME handles"); }
  bool viewMouse(const QMouseEvent& e, const Eigen::Vector2d& px) override { return w_->handleDragEvent(e, px); }

private:
  MainWindow* w_;
};

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("SketchBenchMainWindow");
  doc_ = new Document(this);
  undo_ = new QUndoStack(this);

  sketch_ = new SketchPane(doc_);
  sketch_->setObjectName("sketchPane");
  view_ = new VtkViewWidget;
  view_->setObjectName("modelView");
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(sketch_);
  split->addWidget(view_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  setCentralWidget(split);
  progress_ = new StatusProgress([this](bool busy) { lockForTask(busy); }, this);
  statusBar()->addPermanentWidget(progress_);
  modes_ = new ModeSwitch(
      [this](InteractionMode::SketchInput input) {
        // Strokes: the Draw tool; clicks: the Pick tool; else the user's tool, Pick giving way to Draw.
        if (input == InteractionMode::SketchInput::Clicks) sketch_->setTool(SketchPane::Tool::Pick);
        else if (input == InteractionMode::SketchInput::Strokes || sketch_->tool() == SketchPane::Tool::Pick)
          sketch_->setTool(SketchPane::Tool::Draw);
      },
      this);
  guidedContourMode_ = std::make_unique<GuidedContourMode>(this);
  anchorPairMode_ = std::make_unique<PairingMode>(this, PairingMode::Kind::Anchors);
  jointPairMode_ = std::make_unique<PairingMode>(this, PairingMode::Kind::Joints);
  handleDragMode_ = std::make_unique<HandleDragMode>(this);
  modes_->setViewFallback(handleDragMode_.get());

  mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper_->ScalarVisibilityOff();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->SetColor(0.80, 0.74, 0.66);
  actor_->GetProperty()->SetSpecular(0.25);
  actor_->GetProperty()->SetSpecularPower(20);
  actor_->VisibilityOff();
  view_->renderer()->AddActor(actor_);

  buildDocks();
  buildActions();
  buildTemplateDock();
  buildWorkspaces();
  view_->installEventFilter(this);

  connect(sketch_, &SketchPane::strokeDrawn, this, [this](const sb::Stroke& s) { strokeFinished(s); });
  connect(sketch_, &SketchPane::canvasClicked, this, [this](const QPointF& c) { modes_->sketchClick(Eigen::Vector2d(c.x(), c.y())); });
  connect(sketch_, &SketchPane::eraseRequested, this,
          [this](const std::vector<int>& idx) { undo_->push(new EraseStrokesCommand(doc_, idx)); });
  connect(doc_, &Document::meshChanged, this, [this](bool reset) {
    refreshMeshView(reset);
    refreshEvaluation();
    refreshGuides();
  });
  connect(doc_, &Document::guidedCurvesChanged, this, [this] { refreshGuidedCurves(); });
  connect(doc_, &Document::meshChanged, this, [this](bool) {
    if (curveRig_ && curveRig_->weights.rows() != doc_->sourceMesh().vertexCount()) curveRig_.reset();
    refreshJointMarkers();
  });
  connect(doc_, &Document::sketchChanged, this, [this] {
    refreshSketchChart();
    refreshGuides();
  });
  connect(doc_, &Document::projectLoaded, this, [this] {
    pipeline_->refresh();
    refreshTitle();
  });
  connect(undo_, &QUndoStack::indexChanged, this, [this] {
    properties_->refresh();
    pipeline_->refresh();
    refreshTitle();
  });
  connect(undo_, &QUndoStack::cleanChanged, this, [this] { refreshTitle(); });
  connect(undo_, &QUndoStack::indexChanged, this, [this](int index) {
    // Undo or redo moves the shown mesh away from the handle editor's state: end the editing.
    if (index != undo_->count() || index < lastUndoIndex_) dropHandleEditor();
    lastUndoIndex_ = index;
  });
  connect(doc_, &Document::projectLoaded, this, [this] { dropHandleEditor(); });
  connect(view_, &VtkViewWidget::surfaceClicked, this, [this](double x, double y, double z) {
    log(tr("picked surface point (%1, %2, %3)").arg(x, 0, 'g', 5).arg(y, 0, 'g', 5).arg(z, 0, 'g', 5));
    modes_->surfaceClick(Eigen::Vector3d(x, y, z));
  });

  // Periodic autosave (SKETCHBENCH_AUTOSAVE_MS, default one minute) while there are unsaved changes.
  bool ok = false;
  const int ms = qEnvironmentVariableIntValue("SKETCHBENCH_AUTOSAVE_MS", &ok);
  autosave_.setInterval(ok && ms > 0 ? ms : 60000);
  connect(&autosave_, &QTimer::timeout, this, [this] {
    if (!undo_->isClean()) writeAutosave();
  });
  autosave_.start();

  pipeline_->refresh();
  refreshTitle();
  // 1500x950, or most of a larger screen; fitToScreen shrinks it onto a smaller one.
  QSize size(1500, 950);
  if (QScreen* s = screen()) {
    const QSize avail = s->availableGeometry().size();
    size = size.expandedTo(QSize(int(0.85 * avail.width()), int(0.88 * avail.height())));
  }
  resize(size);
  fitToScreen();
}

vtkSmartPointer<vtkActor> MainWindow::addSceneActor(double r, double g, double b) {
  auto a = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> m;
  a->SetMapper(m);
  a->GetProperty()->SetColor(r, g, b);
  a->GetProperty()->SetSpecular(0.2);
  view_->renderer()->AddActor(a);
  return a;
}

MainWindow::~MainWindow() {
  retrieval_->stopLiveRetrieval(); // no live query may call back into a window being destroyed
  // The modes belong to this window and its controllers: none may outlive them while on.
  modes_->clear();
  modes_->setViewFallback(nullptr);
  // Children die in creation order; the undo stack's clear() signals must not
  // reach panels whose document is already gone.
  QObject::disconnect(undo_, nullptr, this, nullptr);
  properties_->setTable(nullptr, {});
  undo_->clear();
}

void MainWindow::buildDocks() {
  setDockNestingEnabled(true);
  // The left column runs the full height; the evaluation and log panels sit under the views.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  properties_ = new PropertyPanel;
  properties_->setObjectName("propertyPanel");
  pipeline_ = new PipelineController(this, doc_, undo_, properties_, view_->renderer(),
                                     [this](const QString& what, const std::function<void()>& fn) { return guarded(what, fn); });
  pipelineDock_ = pipeline_->dock();
  addDockWidget(Qt::LeftDockWidgetArea, pipelineDock_);

  propertiesDock_ = new QDockWidget(tr("Properties"), this);
  propertiesDock_->setObjectName("propertiesDock");
  propertiesDock_->setWidget(scrollable(properties_));
  addDockWidget(Qt::LeftDockWidgetArea, propertiesDock_);

  auto* history = new QUndoView(undo_);
  history->setEmptyLabel(tr("<opened project>"));
  historyDock_ = new QDockWidget(tr("Undo history"), this);
  historyDock_->setObjectName("historyDock");
  historyDock_->setWidget(history);
  addDockWidget(Qt::LeftDockWidgetArea, historyDock_);

  evaluation_ = new QTabWidget;
  evaluation_->setObjectName("evaluationTabs");
  auto* quality = new QSplitter(Qt::Horizontal);
  qualityChart_ = new ChartView;
  qualityChart_->setObjectName("qualityChart");
  qualityTable_ = new QTableWidget(0, 3);
  qualityTable_->setHorizontalHeaderLabels({tr("measure"), tr("value"), tr("unit")});
  qualityTable_->horizontalHeader()->setStretchLastSection(true);
  qualityTable_->verticalHeader()->hide();
  quality->addWidget(qualityChart_);
  quality->addWidget(qualityTable_);
  quality->setStretchFactor(0, 3);
  quality->setStretchFactor(1, 2);
  evaluation_->addTab(quality, tr("Mesh quality"));
  sketchChart_ = new ChartView;
  sketchChart_->setObjectName("sketchChart");
  evaluation_->addTab(sketchChart_, tr("Sketch strokes"));
  auto* deform = new QSplitter(Qt::Horizontal);
  deformChart_ = new ChartView;
  deformChart_->setObjectName("deformationChart");
  deformTable_ = new QTableWidget(0, 9);
  deformTable_->setHorizontalHeaderLabels({tr("method"), tr("setup ms"), tr("solve ms"), tr("total ms"), tr("fit px"), tr("flipped"),
                                           tr("collapsed %"), tr("far moved"), tr("plausible")});
  deformTable_->verticalHeader()->hide();
  compareView_ = new VtkViewWidget;
  compareView_->setObjectName("comparisonView");
  deform->addWidget(deformChart_);
  deform->addWidget(deformTable_);
  deform->addWidget(compareView_);
  evaluation_->addTab(deform, tr("Deformation: MVC vs LME vs ARAP"));
  evaluationDock_ = new QDockWidget(tr("Evaluation"), this);
  evaluationDock_->setObjectName("evaluationDock");
  evaluationDock_->setWidget(evaluation_);
  addDockWidget(Qt::BottomDockWidgetArea, evaluationDock_);

  log_ = new QPlainTextEdit;
  log_->setObjectName("logPanel");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  logDock_ = new QDockWidget(tr("Log"), this);
  logDock_->setObjectName("logDock");
  logDock_->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, logDock_);
  // Where each dock goes is the workspace's layout (buildWorkspaces).
}

void MainWindow::buildTemplateDock() {
  // The Template workspace's tools: the Template menu's actions as buttons.
  templateDock_ = new QDockWidget(tr("Template"), this);
  templateDock_->setObjectName("templateDock");
  QWidget* buttons = actionButtons(templateMenu_);
  buttons->setObjectName("templateTools");
  templateDock_->setWidget(scrollable(buttons));
  addDockWidget(Qt::LeftDockWidgetArea, templateDock_);
}

void MainWindow::buildWorkspaces() {
  Workspaces::Docks docks;
  docks.tools = {templateDock_, hybrid_->dock(), boxes_->dock(), retrieval_->dock()};
  docks.pipeline = pipelineDock_;
  docks.properties = propertiesDock_;
  docks.history = historyDock_;
  docks.evaluation = evaluationDock_;
  docks.log = logDock_;
  // Each evaluation panel scrolls inside the bottom row rather than setting its height.
  for (int i = 0; i < evaluation_->count(); ++i) {
    const QString label = evaluation_->tabText(i);
    QWidget* page = evaluation_->widget(i);
    evaluation_->removeTab(i);
    evaluation_->insertTab(i, scrollable(page), label);
  }
  evaluation_->setCurrentIndex(0);
  workspaces_ = new Workspaces(this, docks);
  QToolBar* bar = addToolBar(tr("Workspaces"));
  bar->setObjectName("workspaceToolbar");
  bar->setMovable(false);
  bar->addWidget(workspaces_->switcher());
  connect(workspaces_, &Workspaces::currentChanged, this, [this](Workspace ws) {
    endInteractionModes();
    // The evaluation panel that belongs to the workspace comes to the front.
    if (ws == Workspace::Hybrid) showEvaluationPanel(hybrid_->sweepChart());
    else if (ws == Workspace::Retrieval) showEvaluationPanel(retrieval_->descriptorChart());
    else showEvaluationPanel(qualityChart_); // Template and Boxes: the mesh's quality
    log(tr("%1 workspace").arg(workspaceName(ws)));
  });

  QMenu* wsMenu = viewMenu_->addMenu(tr("Workspace"));
  for (int i = 0; i < kWorkspaceCount; ++i) {
    const auto ws = static_cast<Workspace>(i);
    QAction* a = wsMenu->addAction(workspaceName(ws), this, [this, ws] { setWorkspace(ws); });
    a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
  }
  // Every dock and toolbar, to bring back one that was closed.
  QMenu* panels = viewMenu_->addMenu(tr("Panels"));
  connect(panels, &QMenu::aboutToShow, this, [this, panels] {
    panels->clear();
    QMenu* all = createPopupMenu();
    for (QAction* a : all->actions()) panels->addAction(a);
    all->deleteLater();
  });
  viewMenu_->addAction(tr("Reset layout"), this, [this] {
    fitToScreen();
    workspaces_->resetLayout();
  });
  workspaces_->applyDefaultLayout();
}

void MainWindow::showEvaluationPanel(QWidget* inside) {
  for (int i = 0; i < evaluation_->count(); ++i)
    if (evaluation_->widget(i) == inside || evaluation_->widget(i)->isAncestorOf(inside)) evaluation_->setCurrentIndex(i);
}

void MainWindow::setWorkspace(Workspace ws) { workspaces_->setCurrent(ws); }
Workspace MainWindow::workspace() const { return workspaces_->current(); }

void MainWindow::enableLayoutPersistence(const QString& settingsFile) {
  workspaces_->enablePersistence(settingsFile);
  workspaces_->restore();
}

void MainWindow::endInteractionModes() { modes_->clear(); }

void MainWindow::strokeFinished(const sb::Stroke& stroke) {
  if (!modes_->stroke(stroke)) undo_->push(new AddStrokeCommand(doc_, stroke));
}

void MainWindow::refreshSketchOverlay() {
  std::vector<sb::Polyline2> lines;
  boxes_->appendOverlay(lines);
  hybrid_->appendOverlay(lines);
  sketch_->setOverlay(lines);
}

void MainWindow::fitToScreen() {
  QScreen* s = screen();
  if (!s) return;
  const QRect avail = s->availableGeometry();
  // The frame a window manager adds (none before the window is shown, or without one).
  const int frameW = frameGeometry().width() - width(), frameH = frameGeometry().height() - height();
  const QSize size(std::min(width(), avail.width() - frameW), std::min(height(), avail.height() - frameH));
  if (size != this->size()) resize(size);
  QRect frame = frameGeometry();
  frame.moveLeft(std::clamp(frame.left(), avail.left(), std::max(avail.left(), avail.right() - frame.width() + 1)));
  frame.moveTop(std::clamp(frame.top(), avail.top(), std::max(avail.top(), avail.bottom() - frame.height() + 1)));
  if (frame.topLeft() != frameGeometry().topLeft()) move(frame.topLeft());
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (shownOnce_) return;
  shownOnce_ = true;
  fitToScreen();
  // The workspace's arrangement again once the window has its size on its
  // screen (dock sizes set before the first layout pass are scaled away).
  QTimer::singleShot(0, this, [this] {
    fitToScreen();
    workspaces_->showCurrent();
  });
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New project"), QKeySequence::New, this, [this] {
    doc_->newProject();
    undo_->clear();
  });
  file->addAction(tr("&Open project..."), QKeySequence::Open, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open project"), {}, tr("SketchBench projects (*.sbproj *.json)"));
    if (!p.isEmpty()) openProject(p);
  });
  file->addAction(tr("&Save project"), QKeySequence::Save, this, [this] {
    QString p = doc_->projectPath();
    if (p.isEmpty()) p = QFileDialog::getSaveFileName(this, tr("Save project"), {}, tr("SketchBench projects (*.sbproj)"));
    if (!p.isEmpty()) saveProjectAs(p);
  });
  file->addAction(tr("Save project &as..."), QKeySequence::SaveAs, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save project"), {}, tr("SketchBench projects (*.sbproj)"));
    if (!p.isEmpty()) saveProjectAs(p);
  });
  file->addSeparator();
  file->addAction(tr("Open &mesh..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open mesh"), {}, tr("Meshes (*.obj *.ply *.stl *.off *.vtp)"));
    if (!p.isEmpty()) openMesh(p);
  });
  file->addAction(tr("Open reference &image..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open image"), {}, tr("Images (*.png *.pgm *.tif *.tiff *.gif *.jpg)"));
    if (!p.isEmpty()) openReferenceImage(p);
  });
  file->addAction(tr("&Export mesh..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export mesh"), {}, tr("Meshes (*.obj *.ply *.stl *.off *.vtp *.gltf)"));
    if (!p.isEmpty()) exportMesh(p);
  });
  file->addSeparator();
  scenario_ = new ScenarioPlayer(this);
  file->addMenu(scenario_->menu());
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Erase selected strokes"), QKeySequence::Delete, this, [this] {
    if (!sketch_->selection().empty()) {
      undo_->push(new EraseStrokesCommand(doc_, sketch_->selection()));
      sketch_->clearSelection();
    }
  });
  edit->addAction(tr("Clear sketch"), this, [this] {
    sb::Sketch s = doc_->sketch();
    s.strokes.clear();
    undo_->push(new SetSketchCommand(doc_, s, tr("Clear sketch")));
  });
  edit->addAction(tr("Remove reference image"), this, [this] { undo_->push(new SetReferenceImageCommand(doc_, {})); });

  QToolBar* tools = addToolBar(tr("Tools"));
  tools->setObjectName("toolsToolbar");
  auto* group = new QActionGroup(this);
  auto addTool = [&](const QString& text, SketchPane::Tool tool, const QString& key) {
    QAction* a = tools->addAction(text, this, [this, tool] { sketch_->setTool(tool); });
    a->setCheckable(true);
    a->setShortcut(QKeySequence(key));
    a->setToolTip(tr("%1 (%2)").arg(text, key));
    group->addAction(a);
    return a;
  };
  addTool(tr("Draw"), SketchPane::Tool::Draw, "D")->setChecked(true);
  addTool(tr("Select"), SketchPane::Tool::Select, "S");
  addTool(tr("Erase"), SketchPane::Tool::Erase, "E");
  tools->addSeparator();
  tools->addAction(undo);
  tools->addAction(redo);
  tools->addSeparator();
  QMenu* viewMenu = viewMenu_ = menuBar()->addMenu(tr("&View"));
  QAction* reset = viewMenu->addAction(tr("Reset camera"), this, [this] { refreshMeshView(true); });
  tools->addAction(reset);
  QAction* edges = viewMenu->addAction(tr("Show triangle edges"));
  edges->setCheckable(true);
  connect(edges, &QAction::toggled, this, [this](bool on) {
    actor_->GetProperty()->SetEdgeVisibility(on);
    actor_->GetProperty()->SetEdgeColor(0.3, 0.3, 0.35);
    view_->update();
  });
  menuBar()->addMenu(pipeline_->menu());
  QMenu* tpl = templateMenu_ = menuBar()->addMenu(tr("&Template"));
  tpl->addAction(tr("Sketch in this view"), this, [this] { useViewAsSketchCamera(); });
  QMenu* modelMenu = tpl->addMenu(tr("Model from sketch"));
  modelMenu->setToolTipsVisible(true);
  modelMenu->setToolTip(tr("The whole sketch at once: the template placed under it, posed and thickened by the skeleton step, "
                           "then fitted to the outline (thesis 3.2, Fig. 16)"));
  modelMenu->addAction(tr("Laplacian editing (LME)"), this, [this] { modelFromSketch("lme"); });
  modelMenu->addAction(tr("Mean-value encoding (MVC)"), this, [this] { modelFromSketch("mvc"); });
  modelMenu->addAction(tr("As-rigid-as-possible (ARAP)"), this, [this] { modelFromSketch("arap"); });
  QMenu* deformMenu = tpl->addMenu(tr("Deform to sketch"));
  deformMenu->addAction(tr("Mean-value encoding (MVC)"), this, [this] { deformToSketch("mvc"); });
  deformMenu->addAction(tr("Laplacian editing (LME)"), this, [this] { deformToSketch("lme"); });
  deformMenu->addAction(tr("As-rigid-as-possible (ARAP)"), this, [this] { deformToSketch("arap"); });
  tpl->addAction(tr("Compare MVC / LME / ARAP"), this, [this] { compareDeformations(); });
  tpl->addAction(tr("Export session..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export session"), QString(), tr("Sessions (*.json)"));
    if (!path.isEmpty()) exportSession(path);
  });
  tpl->addSeparator();
  QAction* guided = tpl->addAction(tr("Draw guided contour on the mesh"));
  guided->setToolTip(tr("Left-drag over the template in the 3D view: the stroke is picked onto the surface and "
                        "fitted with a cubic B-spline (thesis 3.3.3)"));
  modes_->bind(guided, guidedContourMode_.get());
  QAction* anchors = tpl->addAction(tr("Add anchor pairs"));
  anchors->setToolTip(tr("Click a sketch stroke, then the matching point of its guided contour in the 3D view (3.3.4)"));
  modes_->bind(anchors, anchorPairMode_.get());
  tpl->addAction(tr("Clear guided contours and anchors"), this, [this] {
    if (!doc_->guidedCurves().empty()) undo_->push(new SetGuidedCurvesCommand(doc_, {}, tr("Clear guided contours")));
  });
  QAction* joints = tpl->addAction(tr("Pair joints"));
  joints->setToolTip(tr("Click in the sketch to place a joint, then near a template joint (shown as dots) in the 3D view"));
  modes_->bind(joints, jointPairMode_.get());
  tpl->addAction(tr("Clear joint pairs"), this, [this] {
    if (doc_->jointPairs().empty()) return;
    sb::Sketch s = doc_->sketch();
    s.joints.clear();
    undo_->push(new SetJointPairsCommand(doc_, s, {}, tr("Clear joint pairs")));
  });
  tpl->addAction(tr("Open MakeHuman template..."), this, [this] {
    bool ok = false;
    const QString spec = QInputDialog::getText(this, tr("MakeHuman template"),
                                               tr("Variant (GENDER-LEVELmuscle-LEVELweight-POSE, optional @TRIANGLES):"),
                                               QLineEdit::Normal, "female-averagemuscle-averageweight-A", &ok);
    if (ok) openMakeHumanTemplate(spec);
  });
  autoJoints_ = tpl->addAction(tr("Automatic joint pairs (skeleton step)"));
  autoJoints_->setCheckable(true);
  autoJoints_->setToolTip(tr("Deformations start with the skeleton step: the sketch's skeleton paired with the template's "
                             "(its rig, or a curve skeleton by mean-curvature flow)"));

  ControllerHost ch;
  ch.window = this;
  ch.doc = doc_;
  ch.undo = undo_;
  ch.sketch = sketch_;
  ch.view = view_;
  ch.meshActor = actor_;
  ch.modes = modes_;
  ch.progress = progress_;
  ch.evaluation = evaluation_;
  ch.interactive = &interactive_;
  ch.guarded = [this](const QString& what, const std::function<void()>& fn) { return guarded(what, fn); };
  ch.log = [this](const QString& text, bool error) { log(text, error); };
  ch.showEvaluationPanel = [this](QWidget* inside) { showEvaluationPanel(inside); };
  ch.refreshSketchOverlay = [this] { refreshSketchOverlay(); };
  ch.addSceneActor = [this](double r, double g, double b) { return addSceneActor(r, g, b); };
  boxes_ = new BoxesController(ch);
  addDockWidget(Qt::LeftDockWidgetArea, boxes_->dock());
  menuBar()->addMenu(boxes_->menu());
  hybrid_ = new HybridController(ch);
  addDockWidget(Qt::LeftDockWidgetArea, hybrid_->dock());
  menuBar()->addMenu(hybrid_->menu());
  RetrievalController::Host host;
  host.window = this;
  host.doc = doc_;
  host.undo = undo_;
  host.progress = progress_;
  host.evaluation = evaluation_;
  host.guarded = [this](const QString& what, const std::function<void()>& fn) { return guarded(what, fn); };
  host.log = [this](const QString& text) { log(text); };
  host.showRetrieval = [this] { setWorkspace(Workspace::Retrieval); };
  host.showEvaluationPanel = [this](QWidget* inside) { showEvaluationPanel(inside); };
  retrieval_ = new RetrievalController(std::move(host));
  addDockWidget(Qt::LeftDockWidgetArea, retrieval_->dock());
  menuBar()->addMenu(retrieval_->menu());
  // One interaction mode at a time (or none); Esc turns it off.
  QAction* endTool = viewMenu_->addAction(tr("End tool"), this, [this] { modes_->clear(); });
  endTool->setShortcut(Qt::Key_Escape);
  connect(modes_, &ModeSwitch::changed, this, [this](InteractionMode* now) {
    statusBar()->showMessage(now ? tr("Tool: %1 (Esc ends it)").arg(now->name()) : QString());
  });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("About SketchBench"), this, [this] {
    QMessageBox::about(this, tr("About SketchBench"),
                       tr("SketchBench: a research workbench for sketch-based 3D character modelling "
                          "(after Kazmi, \"Efficient Sketch-Based 3D Character Modelling\"). See docs/user-guide.md."));
  });
}

void MainWindow::reportError(const QString& what, const std::exception& e) {
  if (const auto* se = dynamic_cast<const sb::Error*>(&e); se && se->code() == sb::ErrorCode::Cancelled) {
    log(tr("%1 cancelled: nothing was changed").arg(what)); // the user's choice, not a failure
    statusBar()->showMessage(tr("%1 cancelled").arg(what), 4000);
    return;
  }
  const QString msg = tr("%1 failed: %2").arg(what, QString::fromUtf8(e.what()));
  log(msg, true);
  if (interactive_) QMessageBox::warning(this, tr("SketchBench"), msg);
}

QString MainWindow::logText() const { return log_->toPlainText(); }

void MainWindow::log(const QString& text, bool error) {
  const QString line = QDateTime::currentDateTime().toString("HH:mm:ss ") + (error ? tr("error: ") : QString()) + text;
  log_->appendPlainText(line);
  if (error) statusBar()->showMessage(text, 8000);
}

bool MainWindow::openProject(const QString& path) {
  return guarded(tr("Open project %1").arg(path), [&] {
    doc_->loadProject(path);
    undo_->clear();
    log(tr("opened project %1").arg(path));
  });
}

bool MainWindow::saveProjectAs(const QString& path) {
  return guarded(tr("Save project %1").arg(path), [&] {
    if (QFileInfo(path).absoluteFilePath() == QFileInfo(autosavePath()).absoluteFilePath())
      throw sb::Error(sb::ErrorCode::InvalidArgument,
                      "that is the autosave file, which is overwritten while you work and removed on saving: choose another name");
    storeViewCamera();
    doc_->saveProject(path);
    undo_->setClean();
    QFile::remove(autosavePath()); // the saved file is now the newest state
    log(tr("saved project %1").arg(path));
    refreshTitle();
  });
}

bool MainWindow::openMesh(const QString& path) {
  return guarded(tr("Open mesh %1").arg(path), [&] {
    sb::TriMesh mesh = Document::readMesh(path);
    const QString name = QFileInfo(path).fileName();
    undo_->push(new ReplaceMeshCommand(doc_, std::move(mesh), name, QFileInfo(path).absoluteFilePath(), true, QString(),
                                       std::shared_ptr<const sb::Rig>()));
    log(tr("opened mesh %1 (%2 vertices, %3 triangles)")
            .arg(path)
            .arg(doc_->sourceMesh().vertexCount())
            .arg(doc_->sourceMesh().faceCount()));
  });
}

bool MainWindow::openReferenceImage(const QString& path) {
  return guarded(tr("Open image %1").arg(path), [&] {
    undo_->push(new SetReferenceImageCommand(doc_, QFileInfo(path).absoluteFilePath()));
    log(tr("reference image %1").arg(path));
  });
}

bool MainWindow::exportMesh(const QString& path) {
  return guarded(tr("Export mesh %1").arg(path), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no mesh to export");
    sb::writeMesh(doc_->displayedTriMesh(), path.toStdString());
    log(tr("exported %1").arg(path));
  });
}

void MainWindow::storeViewCamera() {
  if (doc_->hasMesh())
    doc_->setViewCamera(sb::cameraFromVtk(view_->renderer()->GetActiveCamera(), view_->width(), view_->height()));
}

QString MainWindow::autosavePath() const {
  QString dir = qEnvironmentVariable("SKETCHBENCH_STATE_DIR");
  if (dir.isEmpty()) dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  QDir().mkpath(dir);
  return QDir(dir).filePath("autosave.sbproj");
}

bool MainWindow::writeAutosave() {
  return guarded(tr("Autosave"), [&] {
    storeViewCamera();
    sb::Project p = doc_->snapshotProject();
    p.autosaveOf = doc_->projectPath().isEmpty() ? std::string() : QFileInfo(doc_->projectPath()).absoluteFilePath().toStdString();
    sb::saveProject(p, autosavePath().toStdString());
    log(tr("autosaved to %1").arg(autosavePath()));
  });
}

bool MainWindow::recoverAutosave() {
  const QString path = autosavePath();
  return guarded(tr("Recover the autosave %1").arg(path), [&] {
    doc_->loadProject(path);
    const QString origin = doc_->autosaveOf();
    doc_->setProjectPath(origin);
    undo_->clear();
    undo_->resetClean(); // the recovered work lives only in the autosave until it is saved
    refreshTitle();
    log(origin.isEmpty() ? tr("recovered the autosave of an untitled project; save it to keep it")
                         : tr("recovered the autosave of %1; save it to keep it").arg(origin));
  });
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (interactive_ && !undo_->isClean()) {
    const auto answer = QMessageBox::question(this, tr("SketchBench"), tr("Save the changes to the project?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) return e->ignore();
    if (answer == QMessageBox::Save) {
      QString p = doc_->projectPath();
      if (p.isEmpty()) p = QFileDialog::getSaveFileName(this, tr("Save project"), {}, tr("SketchBench projects (*.sbproj)"));
      if (p.isEmpty() || !saveProjectAs(p)) return e->ignore();
    }
  }
  // Saved or discarded: nothing to recover. A scripted run (no questions asked)
  // that leaves unsaved changes keeps the autosave for the next session.
  if (interactive_ || undo_->isClean()) QFile::remove(autosavePath());
  workspaces_->save();
  e->accept();
}

void MainWindow::lookFrom(const sb::Camera& camera) {
  doc_->setViewCamera(camera);
  refreshMeshView(true);
}

void MainWindow::refreshMeshView(bool resetCamera) {
  vtkPolyData* pd = doc_->displayedMesh();
  const bool has = pd && pd->GetNumberOfPoints() > 0;
  mapper_->SetInputData(has ? pd : nullptr);
  const int result = doc_->resultStage(); // the modelling mesh, unless its stage is hidden
  actor_->SetVisibility(has && (result < 0 || doc_->pipeline()[static_cast<std::size_t>(result)].visible));
  if (has && resetCamera) {
    vtkCamera* cam = view_->renderer()->GetActiveCamera();
    if (doc_->viewCamera()) {
      // The project's camera gives the direction and up vector (e.g. Z-up CGAL meshes).
      const sb::Camera& c = *doc_->viewCamera();
      cam->SetPosition(c.position.data());
      cam->SetFocalPoint(c.focalPoint.data());
      cam->SetViewUp(c.up.data());
    } else {
      cam->SetPosition(0, 0, 1);
      cam->SetFocalPoint(0, 0, 0);
      cam->SetViewUp(0, 1, 0);
    }
    view_->renderer()->ResetCamera();
  }
  view_->renderer()->ResetCameraClippingRange();
  view_->update();
  pipeline_->refresh();
  // Named by what is modelled: the mesh, and the stage it comes out of when that is not the default chain.
  QString shown = doc_->meshName();
  if (result >= 0 && doc_->resultStageId() != "vtkSbMeshClean")
    shown += QString::fromUtf8(" \u2192 ") + QString::fromStdString(doc_->pipeline()[static_cast<std::size_t>(result)].provider->displayName());
  statusBar()->showMessage(has ? tr("%1: %2 vertices, %3 triangles")
                                     .arg(shown)
                                     .arg(pd->GetNumberOfPoints())
                                     .arg(pd->GetNumberOfPolys())
                               : tr("no mesh"));
}

QTreeWidget* MainWindow::pipelineBrowser() const { return pipeline_->browser(); }

void MainWindow::refreshEvaluation() {
  if (!doc_->hasMesh()) {
    qualityTable_->setRowCount(0);
    return;
  }
  guarded(tr("Mesh quality"), [&] {
    const sb::TriMesh m = doc_->displayedTriMesh();
    const sb::MeshQuality q = sb::meshQuality(m, doc_->meshName().toStdString());
    qualityChart_->setChart(q.minAngleHistogram);
    const auto& t = q.summary;
    qualityTable_->setRowCount(static_cast<int>(t.rows.size()));
    for (int r = 0; r < static_cast<int>(t.rows.size()); ++r)
      for (int c = 0; c < 3; ++c)
        qualityTable_->setItem(r, c, new QTableWidgetItem(QString::fromStdString(sb::cellToString(t.rows[r][c]))));
  });
}

void MainWindow::refreshSketchChart() {
  const auto& strokes = doc_->sketch().strokes;
  sb::ChartSpec c;
  c.type = sb::ChartType::Bar;
  c.title = "Stroke lengths";
  c.xLabel = "stroke";
  c.yLabel = "length (px)";
  sb::ChartSeries s;
  s.name = "length";
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(strokes[i].length());
    c.categories.push_back(std::to_string(i + 1));
  }
  if (s.x.empty()) {
    s.x.push_back(0);
    s.y.push_back(0);
    c.categories.push_back("-");
  }
  c.series.push_back(s);
  guarded(tr("Sketch chart"), [&] { sketchChart_->setChart(c); });
}

void MainWindow::refreshGuides() {
  // The occluding contours of the sketch camera: under the sketch (2D) and on the mesh (3D view, thesis Fig. 35).
  if (!contourActor_) {
    contourActor_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> m;
    m->SetResolveCoincidentTopologyToPolygonOffset();
    contourActor_->SetMapper(m);
    contourActor_->GetProperty()->SetColor(0.35, 0.7, 0.95);
    contourActor_->GetProperty()->SetLineWidth(2);
    contourActor_->GetProperty()->SetLighting(false);
    view_->renderer()->AddActor(contourActor_);
  }
  contourActor_->SetVisibility(false);
  if (!doc_->hasMesh() || !doc_->sketch().camera) {
    sketch_->setGuides({});
    view_->update();
    return;
  }
  guarded(tr("Contour guides"), [&] {
    vtkPolyData* pd = doc_->displayedMesh();
    const sb::TriMesh m = sb::fromPolyData(pd);
    const sb::Camera& cam = *doc_->sketch().camera;
    const sb::OccludingContours oc = sb::occludingContours(m, cam);
    // Only the visible stretches guide the sketch: the zero set's folds behind
    // the surface are not what a person sees or should redraw.
    sb::SilhouetteParams sp;
    sp.outlineOnly = false;
    std::vector<sb::Polyline3> visible;
    for (const sb::SilhouetteRun& run : sb::silhouetteRuns(m, oc, cam, sp)) {
      if (run.points.size() < 3) continue;
      sb::Polyline3 part;
      for (int i : run.points) part.points.push_back(oc.curves[static_cast<std::size_t>(run.chain)].points[static_cast<std::size_t>(i)]);
      visible.push_back(std::move(part));
    }
    sketch_->setGuides(sb::projectCurves(visible, cam));
    vtkPolyDataMapper::SafeDownCast(contourActor_->GetMapper())->SetInputData(sb::polylinesToPolyData(visible));
    contourActor_->SetVisibility(true);
    view_->update();
  });
}

bool MainWindow::useViewAsSketchCamera() {
  return guarded(tr("Sketch in this view"), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
    sb::Sketch s = doc_->sketch();
    view_->renderer()->ResetCameraClippingRange();
    s.camera = sb::cameraFromVtk(view_->renderer()->GetActiveCamera(), s.canvasWidth, s.canvasHeight);
    undo_->push(new SetSketchCommand(doc_, s, tr("Sketch in this view")));
    log(tr("sketch camera set from the 3D view; draw along the blue silhouette to reshape the template"));
  });
}

sb::Session MainWindow::sessionFromSketch(const sb::TriMesh& mesh) {
  std::vector<int> skipped;
  sb::Session session = sb::sessionForTemplate(mesh, doc_->sketch(), doc_->guidedCurves(), doc_->jointPairs(), &skipped);
  QStringList numbers;
  for (int i : skipped) numbers << QString::number(i + 1);
  if (!numbers.isEmpty()) log(tr("strokes %1 are not near the silhouette and were not used").arg(numbers.join(", ")));
  return session;
}

void MainWindow::setUpHandleEditor(const sb::TriMesh& rest, vtkPolyData* handles) {
  editHandles_ = vtkSmartPointer<vtkPolyData>::New();
  editHandles_->DeepCopy(handles);
  handleEditor_ = sb::newHandleDeformFilter("lme");
  handleEditor_->SetInputData(0, sb::toPolyData(rest));
  handleEditor_->SetInputData(1, editHandles_);
  sb::updateOrThrow(handleEditor_, "interactive LME");
  if (!handleActor_) {
    handleActor_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> m;
    handleActor_->SetMapper(m);
    handleActor_->GetProperty()->SetColor(0.84, 0.37, 0.0);
    handleActor_->GetProperty()->SetPointSize(6);
    handleActor_->GetProperty()->SetRepresentationToPoints();
    view_->renderer()->AddActor(handleActor_);
  }
  vtkPolyDataMapper::SafeDownCast(handleActor_->GetMapper())->SetInputData(editHandles_);
  handleActor_->VisibilityOn();
  log(tr("%1 handles stay editable: Ctrl+drag one in the 3D view to re-solve from the stored factorisation")
          .arg(editHandles_->GetNumberOfPoints()));
}

void MainWindow::dropHandleEditor() {
  handleEditor_ = nullptr;
  editHandles_ = nullptr;
  draggedHandle_ = -1;
  if (handleActor_) handleActor_->VisibilityOff();
}

int MainWindow::handleCount() const { return editHandles_ ? static_cast<int>(editHandles_->GetNumberOfPoints()) : 0; }

int MainWindow::handleFactorisations() const { return handleEditor_ ? handleEditor_->GetSetupCount() : 0; }

Eigen::Vector3d MainWindow::handleTarget(int handle) const {
  double p[3] = {0, 0, 0};
  if (editHandles_ && handle >= 0 && handle < handleCount()) editHandles_->GetPoint(handle, p);
  return {p[0], p[1], p[2]};
}

void MainWindow::moveHandle(int handle, const Eigen::Vector3d& target) {
  if (!handleEditor_ || handle < 0 || handle >= handleCount())
    throw sb::Error(sb::ErrorCode::InvalidArgument, "no editable handle " + std::to_string(handle));
  editHandles_->GetPoints()->SetPoint(handle, target.x(), target.y(), target.z());
  editHandles_->Modified();
  sb::updateOrThrow(handleEditor_, "interactive LME");
  mapper_->SetInputData(handleEditor_->GetOutput());
  view_->update();
}

bool MainWindow::dragHandle(int handle, const Eigen::Vector3d& target) {
  return guarded(tr("Move handle"), [&] {
    moveHandle(handle, target);
    undo_->push(new ReplaceMeshCommand(doc_, sb::fromPolyData(handleEditor_->GetOutput()), doc_->meshName(), doc_->meshPath(),
                                       false, tr("Move handle")));
  });
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  auto* me = dynamic_cast<QMouseEvent*>(event);
  if (watched != view_ || !me) return QMainWindow::eventFilter(watched, event);
  const qreal dpr = view_->devicePixelRatioF();
  const Eigen::Vector2d viewPx(me->position().x() * dpr, me->position().y() * dpr); // y down, as sb::Camera
  if (modes_->viewMouse(*me, viewPx)) return true;
  return QMainWindow::eventFilter(watched, event);
}

bool MainWindow::handleDragEvent(const QMouseEvent& e, const Eigen::Vector2d&) {
  const QMouseEvent* me = &e;
  const qreal dpr = view_->devicePixelRatioF();
  const QEvent* event = &e;
  if (!handleEditor_ || handleCount() == 0) return false;
  vtkRenderer* ren = view_->renderer();
  auto toDisplay = [&](const Eigen::Vector3d& w) {
    ren->SetWorldPoint(w.x(), w.y(), w.z(), 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    return Eigen::Vector3d(d[0], d[1], d[2]);
  };
  const Eigen::Vector2d mouse(me->position().x() * dpr, (view_->height() - 1 - me->position().y()) * dpr);
  if (event->type() == QEvent::MouseButtonPress && me->button() == Qt::LeftButton && (me->modifiers() & Qt::ControlModifier)) {
    double best = 15 * dpr; // px
    draggedHandle_ = -1;
    for (int h = 0; h < handleCount(); ++h) {
      const Eigen::Vector3d d = toDisplay(handleTarget(h));
      const double dist = (d.head<2>() - mouse).norm();
      if (dist < best) {
        best = dist;
        draggedHandle_ = h;
      }
    }
    if (draggedHandle_ < 0) return false;
    dragStart_ = doc_->sourceMesh();
    return true; // the camera does not move while a handle is dragged
  }
  if (draggedHandle_ >= 0 && event->type() == QEvent::MouseMove) {
    const Eigen::Vector3d d = toDisplay(handleTarget(draggedHandle_));
    ren->SetDisplayPoint(mouse.x(), mouse.y(), d.z()); // same depth as the handle
    ren->DisplayToWorld();
    double w[4];
    ren->GetWorldPoint(w);
    guarded(tr("Move handle"), [&] { moveHandle(draggedHandle_, Eigen::Vector3d(w[0], w[1], w[2]) / (w[3] != 0 ? w[3] : 1.0)); });
    return true;
  }
  if (draggedHandle_ >= 0 && event->type() == QEvent::MouseButtonRelease) {
    draggedHandle_ = -1;
    guarded(tr("Move handle"), [&] {
      undo_->push(new ReplaceMeshCommand(doc_, sb::fromPolyData(handleEditor_->GetOutput()), doc_->meshName(),
                                         doc_->meshPath(), false, tr("Move handle")));
    });
    return true;
  }
  return false;
}

sb::TemplatePipelineOptions MainWindow::pipelineOptions(const std::string& method) const {
  sb::TemplatePipelineOptions o;
  o.method = method;
  o.automaticJoints = autoJoints_ && autoJoints_->isChecked();
  // The rig of the skeleton step: the template's own, else a curve skeleton already built for pairing.
  if (doc_->rig()) o.rig = doc_->rig().get();
  else if (curveRig_ && curveRig_->weights.rows() == doc_->sourceMesh().vertexCount()) o.rig = curveRig_.get();
  return o;
}

const sb::Rig& MainWindow::templateRig() {
  if (doc_->rig()) return *doc_->rig();
  if (!curveRig_) {
    const WaitCursor wait;
    sb::Timer t;
    curveRig_ = std::make_shared<const sb::Rig>(sb::cachedCurveSkeletonRig(doc_->sourceMesh()));
    log(tr("curve skeleton of the template (mean-curvature flow): %1 bones in %2 ms").arg(curveRig_->bones.size()).arg(t.milliseconds(), 0, 'f', 0));
  }
  return *curveRig_;
}

void MainWindow::setJointMode(bool on) {
  if (on) modes_->set(jointPairMode_.get());
  else modes_->release(jointPairMode_.get());
}


const sb::Rig* MainWindow::pairingRig() const { return doc_->rig() ? doc_->rig().get() : curveRig_.get(); }

void MainWindow::refreshJointMarkers() {
  std::vector<sb::Polyline3> bones;
  const sb::Rig* rig = doc_->rig() ? doc_->rig().get() : curveRig_.get();
  if (modes_->isOn(jointPairMode_.get()) && rig)
    for (const auto& b : rig->bones) {
      sb::Polyline3 line;
      line.points = {b.head, b.tail};
      bones.push_back(line);
    }
  if (!jointActor_) {
    jointActor_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> m;
    jointActor_->SetMapper(m);
    jointActor_->GetProperty()->SetColor(0.85, 0.1, 0.45);
    jointActor_->GetProperty()->SetLineWidth(2);
    jointActor_->GetProperty()->SetPointSize(7);
    jointActor_->GetProperty()->SetRenderPointsAsSpheres(true);
    jointActor_->GetProperty()->SetVertexVisibility(true);
    jointActor_->GetProperty()->SetLighting(false);
    // Drawn over the mesh (the skeleton lies inside it): a second renderer on layer 1 sharing the camera.
    vtkNew<vtkRenderer> overlay;
    overlay->SetLayer(1);
    overlay->InteractiveOff();
    overlay->SetActiveCamera(view_->renderer()->GetActiveCamera());
    view_->renderWindow()->SetNumberOfLayers(2);
    view_->renderWindow()->AddRenderer(overlay);
    overlay->AddActor(jointActor_);
  }
  vtkPolyDataMapper::SafeDownCast(jointActor_->GetMapper())->SetInputData(sb::polylinesToPolyData(bones));
  jointActor_->SetVisibility(!bones.empty());
  view_->update();
}

bool MainWindow::addJointPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx) {
  return guarded(tr("Pair joints"), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
    const sb::Rig& rig = templateRig();
    const sb::Camera cam = viewCamera();
    const auto joints = sb::projectedJoints(rig.bones, cam, 0.0);
    int best = -1;
    double bestD = 20.0 * view_->devicePixelRatioF();
    for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
      const double d = (joints[static_cast<std::size_t>(j)].pixel - viewPx).norm();
      if (d < bestD) bestD = d, best = j;
    }
    if (best < 0) throw sb::Error(sb::ErrorCode::InvalidSketch, "no template joint near that point of the 3D view");
    const std::string key = joints[static_cast<std::size_t>(best)].key;
    sb::Sketch s = doc_->sketch();
    std::vector<sb::JointPair> pairs = doc_->jointPairs();
    // One sketch joint per template joint: re-pairing replaces the old pair.
    for (auto it = pairs.begin(); it != pairs.end();)
      if (it->templateJoint == key) {
        const std::string old = it->sketchJoint;
        s.joints.erase(std::remove_if(s.joints.begin(), s.joints.end(), [&](const sb::SketchPoint& p) { return p.name == old; }),
                       s.joints.end());
        it = pairs.erase(it);
      } else {
        ++it;
      }
    int k = 0;
    auto taken = [&](const std::string& n) {
      return std::any_of(s.joints.begin(), s.joints.end(), [&](const sb::SketchPoint& p) { return p.name == n; });
    };
    while (taken("j" + std::to_string(k))) ++k;
    const std::string name = "j" + std::to_string(k);
    s.joints.push_back({name, sketchPx});
    pairs.push_back({key, name});
    undo_->push(new SetJointPairsCommand(doc_, s, pairs, tr("Pair joint %1").arg(QString::fromStdString(key))));
    log(tr("joint pair: %1 <-> sketch joint %2").arg(QString::fromStdString(key), QString::fromStdString(name)));
  });
}

bool MainWindow::openMakeHumanTemplate(const QString& spec) {
  return guarded(tr("Open MakeHuman template %1").arg(spec), [&] {
    const WaitCursor wait;
    const std::string dir = sb::resolveDataset("makehuman").path;
    sb::HumanTemplate h = sb::makeHumanTemplate(sb::loadMakeHuman(dir), spec.toStdString());
    auto rig = std::make_shared<const sb::Rig>(sb::Rig{h.bones, h.weights});
    undo_->push(new ReplaceMeshCommand(doc_, std::move(h.mesh), "makehuman:" + spec, QString(), true,
                                       tr("Open MakeHuman template %1").arg(spec), rig));
    log(tr("MakeHuman template %1: %2 triangles, %3 bones (joints pair with its rig)")
            .arg(spec)
            .arg(doc_->sourceMesh().faceCount())
            .arg(rig->bones.size()));
  });
}

void MainWindow::setAutomaticJoints(bool on) { autoJoints_->setChecked(on); }

sb::Camera MainWindow::viewCamera() const {
  const qreal dpr = view_->devicePixelRatioF();
  view_->renderer()->ResetCameraClippingRange();
  return sb::cameraFromVtk(view_->renderer()->GetActiveCamera(), static_cast<int>(view_->width() * dpr),
                           static_cast<int>(view_->height() * dpr));
}

void MainWindow::setGuidedContourMode(bool on) {
  if (on) modes_->set(guidedContourMode_.get());
  else modes_->release(guidedContourMode_.get());
}

void MainWindow::setAnchorMode(bool on) {
  if (on) modes_->set(anchorPairMode_.get());
  else modes_->release(anchorPairMode_.get());
}

bool MainWindow::addGuidedContour(const sb::Polyline2& viewPixels) {
  return guarded(tr("Draw guided contour"), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
    const sb::Sketch& sk = doc_->sketch();
    if (!sk.camera) throw sb::Error(sb::ErrorCode::InvalidSketch, "no sketch camera: use Template > Sketch in this view first");
    if (sk.strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "sketch the stroke the contour belongs to first");
    const sb::TriMesh mesh = doc_->displayedTriMesh();
    sb::SessionCurve curve;
    curve.guidedContour = sb::guidedContourFromDrawing(mesh, viewCamera(), viewPixels);
    // The sketch stroke it belongs to: the nearest in the sketch camera (mean distance of the contour's points).
    double best = HUGE_VAL;
    for (int i = 0; i < static_cast<int>(sk.strokes.size()); ++i) {
      double sum = 0;
      for (const auto& p : curve.guidedContour.points) {
        const Eigen::Vector2d q = sk.camera->project(p);
        double d = HUGE_VAL;
        for (const auto& sp : sk.strokes[static_cast<std::size_t>(i)].points) d = std::min(d, (sp.position - q).norm());
        sum += d;
      }
      if (sum < best) best = sum, curve.sketchStroke = i;
    }
    std::vector<sb::SessionCurve> curves = doc_->guidedCurves();
    curves.erase(std::remove_if(curves.begin(), curves.end(),
                                [&](const sb::SessionCurve& c) { return c.sketchStroke == curve.sketchStroke; }),
                 curves.end());
    curves.push_back(curve);
    undo_->push(new SetGuidedCurvesCommand(doc_, curves, tr("Draw guided contour")));
    log(tr("guided contour of %1 points for stroke %2").arg(curve.guidedContour.size()).arg(curve.sketchStroke + 1));
  });
}

bool MainWindow::addAnchorPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx) {
  return guarded(tr("Add anchor pair"), [&] {
    const sb::Sketch& sk = doc_->sketch();
    // The sketch point: the nearest point of any stroke that has a guided contour.
    std::vector<sb::SessionCurve> curves = doc_->guidedCurves();
    int curve = -1, strokePoint = -1;
    double best = 20.0; // canvas px
    for (int c = 0; c < static_cast<int>(curves.size()); ++c) {
      const auto& pts = sk.strokes.at(static_cast<std::size_t>(curves[static_cast<std::size_t>(c)].sketchStroke)).points;
      for (int i = 0; i < static_cast<int>(pts.size()); ++i)
        if ((pts[static_cast<std::size_t>(i)].position - sketchPx).norm() < best)
          best = (pts[static_cast<std::size_t>(i)].position - sketchPx).norm(), curve = c, strokePoint = i;
    }
    if (curve < 0) throw sb::Error(sb::ErrorCode::InvalidSketch, "no stroke with a guided contour near that sketch point; draw its guided contour first");
    const sb::Camera cam = viewCamera();
    int contourPoint = -1;
    best = 20.0 * view_->devicePixelRatioF();
    const auto& g = curves[static_cast<std::size_t>(curve)].guidedContour.points;
    for (int i = 0; i < static_cast<int>(g.size()); ++i)
      if ((cam.project(g[static_cast<std::size_t>(i)]) - viewPx).norm() < best)
        best = (cam.project(g[static_cast<std::size_t>(i)]) - viewPx).norm(), contourPoint = i;
    if (contourPoint < 0) throw sb::Error(sb::ErrorCode::InvalidSketch, "the click is not near that stroke's guided contour in the 3D view");
    auto& anchors = curves[static_cast<std::size_t>(curve)].anchors;
    if (anchors.size() >= 10) throw sb::Error(sb::ErrorCode::InvalidSketch, "a curve takes at most 10 anchor pairs (thesis 3.3.4)");
    anchors.emplace_back(strokePoint, contourPoint);
    std::sort(anchors.begin(), anchors.end());
    undo_->push(new SetGuidedCurvesCommand(doc_, curves, tr("Add anchor pair")));
    log(tr("anchor pair: stroke point %1 <-> contour point %2").arg(strokePoint).arg(contourPoint));
  });
}

void MainWindow::refreshGuidedCurves() {
  std::vector<sb::Polyline3> lines;
  for (const auto& c : doc_->guidedCurves()) lines.push_back(c.guidedContour);
  if (!guidedActor_) {
    guidedActor_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> m;
    guidedActor_->SetMapper(m);
    guidedActor_->GetProperty()->SetColor(0.95, 0.75, 0.1);
    guidedActor_->GetProperty()->SetLineWidth(3);
    guidedActor_->GetProperty()->SetLighting(false);
    view_->renderer()->AddActor(guidedActor_);
  }
  vtkPolyDataMapper::SafeDownCast(guidedActor_->GetMapper())->SetInputData(sb::polylinesToPolyData(lines));
  guidedActor_->SetVisibility(!lines.empty());
  view_->update();
}

bool MainWindow::deformToSketch(const QString& method) {
  return guarded(tr("Deform to sketch (%1)").arg(method), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    const WaitCursor wait;
    const sb::TriMesh mesh = doc_->displayedTriMesh();
    const sb::Session session = sessionFromSketch(mesh);
    const sb::TemplatePipelineRun r = sb::runTemplatePipeline(mesh, session, pipelineOptions(method.toStdString()));
    const sb::DeformationQuality q = sb::deformationQuality(mesh, r.mesh, session, r.handles.vertices);
    undo_->push(new ReplaceMeshCommand(doc_, r.mesh, doc_->meshName(), doc_->meshPath(), false,
                                       tr("Deform to sketch (%1)").arg(method.toUpper())));
    if (method == "lme") setUpHandleEditor(mesh, r.handlesData);
    log(tr("%1: %2 handles, set-up %3 ms, solve %4 ms, contour fit %5 px (mean)")
            .arg(method.toUpper())
            .arg(r.handles.vertices.size())
            .arg(r.setupMs, 0, 'f', 1)
            .arg(r.solveMs, 0, 'f', 1)
            .arg(q.fitMeanPx, 0, 'f', 2));
  });
}

void MainWindow::lockForTask(bool busy) {
  menuBar()->setEnabled(!busy);
  if (centralWidget()) centralWidget()->setEnabled(!busy);
  for (QDockWidget* d : findChildren<QDockWidget*>()) d->setEnabled(!busy);
  for (QToolBar* t : findChildren<QToolBar*>()) t->setEnabled(!busy);
}

bool MainWindow::modelFromSketch(const QString& method) {
  return guarded(tr("Model from sketch (%1)").arg(method.toUpper()), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    if (doc_->sketch().strokes.empty())
      throw sb::Error(sb::ErrorCode::InvalidSketch, "the sketch is empty: draw the character's outline in the sketch pane first");
    const WaitCursor wait;
    const sb::TriMesh mesh = doc_->displayedTriMesh();
    view_->renderer()->ResetCameraClippingRange();
    const sb::Sketch& sketch = doc_->sketch();
    const sb::Camera view = sb::cameraFromVtk(view_->renderer()->GetActiveCamera(), sketch.canvasWidth, sketch.canvasHeight);
    sb::ModelFromSketchParams params;
    params.deformation.method = sb::parseDeformationMethod(method.toStdString());
    const bool ownRig = doc_->rig() && doc_->rig()->weights.rows() == mesh.vertexCount();
    const sb::Rig rig = ownRig ? *doc_->rig() : sb::cachedCurveSkeletonRig(mesh);
    const StatusProgress::Task task = progress_->begin(tr("Model from sketch"));
    // The online phase as the pipeline's node, as `sketchbench model` and the benchmark run it.
    vtkNew<vtkSbModelFromSketch> node;
    node->SetInputData(sb::toPolyData(mesh));
    node->SetRig(rig);
    sb::Session asked;
    asked.camera = view;
    asked.sketch = sketch;
    node->SetSession(asked);
    node->SetParams(params);
    sb::updateWithProgress(node, task.progress(), "model from sketch");
    const sb::ModelFromSketchResult& r = *node->GetResult();
    const QString text = tr("Model from sketch (%1)").arg(method.toUpper());
    undo_->beginMacro(text);
    // The user's strokes stay as drawn; the silhouette pieces the curves use follow them.
    sb::Sketch kept = r.session.sketch;
    kept.strokes = sketch.strokes;
    kept.strokes.insert(kept.strokes.end(), r.session.sketch.strokes.begin(), r.session.sketch.strokes.end());
    std::vector<sb::SessionCurve> curves = r.session.curves;
    for (auto& c : curves) c.sketchStroke += static_cast<int>(sketch.strokes.size());
    undo_->push(new SetJointPairsCommand(doc_, kept, r.session.jointPairs, text));
    undo_->push(new SetGuidedCurvesCommand(doc_, curves, text));
    undo_->push(new ReplaceMeshCommand(doc_, r.mesh, doc_->meshName(), doc_->meshPath(), false, text));
    undo_->endMacro();
    sb::DeformationQuality damage;
    sb::meshDamage(r.warped, r.mesh, r.handles.vertices, {}, damage);
    lastModelRun_.iou = sb::sketchIoU(r.region, sb::projectionMask(r.mesh, r.session.camera));
    lastModelRun_.fitMeanPx = sb::summarizeFit(sb::strokeToSilhouettePx(r.mesh, r.session.camera, sketch, &r.region)).meanPx;
    lastModelRun_.totalMs = r.totalMs;
    lastModelRun_.curves = static_cast<int>(r.session.curves.size());
    lastModelRun_.jointPairs = static_cast<int>(r.session.jointPairs.size());
    lastModelRun_.flippedFaces = damage.flippedFaces;
    for (const auto& m : r.messages) log(QString::fromStdString(m));
    log(tr("%1: %2 joint pairs, %3 guided contours, silhouette overlap %4, fit %5 px (mean), %6 flipped faces, %7 ms "
           "(rig %8, skeleton step %9, silhouette warp %10, contours %11, deformation %12)")
            .arg(text)
            .arg(lastModelRun_.jointPairs)
            .arg(lastModelRun_.curves)
            .arg(lastModelRun_.iou, 0, 'f', 3)
            .arg(lastModelRun_.fitMeanPx, 0, 'f', 2)
            .arg(lastModelRun_.flippedFaces)
            .arg(r.totalMs, 0, 'f', 0)
            .arg(r.rigMs, 0, 'f', 0)
            .arg(r.skeletonMs, 0, 'f', 0)
            .arg(r.warpMs, 0, 'f', 0)
            .arg(r.contoursMs, 0, 'f', 0)
            .arg(r.correspondenceMs + r.setupMs + r.solveMs, 0, 'f', 0));
  });
}

bool MainWindow::compareDeformations() {
  return guarded(tr("Compare deformations"), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    const WaitCursor wait;
    const sb::TriMesh mesh = doc_->displayedTriMesh();
    const sb::Session session = sessionFromSketch(mesh);
    sb::ChartSpec chart;
    chart.type = sb::ChartType::Bar;
    chart.title = "Deformation time on " + doc_->meshName().toStdString();
    chart.yLabel = "ms";
    chart.categories = {"set-up", "solve", "total"};
    deformTable_->setRowCount(0);
    compareView_->renderer()->RemoveAllViewProps();
    std::vector<sb::GalleryColumn> galleryColumns{{"template + sketch", mesh}};
    const double width = (sb::boundingBox(mesh).max - sb::boundingBox(mesh).min).maxCoeff() * 1.1;
    int k = 0;
    for (const char* m : {"mvc", "lme", "arap"}) {
      const sb::TemplatePipelineRun r = sb::runTemplatePipeline(mesh, session, pipelineOptions(m));
      const sb::DeformationQuality q = sb::deformationQuality(mesh, r.mesh, session, r.handles.vertices);
      chart.series.push_back({m, {0, 1, 2}, {r.setupMs, r.solveMs, r.totalMs}, {}});
      const int row = deformTable_->rowCount();
      deformTable_->insertRow(row);
      const QStringList cells = {QString(m).toUpper(), QString::number(r.setupMs, 'f', 1), QString::number(r.solveMs, 'f', 1),
                                 QString::number(r.totalMs, 'f', 1), QString::number(q.fitMeanPx, 'f', 2),
                                 QString::number(q.flippedFaces), QString::number(100 * q.collapsedShare, 'f', 2),
                                 QString::number(q.farMoved), q.plausible ? tr("yes") : tr("no")};
      galleryColumns.push_back({QString(m).toUpper().toStdString(), r.mesh});
      for (int c = 0; c < cells.size(); ++c) deformTable_->setItem(row, c, new QTableWidgetItem(cells[c]));
      // Side by side: each result shifted along the view's right axis.
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(sb::toPolyData(r.mesh));
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(k == 0 ? 0.0 : k == 1 ? 0.9 : 0.0, k == 0 ? 0.45 : k == 1 ? 0.62 : 0.62,
                                     k == 0 ? 0.7 : k == 1 ? 0.0 : 0.45);
      const sb::Camera& c = session.camera;
      const Eigen::Vector3d right = c.viewDirection().cross(c.up).normalized();
      const Eigen::Vector3d offset = right * width * (k - 1);
      actor->SetPosition(offset.x(), offset.y(), offset.z());
      compareView_->renderer()->AddActor(actor);
      ++k;
    }
    deformChart_->setChart(chart);
    vtkCamera* cam = compareView_->renderer()->GetActiveCamera();
    cam->SetPosition(session.camera.position.data());
    cam->SetFocalPoint(session.camera.focalPoint.data());
    cam->SetViewUp(session.camera.up.data());
    compareView_->renderer()->ResetCamera();
    compareView_->update();
    showEvaluationPanel(deformChart_);
    showComparisonWindow(galleryColumns, session);
    log(tr("compared MVC (blue), LME (orange) and ARAP (green) on %1 curve(s)").arg(session.curves.size()));
  });
}

bool MainWindow::exportSession(const QString& path) {
  return guarded(tr("Export session"), [&] {
    if (!doc_->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    sb::Session session = sessionFromSketch(doc_->displayedTriMesh());
    session.templateMesh = doc_->meshPath().toStdString();
    sb::saveSession(session, path.toStdString());
    log(tr("session written to %1 (%2 curve(s)); repeat it with: sketchbench deform --session %1 --out result.obj")
            .arg(path)
            .arg(session.curves.size()));
  });
}

void MainWindow::showComparisonWindow(const std::vector<sb::GalleryColumn>& columns, const sb::Session& session) {
  if (!compareWindow_) {
    compareWindow_ = new QDialog(this);
    compareWindow_->setObjectName("comparisonWindow");
    compareWindow_->setWindowTitle(tr("Compare MVC / LME / ARAP"));
    auto* layout = new QVBoxLayout(compareWindow_);
    compareGallery_ = new QLabel;
    compareGallery_->setObjectName("comparisonGallery");
    compareGallery_->setAlignment(Qt::AlignCenter);
    auto* scroll = new QScrollArea;
    scroll->setWidget(compareGallery_);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll);
    auto* note = new QLabel(tr("Rows: the sketch camera's view, close up on the sketch, from the side. "
                               "The sketch is drawn in red over the template."));
    note->setWordWrap(true);
    layout->addWidget(note);
  }
  // Tiles as large as the screen allows for three rows and the columns.
  const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1366, 768);
  const int rows = 3, cols = static_cast<int>(columns.size());
  const int tile = std::clamp(std::min((avail.height() - 160) / rows, (avail.width() - 80) / cols), 160, 480);
  if (!galleryRenderer_) galleryRenderer_ = std::make_unique<sb::OffscreenRenderer>();
  const cv::Mat img = sb::deformationGallery(columns, session, tile, *galleryRenderer_);
  cv::Mat rgb;
  cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  compareGallery_->setPixmap(QPixmap::fromImage(QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step),
                                                       QImage::Format_RGB888).copy()));
  compareWindow_->resize(std::min(avail.width(), img.cols + 60), std::min(avail.height(), img.rows + 110));
  compareWindow_->show();
  compareWindow_->raise();
}

void MainWindow::refreshTitle() {
  const QString name = doc_->projectPath().isEmpty() ? tr("Untitled") : QFileInfo(doc_->projectPath()).fileName();
  setWindowTitle(tr("%1%2 - SketchBench").arg(name, undo_->isClean() ? QString() : QStringLiteral(" *")));
}

} // namespace sb::app
