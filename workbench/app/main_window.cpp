#include "workbench/app/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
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
#include <vtkRenderer.h>

#include "algorithms/core/error.h"
#include <QScreen>
#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include "evaluation/mesh_quality.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/boxes_controller.h"
#include "workbench/app/hybrid_controller.h"
#include "workbench/app/template_controller.h"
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
  buildWorkspaces();
  view_->installEventFilter(this);
  sketch_->installEventFilter(this);

  connect(sketch_, &SketchPane::strokeDrawn, this, [this](const sb::Stroke& s) { strokeFinished(s); });
  connect(sketch_, &SketchPane::canvasClicked, this, [this](const QPointF& c) { modes_->sketchClick(Eigen::Vector2d(c.x(), c.y())); });
  connect(sketch_, &SketchPane::eraseRequested, this,
          [this](const std::vector<int>& idx) { undo_->push(new EraseStrokesCommand(doc_, idx)); });
  connect(doc_, &Document::meshChanged, this, [this](bool reset) {
    refreshMeshView(reset);
    refreshEvaluation();
  });
  connect(doc_, &Document::sketchChanged, this, [this] { refreshSketchChart(); });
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

void MainWindow::buildWorkspaces() {
  Workspaces::Docks docks;
  docks.tools = {templates_->dock(), hybrid_->dock(), boxes_->dock(), retrieval_->dock()};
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
  templates_ = new TemplateController(ch);
  addDockWidget(Qt::LeftDockWidgetArea, templates_->dock());
  menuBar()->addMenu(templates_->menu());
  modes_->setViewFallback(templates_->viewFallback());
  boxes_ = new BoxesController(ch);
  addDockWidget(Qt::LeftDockWidgetArea, boxes_->dock());
  menuBar()->addMenu(boxes_->menu());
  hybrid_ = new HybridController(ch);
  addDockWidget(Qt::LeftDockWidgetArea, hybrid_->dock());
  menuBar()->addMenu(hybrid_->menu());
  retrieval_ = new RetrievalController(ch, [this] { setWorkspace(Workspace::Retrieval); });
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

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // Keys in the sketch pane or the 3D view go to the tool that is on first (e.g. Backspace drops a box's last corner).
  if ((watched == view_ || watched == sketch_) && event->type() == QEvent::KeyPress && modes_->key(*static_cast<QKeyEvent*>(event)))
    return true;
  auto* me = dynamic_cast<QMouseEvent*>(event);
  if (watched != view_ || !me) return QMainWindow::eventFilter(watched, event);
  const qreal dpr = view_->devicePixelRatioF();
  const Eigen::Vector2d viewPx(me->position().x() * dpr, me->position().y() * dpr); // y down, as sb::Camera
  if (modes_->viewMouse(*me, viewPx)) return true;
  return QMainWindow::eventFilter(watched, event);
}


void MainWindow::lockForTask(bool busy) {
  menuBar()->setEnabled(!busy);
  if (centralWidget()) centralWidget()->setEnabled(!busy);
  for (QDockWidget* d : findChildren<QDockWidget*>()) d->setEnabled(!busy);
  for (QToolBar* t : findChildren<QToolBar*>()) t->setEnabled(!busy);
}

void MainWindow::refreshTitle() {
  const QString name = doc_->projectPath().isEmpty() ? tr("Untitled") : QFileInfo(doc_->projectPath()).fileName();
  setWindowTitle(tr("%1%2 - SketchBench").arg(name, undo_->isClean() ? QString() : QStringLiteral(" *")));
}

} // namespace sb::app
