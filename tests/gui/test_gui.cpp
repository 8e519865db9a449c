// The workbench under Xvfb, driven with QTest: the default project opens,
// strokes are drawn and erased with the mouse, every change is undoable,
// properties come from the property table, projects save and load, bad
// files change nothing, and the 3D view is not blank.
#include <random>

#include <QApplication>
#include <QDialog>
#include <QCheckBox>
#include <QScreen>
#include <QLabel>
#include <QPixmap>
#include <QDateTime>
#include <QMenuBar>
#include <QProgressBar>
#include <QToolButton>
#include <QTimer>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QDoubleSpinBox>
#include <QMouseEvent>
#include <QProcess>
#include <QThread>
#include <QListWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <Eigen/Geometry>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include "workbench/filters/pipeline_runner.h"
#include "algorithms/boxes/box_inference.h"
#include "algorithms/retrieval/line_drawing.h"
#include "algorithms/retrieval/sketch_index.h"
#include "workbench/filters/mesh_io.h"
#include "algorithms/contours/occluding_contours.h"
#include "algorithms/skeleton/joint_pairing.h"
#include "datasets/dataset_paths.h"
#include "tests/gui/gui_test_util.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/gui_main.h"
#include "workbench/app/main_window.h"
#include "workbench/app/template_controller.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"
#include <opencv2/imgcodecs.hpp>
#include <QComboBox>
#include <QPushButton>
#include <QLabel>
#include <QSpinBox>
#include "algorithms/boxes/box_strokes.h"
#include "datasets/box_drawings.h"
#include "workbench/app/boxes_controller.h"
#include "workbench/app/hybrid_controller.h"
#include "workbench/app/interaction_mode.h"
#include "workbench/app/property_panel.h"
#include "workbench/app/workspaces.h"
#include "workbench/app/scenario_player.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/status_progress.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/filters/vtk_camera.h"
#include "tests/gui/workbench_fixture.h"

using namespace sb::app;

using sb::test::drag;
using sb::test::grayVariance;
using sb::test::send;
using sb::test::writeShadedSphere;

namespace {


// Figures for the report's reliability section (BUILD/reports/reliability/NAME.json,
// read by evaluation/sections/reliability.cpp): what the last run measured.
// Written into the build tree, never into the sources.
void recordFigures(const QString& name, const QJsonObject& figures) {
  const QString dir = QString(SB_BINARY_DIR) + "/reports/reliability";
  QDir().mkpath(dir);
  QSaveFile f(dir + "/" + name + ".json");
  QJsonObject o = figures;
  o["recorded"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  if (f.open(QIODevice::WriteOnly)) {
    f.write(QJsonDocument(o).toJson());
    f.commit();
  }
}


} // namespace

class WorkbenchTest : public QObject {
  Q_OBJECT
  MainWindow* w = nullptr;
  int initialStrokes = 0;

private slots:
  // A fresh window on the default project for every test: no test sees
  // another's state, and each runs alone as its own ctest entry.
  void init() {
    SB_INIT_DEFAULT_WORKBENCH(w);
    initialStrokes = static_cast<int>(w->document()->sketch().strokes.size());
    QCOMPARE(initialStrokes, 2); // the sample sketch: head and body outline
    QVERIFY(w->document()->hasMesh());
    QCOMPARE(w->document()->sourceMesh().faceCount(), 34986);
    QCOMPARE(w->undoStack()->count(), 0);
  }

  void drawStrokeIsUndoable() {
    SketchPane* pane = w->sketchPane();
    pane->setTool(SketchPane::Tool::Draw);
    drag(pane, QPointF(pane->width() * 0.2, pane->height() * 0.8), QPointF(pane->width() * 0.4, pane->height() * 0.85));
    QCOMPARE(int(w->document()->sketch().strokes.size()), initialStrokes + 1);
    QCOMPARE(w->undoStack()->count(), 1);
    const auto& s = w->document()->sketch().strokes.back();
    QVERIFY(s.points.size() >= 10);
    QVERIFY(s.points.back().time >= s.points.front().time);
    w->undoStack()->undo();
    QCOMPARE(int(w->document()->sketch().strokes.size()), initialStrokes);
    w->undoStack()->redo();
    QCOMPARE(int(w->document()->sketch().strokes.size()), initialStrokes + 1);
  }

  void clickIsNotAStroke() {
    SketchPane* pane = w->sketchPane();
    const int before = int(w->document()->sketch().strokes.size());
    send(pane, QEvent::MouseButtonPress, QPointF(30, 30), Qt::LeftButton);
    send(pane, QEvent::MouseButtonRelease, QPointF(30, 30), Qt::NoButton);
    QCOMPARE(int(w->document()->sketch().strokes.size()), before);
  }

  void eraseStrokeIsUndoable() {
    SketchPane* pane = w->sketchPane();
    const auto& last = w->document()->sketch().strokes.back();
    const QPointF onStroke = pane->toWidget(last.points[last.points.size() / 2].position);
    const int before = int(w->document()->sketch().strokes.size());
    pane->setTool(SketchPane::Tool::Erase);
    send(pane, QEvent::MouseButtonPress, onStroke, Qt::LeftButton);
    send(pane, QEvent::MouseButtonRelease, onStroke, Qt::NoButton);
    QCOMPARE(int(w->document()->sketch().strokes.size()), before - 1);
    w->undoStack()->undo();
    QCOMPARE(int(w->document()->sketch().strokes.size()), before);
    pane->setTool(SketchPane::Tool::Draw);
  }

  void propertyPanelIsGeneratedAndEditsAreUndoable() {
    QTreeWidget* tree = w->pipelineBrowser();
    QTreeWidgetItem* clean = tree->topLevelItem(0)->child(0);
    QVERIFY(clean);
    tree->setCurrentItem(clean);
    QCOMPARE(w->propertyPanel()->editorCount(), int(sb::cleanSchema().fields().size()));
    auto* spin = w->propertyPanel()->findChild<QDoubleSpinBox*>("property_MergeTolerance");
    QVERIFY(spin);
    const int before = w->undoStack()->index();
    spin->setValue(0.02);
    QCOMPARE(w->undoStack()->index(), before + 1);
    auto& table = w->document()->pipeline()[0].provider->properties();
    QCOMPARE(std::get<double>(table.get("MergeTolerance")), 0.02);
    // A 2% merge tolerance really changes the mesh shown.
    const int cleanedVertices = w->document()->displayedTriMesh().vertexCount();
    QVERIFY(cleanedVertices < w->document()->sourceMesh().vertexCount());
    w->undoStack()->undo();
    QCOMPARE(std::get<double>(table.get("MergeTolerance")), 0.0);
    QCOMPARE(spin->value(), 0.0); // the panel follows undo
    QCOMPARE(w->document()->displayedTriMesh().vertexCount(), w->document()->sourceMesh().vertexCount());
  }

  // What the workbench shows, the saved project runs to headless: the same
  // filters with the same properties (sketchbench pipeline run PROJECT).
  void savedPipelineRunsHeadlessToTheSameMesh() {
    QTreeWidget* tree = w->pipelineBrowser();
    tree->setCurrentItem(tree->topLevelItem(0)->child(0));
    auto* spin = w->propertyPanel()->findChild<QDoubleSpinBox*>("property_MergeTolerance");
    QVERIFY(spin);
    spin->setValue(0.02);
    const std::string shown = sb::geometryHash(w->document()->displayedMesh());
    QTemporaryDir dir;
    const QString path = dir.filePath("p.sbproj");
    QVERIFY(w->saveProjectAs(path));
    sb::PipelineRunner runner(sb::pipelineOfProject(sb::loadProject(path.toStdString())));
    runner.run();
    QCOMPARE(runner.graph().nodes.size(), std::size_t(2)); // the mesh and its clean
    QCOMPARE(sb::geometryHash(runner.output("vtkSbMeshClean")), shown);
    // The hash tells meshes apart: undoing the edit shows another mesh.
    w->undoStack()->undo();
    QVERIFY(sb::geometryHash(w->document()->displayedMesh()) != shown);
  }

  // Long work shows its progress in the status bar after 0.3 s, with a Cancel
  // button; the rest of the window is locked meanwhile, and Cancel stops the
  // work, leaving what was there before (here: no relief) and the window usable.
  void longWorkShowsProgressAndCancelLeavesTheDocument() {
    QTemporaryDir dir;
    QVERIFY(writeShadedSphere(dir.filePath("photo.png"), 96, 40, Eigen::Vector3d(0, 0, 1)));
    QVERIFY(w->hybridController()->openReliefPhoto(dir.filePath("photo.png")));
    w->hybridController()->sfsProperties().set("Method", std::string("yang-han"));
    w->hybridController()->sfsProperties().set("Iterations", sb::ParamValue(100000LL)); // minutes of work
    QVERIFY(w->hybridController()->reliefMesh().empty());
    StatusProgress* progress = w->statusProgress();
    QVERIFY(progress && !progress->isVisible());
    bool shownWhileRunning = false, lockedWhileRunning = false, insideScreen = false;
    QTimer::singleShot(800, progress, [&] {
      shownWhileRunning = progress->isVisible() && progress->bar()->value() > 0;
      lockedWhileRunning = !w->menuBar()->isEnabled() && !w->centralWidget()->isEnabled() && progress->cancelButton()->isEnabled();
      const QRect bar(progress->mapToGlobal(QPoint(0, 0)), progress->size());
      insideScreen = w->screen()->geometry().contains(bar);
      QScreen* screen = QGuiApplication::primaryScreen();
      screen->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-progress-screen.png"); // the whole screen, as a person sees it
      QTest::mouseClick(progress->cancelButton(), Qt::LeftButton);
    });
    QVERIFY(!w->hybridController()->computeRelief()); // cancelled: reported, not a result
    QVERIFY(shownWhileRunning);
    QVERIFY(lockedWhileRunning);
    QVERIFY(insideScreen);
    QVERIFY(w->hybridController()->reliefMesh().empty()); // nothing half-made was kept
    QVERIFY(!progress->isVisible());
    QVERIFY(w->menuBar()->isEnabled() && w->centralWidget()->isEnabled());
    QVERIFY(w->logText().contains("cancelled"));
    // The window works on: a short run now succeeds.
    w->hybridController()->sfsProperties().set("Iterations", sb::ParamValue(5LL));
    QVERIFY(w->hybridController()->computeRelief());
    QVERIFY(!w->hybridController()->reliefMesh().empty());
  }

  void saveLoadAndCorruptFilesLoseNothing() {
    QTemporaryDir dir;
    const QString path = dir.filePath("p.sbproj");
    QVERIFY(w->saveProjectAs(path));
    QVERIFY(w->undoStack()->isClean());
    const int strokes = int(w->document()->sketch().strokes.size());
    QFile bad(dir.filePath("bad.sbproj"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{\"format\":\"sketchbench-project\",\"version\":1,\"meshes\":[{\"path\":\"missing.off\"}]}");
    bad.close();
    QVERIFY(!w->openProject(bad.fileName()));
    QCOMPARE(int(w->document()->sketch().strokes.size()), strokes); // unchanged
    QVERIFY(w->document()->hasMesh());
    QVERIFY(!w->openMesh(dir.filePath("nope.obj")));
    QVERIFY(w->document()->hasMesh());
    QVERIFY(w->openProject(path));
    QCOMPARE(int(w->document()->sketch().strokes.size()), strokes);
    QCOMPARE(w->document()->sourceMesh().faceCount(), 34986);
    // Autosave writes a loadable project.
    QVERIFY(w->writeAutosave());
    QVERIFY(QFile::exists(w->autosavePath()));
    QVERIFY(sb::loadProject(w->autosavePath().toStdString()).sketch.strokes.size() == std::size_t(strokes));
    // Export writes the pipeline's output.
    QVERIFY(w->exportMesh(dir.filePath("out.obj")));
    QVERIFY(QFileInfo(dir.filePath("out.obj")).size() > 1000);
  }







  // One tool at a time across the workflows (interaction_mode.h): each tool
  // turned on turns the previous one off, its menu action follows, strokes and
  // clicks go to the tool that is on, and Esc or a workspace switch ends it.
  void everyToolIsExclusiveAcrossWorkflowsAndEscEndsIt() {
    SketchPane* pane = w->sketchPane();
    ModeSwitch* modes = w->modes();
    QVERIFY(modes->current() == nullptr);
    auto* cornerAction = w->findChild<QAction*>("boxMode");
    QVERIFY(cornerAction);
    w->boxesController()->setBoxMode(true);
    QCOMPARE(modes->current()->name(), QString("draw box by corners"));
    QVERIFY(cornerAction->isChecked());
    QCOMPARE(pane->tool(), SketchPane::Tool::Pick);
    QTest::mouseClick(pane, Qt::LeftButton, Qt::NoModifier, pane->toWidget(Eigen::Vector2d(200, 200)).toPoint());
    QCOMPARE(w->boxesController()->pendingBoxCorners(), 1); // the click went to the box tool
    QTest::keyClick(pane, Qt::Key_Backspace); // keys reach the tool too: Backspace takes the corner back
    QCOMPARE(w->boxesController()->pendingBoxCorners(), 0);
    QTest::mouseClick(pane, Qt::LeftButton, Qt::NoModifier, pane->toWidget(Eigen::Vector2d(200, 200)).toPoint());
    QCOMPARE(w->boxesController()->pendingBoxCorners(), 1);
    // A primitive tool takes over: the box tool ends (its corner dropped) and its action is unchecked.
    w->hybridController()->setPrimitiveTool("cylinder");
    QCOMPARE(w->hybridController()->primitiveTool(), QString("cylinder"));
    QVERIFY(!cornerAction->isChecked());
    QCOMPARE(w->boxesController()->pendingBoxCorners(), 0);
    QCOMPARE(pane->tool(), SketchPane::Tool::Draw);
    const std::size_t strokes = w->document()->sketch().strokes.size();
    drag(pane, pane->toWidget(Eigen::Vector2d(300, 300)), pane->toWidget(Eigen::Vector2d(420, 330)));
    QCOMPARE(int(w->document()->primitives().size()), 1); // the stroke became a cylinder
    QCOMPARE(w->document()->sketch().strokes.size(), strokes);
    // A sculpt tool, then a template tool: each ends the one before.
    w->boxesController()->setSculptTool(sb::SculptOp::Bend);
    QCOMPARE(w->hybridController()->primitiveTool(), QString());
    QCOMPARE(modes->current()->name(), QString::fromLatin1(sb::sculptOpName(sb::SculptOp::Bend)));
    w->templateController()->setAnchorMode(true);
    QCOMPARE(modes->current()->name(), QString("add anchor pairs"));
    QCOMPARE(pane->tool(), SketchPane::Tool::Pick);
    // Esc ends it; strokes are sketch strokes again.
    w->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w));
    QTest::keyClick(w, Qt::Key_Escape);
    QVERIFY(modes->current() == nullptr);
    QCOMPARE(pane->tool(), SketchPane::Tool::Draw);
    drag(pane, pane->toWidget(Eigen::Vector2d(300, 400)), pane->toWidget(Eigen::Vector2d(420, 430)));
    QCOMPARE(w->document()->sketch().strokes.size(), strokes + 1);
    QCOMPARE(int(w->document()->primitives().size()), 1);
    // Switching workspaces ends the tool of the one left.
    w->setWorkspace(Workspace::Boxes);
    w->boxesController()->setBoxStrokeMode(true);
    QVERIFY(modes->current() != nullptr);
    w->setWorkspace(Workspace::Hybrid);
    QVERIFY(modes->current() == nullptr);
    QVERIFY(!w->findChild<QAction*>("boxStrokeMode")->isChecked());
  }

  void scenarioModelsTheChunkyManInTheTemplateWorkspaceInOneUndo() {
    // File > Scenario > Open chunky-man on a new project: the man opened in his front view, the sample's
    // strokes in the sketch pane, Template > Model from sketch; one undo step takes it all back.
    w->document()->newProject();
    w->undoStack()->clear();
    ScenarioPlayer* player = w->scenarioPlayer();
    QVERIFY(player->open("chunky-man"));
    QCOMPARE(w->workspace(), Workspace::Template);
    QCOMPARE(player->stepCount(), 1);
    QVERIFY(player->runToEnd());
    QCOMPARE(w->undoStack()->index(), 1);
    QCOMPARE(int(w->document()->sketch().strokes.size()) >= 2, true);
    const auto& run = w->templateController()->lastModelRun();
    QVERIFY2(run.iou > 0.8, qPrintable(QString("silhouette overlap %1").arg(run.iou)));
    QVERIFY2(run.fitMeanPx < 10, qPrintable(QString("fit %1 px").arg(run.fitMeanPx)));
    QTest::qWait(200);
    QVERIFY(grayVariance(w->modelView()->grabFramebuffer()) > 50.0);
    QVERIFY(w->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-scenario-template-screen.png"));
    QVERIFY(player->previous());
    QVERIFY(!w->document()->hasMesh());
    QVERIFY(w->document()->sketch().strokes.empty());
  }

  void scenarioBuildsTheBodybuilderInTheHybridWorkspaceAsTheHeadlessRunDoes() {
    // File > Scenario > Open bodybuilder on a new project: the primitive tools and their strokes, the section
    // editor, Mirror, Build base mesh, the relief's photo, a painting click and Transfer detail, one undo step each.
    w->document()->newProject();
    w->undoStack()->clear();
    ScenarioPlayer* player = w->scenarioPlayer();
    QVERIFY(player->open("bodybuilder"));
    QCOMPARE(w->workspace(), Workspace::Hybrid);
    const int steps = player->stepCount();
    QVERIFY(player->next()); // the torso's stroke
    QCOMPARE(int(w->document()->primitives().size()), 1);
    QVERIFY(player->runToEnd());
    QCOMPARE(player->nextStep(), steps);
    QCOMPARE(int(w->document()->primitives().size()), 11);
    QCOMPARE(w->undoStack()->index(), steps); // one undo step per scenario step
    // The same character as `sketchbench scenario run bodybuilder`: the same commands on the same input.
    const sb::ScenarioRun headless = sb::runScenario(player->scenario());
    const sb::TriMesh& shown = w->document()->sourceMesh();
    QCOMPARE(shown.vertexCount(), headless.character.vertexCount());
    QCOMPARE(shown.faceCount(), headless.character.faceCount());
    // CGAL's union numbers its vertices in no fixed order, so the two meshes are compared as sets of points.
    const auto sortedRows = [](const Eigen::MatrixX3d& V) {
      std::vector<Eigen::Vector3d> rows(static_cast<std::size_t>(V.rows()));
      for (Eigen::Index k = 0; k < V.rows(); ++k) rows[static_cast<std::size_t>(k)] = V.row(k);
      std::sort(rows.begin(), rows.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
      });
      return rows;
    };
    const auto a = sortedRows(shown.V), b = sortedRows(headless.character.V);
    double worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k] - b[k]).norm());
    QVERIFY2(worst < 1e-6, qPrintable(QString("the workbench's detailed mesh is %1 px from the headless run's").arg(worst)));
    const sb::MeshReport rep = sb::validateMesh(shown);
    QVERIFY(rep.closed() && rep.manifold());
    QTest::qWait(200);
    QVERIFY(grayVariance(w->modelView()->grabFramebuffer()) > 50.0);
    QVERIFY(w->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-scenario-hybrid-screen.png"));
    // Previous step: the transfer undone, the base mesh back; undoing everything leaves the empty project.
    QVERIFY(player->previous());
    QCOMPARE(player->nextStep(), steps - 1);
    QVERIFY(w->document()->sourceMesh().vertexCount() < headless.character.vertexCount());
    while (w->undoStack()->index() > 0) w->undoStack()->undo();
    QVERIFY(w->document()->primitives().empty());
    QCOMPARE(player->nextStep(), 0);
  }

  void scenarioReplaysTheBoxyFigureStepByStepWithUndo() {
    // File > Scenario > Open boxy-figure, a step, then the rest; the figure is built
    // as a person builds it, every step one undo.
    // On a new, empty project (File > New project), as a newcomer would watch it.
    w->document()->newProject();
    w->undoStack()->clear();
    ScenarioPlayer* player = w->scenarioPlayer();
    QVERIFY(player != nullptr);
    QVERIFY(!player->open("no-such-scenario"));
    QVERIFY(player->open("boxy-figure"));
    QCOMPARE(w->workspace(), Workspace::Boxes);
    const int steps = player->stepCount();
    QVERIFY(steps >= 20);
    const int start = w->undoStack()->index();
    QVERIFY(player->next());
    QCOMPARE(int(w->document()->boxes().size()), 1);
    QCOMPARE(w->undoStack()->index(), start + 1);
    QVERIFY(player->runToEnd());
    QCOMPARE(player->nextStep(), steps);
    QVERIFY(!player->next()); // at the end
    const auto& parts = w->document()->boxes();
    QCOMPARE(int(parts.size()), 16);
    int roots = 0, muscles = 0;
    for (const auto& p : parts) roots += p.parent < 0, muscles += !p.muscle.empty();
    QCOMPARE(roots, 1);
    QCOMPARE(muscles, 5);
    QCOMPARE(w->undoStack()->index(), start + steps); // one undo step per scenario step
    // The same character as the headless run (sketchbench scenario run): the same boxes.
    const sb::ScenarioRun headless = sb::runScenario(player->scenario());
    for (std::size_t i = 0; i < parts.size(); ++i)
      QVERIFY2((parts[i].box.lengths - headless.parts[i].box.lengths).norm() < 1e-6 &&
                   (parts[i].box.rotation - headless.parts[i].box.rotation).norm() < 1e-6,
               qPrintable(QString("part %1").arg(i)));
    QTest::qWait(200);
    QVERIFY(grayVariance(w->modelView()->grabFramebuffer()) > 50.0);
    QVERIFY(w->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-scenario-screen.png"));
    // Previous step: the last step (the leg's spline) undone; Edit > Undo past a step steps the player back too.
    const Eigen::Matrix3d posed = parts[4].box.rotation; // the left thigh, drawn fifth
    QVERIFY(player->previous());
    QCOMPARE(player->nextStep(), steps - 1);
    QVERIFY(!w->document()->boxes()[4].box.rotation.isApprox(posed, 1e-9));
    w->undoStack()->undo();
    QCOMPARE(player->nextStep(), steps - 2);
    QVERIFY(player->next()); // and on again from there
    QCOMPARE(player->nextStep(), steps - 1);
    while (w->undoStack()->index() > start) w->undoStack()->undo();
    QVERIFY(w->document()->boxes().empty());
    QCOMPARE(player->nextStep(), 0);
  }




  // Soak: a long run of seeded random actions (mouse strokes,
  // primitives, mirror, transforms, levels, undo/redo, saves with a reload
  // check, the occasional union); then undo back to the start must restore the
  // document exactly. RSS at start and end is printed (the undo history keeps
  // every state by design, so it is a figure, bounded loosely, not flat).
  // SKETCHBENCH_SOAK_ACTIONS sets the count (default 1500).
  void soakRandomActionsUndoToTheStart() {
    bool ok = false;
    const int actions = qEnvironmentVariableIsSet("SKETCHBENCH_SOAK_ACTIONS") ? qEnvironmentVariableIntValue("SKETCHBENCH_SOAK_ACTIONS", &ok) : 1500;
    const auto rss = [] {
      QFile f("/proc/self/status");
      if (!f.open(QIODevice::ReadOnly)) return -1.0;
      for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:")) return line.mid(6).trimmed().split(' ').front().toDouble() / 1024.0;
      return -1.0;
    };
    const int start = w->undoStack()->index();
    const sb::Sketch sketchBefore = w->document()->sketch();
    const sb::TriMesh meshBefore = w->document()->sourceMesh();
    const auto boxesBefore = w->document()->boxes().size();
    QTemporaryDir dir;
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> coord(120, 620);
    std::uniform_int_distribution<int> pick(0, 99);
    const auto randomLine = [&] {
      sb::Polyline2 p;
      const Eigen::Vector2d a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
      for (int k = 0; k <= 12; ++k) p.points.push_back(a + (b - a) * (k / 12.0));
      return p;
    };
    SketchPane* pane = w->sketchPane();
    const double rssStart = rss();
    int done = 0, refused = 0, saves = 0, unions = 0;
    for (int i = 0; i < actions; ++i) {
      const int r = pick(rng);
      const int prims = static_cast<int>(w->document()->primitives().size());
      bool result = true;
      if (r < 12) { // a stroke drawn with the mouse
        w->hybridController()->setPrimitiveTool("");
        const sb::Polyline2 l = randomLine();
        drag(pane, pane->toWidget(l.points.front()), pane->toWidget(l.points.back()), 4);
      } else if (r < 36 && prims < 10) {
        static const char* types[] = {"cylinder", "ellipsoid", "box"};
        result = w->hybridController()->addPrimitiveFromStroke(types[r % 3], randomLine());
      } else if (r < 58) {
        if (w->undoStack()->index() > start) w->undoStack()->undo();
      } else if (r < 70) {
        if (w->undoStack()->canRedo()) w->undoStack()->redo();
      } else if (r < 76 && prims > 1) {
        w->hybridController()->selectPrimitives({r % prims});
        result = prims < 10 ? w->hybridController()->mirrorSelectedPrimitives() : w->hybridController()->deleteSelectedPrimitives();
      } else if (r < 84 && prims > 0) {
        w->hybridController()->selectPrimitives({r % prims});
        result = w->hybridController()->transformSelectedPrimitives(Eigen::Vector3d(r % 7 - 3, r % 5 - 2, 0), 1.0 + 0.01 * (r % 3));
      } else if (r < 92 && prims > 0) {
        result = w->hybridController()->setPrimitiveSubdivisions(r % prims, r % 6);
      } else if (r < 97) {
        const QString path = dir.filePath(QString("soak-%1.sbproj").arg(saves % 2));
        result = w->saveProjectAs(path);
        Document check;
        check.loadProject(path); // throws (fails the test) when a saved project does not load
        QCOMPARE(check.primitives().size(), w->document()->primitives().size());
        ++saves;
      } else if (prims > 0 && unions < 8) {
        result = w->hybridController()->buildBaseMesh(); // a random set of primitives may be refused (self-intersecting): then nothing changes
        ++unions;
      }
      ++done;
      refused += !result;
    }
    while (w->undoStack()->index() > start) w->undoStack()->undo();
    const double rssEnd = rss();
    std::printf("soak: %d actions (%d refused with a reason, %d saves, %d unions), RSS %.0f -> %.0f MiB\n", done, refused, saves, unions,
                rssStart, rssEnd);
    QCOMPARE(w->document()->sketch().strokes.size(), sketchBefore.strokes.size());
    for (std::size_t s = 0; s < sketchBefore.strokes.size(); ++s)
      QCOMPARE(w->document()->sketch().strokes[s].points.size(), sketchBefore.strokes[s].points.size());
    QVERIFY(w->document()->primitives().empty());
    QCOMPARE(w->document()->boxes().size(), boxesBefore);
    QVERIFY(w->document()->sourceMesh().V == meshBefore.V);
    QVERIFY(w->document()->sourceMesh().F == meshBefore.F);
    QVERIFY(rssEnd - rssStart < 1024.0); // the history of every state, not a leak per action
    recordFigures("soak", {{"actions", done}, {"refused", refused}, {"saves", saves}, {"unions", unions},
                           {"rss_start_mib", rssStart}, {"rss_end_mib", rssEnd}, {"undo_to_start_exact", true}});
  }

  void screenshotShowsSketchAndModel() {
    QTest::qWait(300);
    const QImage view = w->modelView()->grabFramebuffer();
    QVERIFY(!view.isNull());
    const double var = grayVariance(view);
    QVERIFY2(var > 50.0, qPrintable(QString("3D view looks blank (variance %1)").arg(var)));
    // The character is drawn in the middle of the view: its colour differs from the background gradient.
    const QColor centre = view.pixelColor(view.width() / 2, view.height() / 2);
    QVERIFY2(qAbs(centre.red() - centre.blue()) > 10, "no mesh at the centre of the 3D view");
    QVERIFY(w->qualityChart()->plotCount() >= 1);
    const QImage shot = w->grab().toImage();
    const QString out = QString(SB_BINARY_DIR) + "/gui-test-screenshot.png";
    QVERIFY(shot.save(out));
    QVERIFY(grayVariance(w->sketchPane()->grab().toImage()) > 10.0);
  }

  // Autosave under SIGKILL: a child workbench (this binary in
  // --autosave-worker mode) adds large strokes and autosaves after each, and
  // is killed at a random moment, many times over the same state folder. After
  // every kill the autosave must load and be a state the worker had, never a
  // torn mix; then recovery opens it as the unsaved state of the project it
  // came from, saving writes that project and removes the autosave, and
  // `sketchbench gui --recover` does the same from the command line.
  void autosaveSurvivesSigkillAndIsRecovered() {
    QTemporaryDir dir;
    const QString state = dir.filePath("state"), project = QFileInfo(dir.filePath("work.sbproj")).absoluteFilePath();
    QVERIFY(QDir().mkpath(state));
    const QString autosave = QDir(state).filePath("autosave.sbproj");
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SKETCHBENCH_STATE_DIR", state);
    std::mt19937 rng(23);
    std::uniform_int_distribution<int> delayMs(0, 900);
    const int trials = 12;
    int intact = 0, interrupted = 0, maxStrokes = 0;
    for (int t = 0; t < trials; ++t) {
      QProcess worker;
      worker.setProcessEnvironment(env);
      worker.start(QCoreApplication::applicationFilePath(), {"--autosave-worker", project});
      QVERIFY(worker.waitForStarted(10000));
      QByteArray out;
      while (!out.contains("autosaved") && worker.state() == QProcess::Running) {
        worker.waitForReadyRead(20000);
        out += worker.readAllStandardOutput();
      }
      QVERIFY2(out.contains("autosaved"), qPrintable("the worker did not autosave: " + worker.readAllStandardError()));
      QThread::msleep(delayMs(rng));
      worker.kill(); // SIGKILL
      QVERIFY(worker.waitForFinished(10000));
      for (const QString& f : QDir(state).entryList({".autosave.sbproj.tmp*"}, QDir::Files | QDir::Hidden)) {
        ++interrupted; // a save in flight when the kill came: its temporary file is all it lost
        QFile::remove(QDir(state).filePath(f));
      }
      const sb::Project q = sb::loadProject(autosave.toStdString()); // throws (fails) if torn
      QCOMPARE(QString::fromStdString(q.autosaveOf), project);
      QVERIFY(!q.sketch.strokes.empty());
      for (std::size_t k = 0; k < q.sketch.strokes.size(); ++k) { // stroke k of the worker's run, whole
        const auto& pts = q.sketch.strokes[k].points;
        QCOMPARE(int(pts.size()), 3000);
        QCOMPARE(pts.back().position.x(), double(k));
      }
      maxStrokes = std::max(maxStrokes, int(q.sketch.strokes.size()));
      ++intact;
    }
    std::printf("autosave kill trials: %d, %d intact, %d interrupted saves, up to %d strokes (%.1f MB)\n", trials, intact,
                interrupted, maxStrokes, QFileInfo(autosave).size() / 1e6);
    QCOMPARE(intact, trials);
    recordFigures("autosave_kill", {{"trials", trials}, {"intact", intact}, {"failures", trials - intact},
                                    {"interrupted_saves", interrupted}, {"max_strokes", maxStrokes},
                                    {"autosave_mb", QFileInfo(autosave).size() / 1e6}});

    // Recovery in this process, pointed at the same state folder.
    const QByteArray oldState = qgetenv("SKETCHBENCH_STATE_DIR");
    qputenv("SKETCHBENCH_STATE_DIR", state.toUtf8());
    {
      const sb::Project saved = sb::loadProject(autosave.toStdString());
      MainWindow r;
      r.setInteractive(false);
      QVERIFY(r.recoverAutosave());
      QCOMPARE(r.document()->sketch().strokes.size(), saved.sketch.strokes.size());
      QCOMPARE(r.document()->projectPath(), project);
      QVERIFY(!r.undoStack()->isClean());
      QVERIFY(r.windowTitle().startsWith("work.sbproj *"));
      QVERIFY(!r.saveProjectAs(autosave)); // refused: the autosave is no place to keep work
      QVERIFY(QFile::exists(autosave));
      QVERIFY(r.saveProjectAs(r.document()->projectPath()));
      QVERIFY(!QFile::exists(autosave));
      const sb::Project kept = sb::loadProject(project.toStdString());
      QCOMPARE(kept.sketch.strokes.size(), saved.sketch.strokes.size());
      QVERIFY(kept.autosaveOf.empty()); // only autosaves say where they came from

      // The command line: a scripted run recovers with --recover, and keeps the
      // autosave when it quits with the recovered changes unsaved.
      QVERIFY(r.recoverAutosave() == false); // nothing left to recover
      sb::Project again = kept;
      again.autosaveOf = project.toStdString();
      again.sketch.strokes.pop_back();
      sb::saveProject(again, autosave.toStdString());
      QProcess gui;
      gui.setProcessEnvironment(env);
      gui.start(QString(SB_BINARY_DIR) + "/workbench/cli/sketchbench", {"gui", "--recover", "--quit-after", "200"});
      QVERIFY(gui.waitForFinished(60000));
      const QString said = gui.readAllStandardOutput();
      QCOMPARE(gui.exitCode(), 0);
      QVERIFY2(said.contains("recovered the autosave") && said.contains(project), qPrintable(said));
      QVERIFY(QFile::exists(autosave));
      QCOMPARE(sb::loadProject(autosave.toStdString()).sketch.strokes.size(), again.sketch.strokes.size());

      // A corrupt autosave: recovery is refused, the window keeps what it had, the file stays.
      QFile broken(autosave);
      QVERIFY(broken.open(QIODevice::WriteOnly | QIODevice::Truncate));
      broken.write("{\"format\": \"sketchbench-project\", \"version\": 2, \"sketch\": ");
      broken.close();
      MainWindow c;
      c.setInteractive(false);
      QVERIFY(!c.recoverAutosave());
      QVERIFY(c.document()->sketch().strokes.empty());
      QVERIFY(c.undoStack()->isClean());
      QVERIFY(QFile::exists(autosave));
    }
    qputenv("SKETCHBENCH_STATE_DIR", oldState);
  }


  void cleanup() {
    delete w;
    w = nullptr;
  }
};

namespace {
// The child of autosaveSurvivesSigkillAndIsRecovered: a workbench on an
// untitled project saved as PROJECT, then one 3000-point stroke after another
// (stroke k at x = k), autosaved three times after each, until it is killed.
int autosaveWorker(const QString& project) {
  MainWindow w;
  w.setInteractive(false);
  if (!w.saveProjectAs(project)) return 2;
  for (int k = 0;; ++k) {
    sb::Stroke s;
    for (int i = 0; i < 3000; ++i) s.points.push_back({Eigen::Vector2d(k, 0.25 * i), 0.01 * i, 1.0});
    w.undoStack()->push(new AddStrokeCommand(w.document(), s));
    for (int again = 0; again < 3; ++again) // as the timer does while the user pauses: saves dominate the run
      if (!w.writeAutosave()) return 3;
    std::printf("autosaved %d\n", k + 1);
    std::fflush(stdout);
  }
}
} // namespace

int main(int argc, char** argv) {
  setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  if (argc == 3 && QByteArray(argv[1]) == "--autosave-worker") return autosaveWorker(QString::fromLocal8Bit(argv[2]));
  WorkbenchTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_gui.moc"
