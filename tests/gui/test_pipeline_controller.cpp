// The pipeline browser and the Filters menu (PipelineController) under Xvfb,
// driven as a user drives them: the Add filter dialog's search, filters added
// below the selection, an input chooser for a filter with several inputs,
// branches, bypass, show and hide, "Model with this output", removal refused
// while a stage is read, every edit undoable, and the graph saved in the
// project and run headless to the same geometry.
#include <QApplication>
#include <QDialogButtonBox>
#include <functional>
#include <QComboBox>
#include <QDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScreen>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <nlohmann/json.hpp>
#include <vtkPolyData.h>

#include "algorithms/core/file_util.h"
#include "workbench/project/project.h"
#include "datasets/dataset_paths.h"
#include "datasets/template_meshes.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/gui_main.h"
#include "workbench/app/main_window.h"
#include "workbench/app/pipeline_controller.h"
#include "workbench/app/property_panel.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/filters/pipeline_runner.h"
#include "workbench/filters/template_pipeline.h"
#include "workbench/filters/vtk_conversions.h"
#include "algorithms/core/session.h"
#include "tests/gui/workbench_fixture.h"

using namespace sb::app;

namespace {

// The visible, enabled filter entries of the Add filter dialog's list.
QStringList offered(QDialog* d, bool enabledOnly) {
  QStringList out;
  auto* list = d->findChild<QTreeWidget*>("filterList");
  for (int c = 0; c < list->topLevelItemCount(); ++c)
    for (int i = 0; i < list->topLevelItem(c)->childCount(); ++i) {
      QTreeWidgetItem* it = list->topLevelItem(c)->child(i);
      if (it->isHidden() || list->topLevelItem(c)->isHidden()) continue;
      if (enabledOnly && !(it->flags() & Qt::ItemIsEnabled)) continue;
      out << it->data(0, Qt::UserRole + 1).toString();
    }
  return out;
}

QTreeWidgetItem* itemOfStage(QTreeWidget* tree, int stage) {
  std::function<QTreeWidgetItem*(QTreeWidgetItem*)> find = [&](QTreeWidgetItem* it) -> QTreeWidgetItem* {
    if (it->data(0, Qt::UserRole).toInt() == stage) return it;
    for (int i = 0; i < it->childCount(); ++i)
      if (QTreeWidgetItem* f = find(it->child(i))) return f;
    return nullptr;
  };
  for (int i = 0; i < tree->topLevelItemCount(); ++i)
    if (QTreeWidgetItem* f = find(tree->topLevelItem(i))) return f;
  return nullptr;
}

} // namespace

class PipelineControllerTest : public QObject {
  Q_OBJECT
  MainWindow* w = nullptr;
  PipelineController* pc = nullptr;
  Document* doc = nullptr;

  QString logText() const { return w->findChild<QPlainTextEdit*>("logPanel")->toPlainText(); }

private slots:
  void init() {
    SB_INIT_DEFAULT_WORKBENCH(w);
    pc = w->pipelineController();
    doc = w->document();
    QCOMPARE(int(doc->pipeline().size()), 1); // the default project: man.off through a mesh clean
    QCOMPARE(doc->resultStage(), 0);
  }

  // Filters > Add filter: the search narrows the list to what matches; a
  // filter whose input no stage gives is listed but unavailable, with the
  // reason; Enter adds the match below the selected stage, and undo takes it away.
  void searchAddsTheFilterBelowTheSelectionAndUndoRemovesIt() {
    pc->browser()->setCurrentItem(pc->browser()->topLevelItem(0)->child(0)); // the mesh clean
    QDialog* d = pc->makeAddFilterDialog();
    d->show();
    QCOMPARE(offered(d, false).size(), int(sb::filterRegistry().size()));
    auto* search = d->findChild<QLineEdit*>("filterSearch");
    QTest::keyClicks(search, "occluding");
    QCOMPARE(offered(d, false), QStringList{"vtkSbOccludingContours"});
    search->clear();
    QTest::keyClicks(search, "shading");
    QCOMPARE(offered(d, false), QStringList{"vtkSbShapeFromShading"});
    QVERIFY(offered(d, true).isEmpty()); // it reads an image, and no stage gives one
    QVERIFY(pc->unavailableReason("vtkSbShapeFromShading").find("needs a vtkImageData input") != std::string::npos);
    QVERIFY(pc->unavailableReason("vtkSbContourCorrespondence").empty());
    search->clear();
    QTest::keyClicks(search, "zzzz");
    QVERIFY(offered(d, false).isEmpty());
    QVERIFY(!d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
    search->clear();
    QTest::keyClicks(search, "occluding");
    QTest::keyClick(search, Qt::Key_Return);
    QVERIFY(!d->isVisible());
    delete d;

    QCOMPARE(int(doc->pipeline().size()), 2);
    const PipelineStage& st = doc->pipeline()[1];
    QCOMPARE(QString::fromStdString(st.type), QString("vtkSbOccludingContours"));
    QCOMPARE(QString::fromStdString(st.inputs.at(0).at(0).node), QString("vtkSbMeshClean"));
    QCOMPARE(doc->resultStage(), 0); // the modelling mesh stays the clean one
    // In the browser it sits under the clean stage, selected, its properties in the panel.
    QTreeWidgetItem* item = itemOfStage(pc->browser(), 1);
    QVERIFY(item && item->parent() == pc->browser()->topLevelItem(0)->child(0));
    QCOMPARE(pc->selectedStage(), 1);
    QCOMPARE(w->propertyPanel()->editorCount(), int(st.provider->properties().specs().size()));
    QVERIFY(item->text(2).endsWith("lines"));
    QCOMPARE(pc->stageActorCount(), 1); // its lines over the man

    w->undoStack()->undo();
    QCOMPARE(int(doc->pipeline().size()), 1);
    QCOMPARE(pc->stageActorCount(), 0);
    w->undoStack()->redo();
    QCOMPARE(int(doc->pipeline().size()), 2);

    // A screen-level picture (docs/user-guide.md): the man with his occluding
    // contours, and the Add filter dialog searching over the sketch pane.
    QDialog* add = pc->makeAddFilterDialog();
    add->show();
    add->move(w->sketchPane()->mapToGlobal(QPoint(40, 40)));
    QTest::keyClicks(add->findChild<QLineEdit*>("filterSearch"), "contour");
    QTest::qWait(200);
    QVERIFY(QGuiApplication::primaryScreen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-pipeline-editor-screen.png"));
    delete add;
  }

  // Sources need no input; a filter with a repeatable input gets the input
  // chooser; "Model with this output" makes the union the mesh the workflows
  // use; the saved project runs headless to the same geometry.
  void aBranchOfPrimitivesUnionsAndRunsHeadlessToTheSameMesh() {
    QVERIFY(pc->addFilter("vtkSbEllipsoid", {}));
    QVERIFY(pc->addFilter("vtkSbBox", {}));
    QCOMPARE(pc->browser()->topLevelItemCount(), 3); // the mesh and the two sources
    QDialog* d = pc->makeInputDialog("vtkSbPrimitiveUnion", {});
    auto* list = d->findChild<QListWidget*>("input_0");
    QVERIFY(list);
    QCOMPARE(list->count(), 4); // man.off, its clean, the ellipsoid, the box
    for (int i = 0; i < list->count(); ++i)
      if (list->item(i)->text().contains("Ellipsoid") || list->item(i)->text().contains("Box"))
        list->item(i)->setCheckState(Qt::Checked);
    const auto inputs = PipelineController::chosenInputs(d);
    delete d;
    QCOMPARE(int(inputs.size()), 1);
    QCOMPARE(int(inputs[0].size()), 2);
    QVERIFY(pc->addFilter("vtkSbPrimitiveUnion", inputs));
    const int u = doc->stageIndex("vtkSbPrimitiveUnion");
    QVERIFY(u >= 0);
    auto* out = vtkPolyData::SafeDownCast(doc->stageOutput(u));
    QVERIFY(out && out->GetNumberOfPolys() > 0);

    const int steps = w->undoStack()->index();
    bool inBar = false;
    for (QAction* a : w->menuBar()->actions()) inBar = inBar || a->menu() == pc->menu();
    QVERIFY(inBar);
    for (QAction* a : pc->menu()->actions())
      if (a->text().contains("Model with this output")) a->trigger();
    QCOMPARE(w->undoStack()->index(), steps + 1);
    QCOMPARE(doc->resultStage(), u);
    QCOMPARE(doc->displayedTriMesh().faceCount(), int(out->GetNumberOfPolys()));

    QTemporaryDir dir;
    const QString path = dir.filePath("graph.sbproj");
    QVERIFY(w->saveProjectAs(path));
    sb::PipelineRunner runner(sb::pipelineOfProject(sb::loadProject(path.toStdString())));
    runner.run();
    QCOMPARE(sb::geometryHash(runner.output("vtkSbPrimitiveUnion")), sb::geometryHash(doc->displayedMesh()));
    // And it opens again as the same graph.
    QVERIFY(w->openProject(path));
    QCOMPARE(int(doc->pipeline().size()), 4);
    QCOMPARE(doc->resultStage(), doc->stageIndex("vtkSbPrimitiveUnion"));
    QCOMPARE(QString::fromStdString(doc->pipeline()[3].inputs[0][1].node), QString("vtkSbBox"));

  }

  // A stage that another reads cannot be removed (the log names the reader
  // and no undo step is made); removing a leaf is undone with its properties.
  void removalIsRefusedWhileAStageIsReadAndUndoBringsItBack() {
    pc->browser()->setCurrentItem(pc->browser()->topLevelItem(0)->child(0));
    QVERIFY(pc->addFilter("vtkSbMeshClean", pc->defaultInputs("vtkSbMeshClean")));
    QCOMPARE(QString::fromStdString(doc->pipeline()[1].inputs[0][0].node), QString("vtkSbMeshClean"));
    QCOMPARE(QString::fromStdString(doc->pipeline()[1].id), QString("vtkSbMeshClean-2"));
    doc->pipeline()[1].provider->properties().set("MergeTolerance", 0.03);
    const int steps = w->undoStack()->count();
    pc->browser()->setCurrentItem(itemOfStage(pc->browser(), 0));
    QAction* remove = nullptr;
    for (QAction* a : pc->menu()->actions())
      if (a->text().contains("Remove")) remove = a;
    QVERIFY(remove && remove->isEnabled());
    remove->trigger();
    QCOMPARE(w->undoStack()->count(), steps);
    QCOMPARE(int(doc->pipeline().size()), 2);
    QVERIFY2(logText().contains("feeds Mesh clean ('vtkSbMeshClean-2')"), qPrintable(logText()));

    pc->browser()->setCurrentItem(itemOfStage(pc->browser(), 1));
    remove->trigger();
    QCOMPARE(int(doc->pipeline().size()), 1);
    w->undoStack()->undo();
    QCOMPARE(int(doc->pipeline().size()), 2);
    QCOMPARE(std::get<double>(doc->pipeline()[1].provider->properties().get("MergeTolerance")), 0.03);
  }

  // The Shown column hides and shows a stage's actor; the first column
  // bypasses a stage (the man shown unclean); both are undo steps.
  void showHideAndBypassAreUndoStepsThatChangeTheView() {
    pc->browser()->setCurrentItem(pc->browser()->topLevelItem(0)->child(0));
    QVERIFY(pc->addFilter("vtkSbOccludingContours", pc->defaultInputs("vtkSbOccludingContours")));
    QCOMPARE(pc->stageActorCount(), 1);
    QTreeWidgetItem* contours = itemOfStage(pc->browser(), 1);
    contours->setCheckState(1, Qt::Unchecked); // as a click on its box does
    QCoreApplication::processEvents();
    QCOMPARE(pc->stageActorCount(), 0);
    QVERIFY(!doc->pipeline()[1].visible);
    w->undoStack()->undo();
    QCOMPARE(pc->stageActorCount(), 1);

    // Bypass the clean stage: with a 2% merge tolerance the man is shown merged, bypassed as loaded.
    doc->pipeline()[0].provider->properties().set("MergeTolerance", 0.02);
    doc->pipelineChanged();
    QVERIFY(doc->displayedTriMesh().vertexCount() < doc->sourceMesh().vertexCount());
    itemOfStage(pc->browser(), 0)->setCheckState(0, Qt::Unchecked);
    QCoreApplication::processEvents();
    QVERIFY(!doc->pipeline()[0].enabled);
    QCOMPARE(doc->displayedTriMesh().vertexCount(), doc->sourceMesh().vertexCount());
    QCOMPARE(itemOfStage(pc->browser(), 0)->text(2), QString("bypassed"));
    w->undoStack()->undo();
    QVERIFY(doc->displayedTriMesh().vertexCount() < doc->sourceMesh().vertexCount());
    // A filter whose output is not its input's type cannot be bypassed: no check box.
    QVERIFY(pc->addFilter("vtkSbEllipsoid", {}));
    QVERIFY(!itemOfStage(pc->browser(), 2)->data(0, Qt::CheckStateRole).isValid());
    QVERIFY(itemOfStage(pc->browser(), 0)->data(0, Qt::CheckStateRole).isValid());
  }

  // Reconnecting is checked (type, cycle) and undoable; a project whose graph
  // is broken is refused by name and changes nothing.
  void reconnectIsCheckedAndBrokenGraphsAreRefused() {
    QVERIFY(pc->addFilter("vtkSbMeshClean", {{{"vtkSbMeshClean", 0}}}));
    // Feeding the first clean from the second would close a cycle.
    QVERIFY(doc->inputProblem(doc->pipeline()[0], {{{"vtkSbMeshClean-2", 0}}}).find("cycle") != std::string::npos);
    QDialog* d = pc->makeInputDialog("vtkSbMeshClean", doc->pipeline()[1].inputs);
    auto* combo = d->findChild<QComboBox*>("input_0");
    QVERIFY(combo);
    QCOMPARE(combo->currentData().toString(), QString("vtkSbMeshClean"));
    combo->setCurrentIndex(combo->findData(QString("mesh")));
    const auto inputs = PipelineController::chosenInputs(d);
    delete d;
    w->undoStack()->push(new SetStageInputsCommand(doc, 1, inputs));
    QCOMPARE(QString::fromStdString(doc->pipeline()[1].inputs[0][0].node), QString("mesh"));
    QCOMPARE(itemOfStage(pc->browser(), 1)->parent(), pc->browser()->topLevelItem(0)); // now a branch of the mesh
    w->undoStack()->undo();
    QCOMPARE(QString::fromStdString(doc->pipeline()[1].inputs[0][0].node), QString("vtkSbMeshClean"));

    QTemporaryDir dir;
    const QString good = dir.filePath("g.sbproj");
    QVERIFY(w->saveProjectAs(good));
    const nlohmann::json saved = nlohmann::json::parse(sb::readFile(good.toStdString()));
    const auto broken = [&](const std::function<void(nlohmann::json&)>& edit, const QString& needle) {
      nlohmann::json j = saved;
      edit(j);
      const QString path = dir.filePath("bad.sbproj");
      sb::atomicWriteFile(path.toStdString(), j.dump(1));
      QVERIFY(!w->openProject(path));
      QVERIFY2(logText().contains(needle), qPrintable(logText().right(400)));
      QCOMPARE(int(doc->pipeline().size()), 2); // unchanged
      QCOMPARE(doc->projectPath(), good);
    };
    broken([](nlohmann::json& j) { j["filters"][1]["type"] = "vtkSbNope"; }, "no filter 'vtkSbNope'");
    broken([](nlohmann::json& j) { j["filters"][0]["inputs"] = {"vtkSbMeshClean-2"}; }, "cycle");
    broken([](nlohmann::json& j) { j["filters"][0]["inputs"] = {"mesh:1"}; }, "gives nothing");
    broken([](nlohmann::json& j) { j["filters"][0]["properties"]["MergeTolerance"] = "7"; }, "MergeTolerance");
  }

  // The template workflow as nodes (thesis 3.3.4-3.3.5): correspondence and
  // LME read the document's session (its sketch, camera and guided contour)
  // and give what `runTemplatePipeline` (sketchbench deform) gives for that
  // session; a change of the sketch makes the session again, and a sketch
  // with no stroke along the silhouette says so in the browser. The saved
  // project runs headless to the same mesh.
  void sessionNodesDeformAsTheTemplatePipelineDoes() {
    std::string file;
    for (const std::string& f : sb::shippedSessionFiles())
      if (f.find("man_front_legs.json") != std::string::npos) file = f;
    QVERIFY(!file.empty());
    const sb::Session session = sb::loadSession(file);
    sb::Sketch sketch = session.sketch;
    sketch.camera = session.camera;
    doc->setSketch(sketch);
    doc->setGuidedCurves(session.curves);
    QVERIFY(pc->addFilter("vtkSbContourCorrespondence", {{{"vtkSbMeshClean", 0}}}));
    QVERIFY(pc->addFilter("vtkSbLaplacianDeform", {{{"vtkSbMeshClean", 0}}, {{"vtkSbContourCorrespondence", 0}}}));
    const int lme = doc->stageIndex("vtkSbLaplacianDeform");
    auto* out = vtkPolyData::SafeDownCast(doc->stageOutput(lme));
    QVERIFY(out && out->GetNumberOfPoints() == doc->sourceMesh().vertexCount());
    QVERIFY2(doc->pipeline()[static_cast<std::size_t>(lme)].problem.empty(), doc->pipeline()[static_cast<std::size_t>(lme)].problem.c_str());
    const sb::TriMesh shown = sb::fromPolyData(out);
    const sb::TemplatePipelineRun cli = sb::runTemplatePipeline(doc->displayedTriMesh(), session);
    QCOMPARE(shown.vertexCount(), cli.mesh.vertexCount());
    QVERIFY2((shown.V - cli.mesh.V).cwiseAbs().maxCoeff() < 1e-9, "the graph's LME and the template pipeline's differ");
    QVERIFY((shown.V - doc->sourceMesh().V).norm() > 1e-3); // it moved the legs
    // The deformed man beside the modelling mesh; the handles it reads were hidden when it was added.
    QCOMPARE(pc->stageActorCount(), 1);
    QVERIFY(!doc->pipeline()[static_cast<std::size_t>(doc->stageIndex("vtkSbContourCorrespondence"))].visible);

    // Headless, from the saved project: the same mesh.
    QTemporaryDir dir;
    const QString path = dir.filePath("template.sbproj");
    QVERIFY(w->saveProjectAs(path));
    const sb::Project project = sb::loadProject(path.toStdString());
    sb::PipelineRunner runner(sb::pipelineOfProject(project), &project);
    runner.run();
    QCOMPARE(sb::geometryHash(runner.output("vtkSbLaplacianDeform")), sb::geometryHash(out));

    // No stroke left: the session cannot be made, and the browser says why.
    sb::Sketch empty = sketch;
    empty.strokes.clear();
    doc->setSketch(empty);
    doc->setGuidedCurves({});
    QTreeWidgetItem* item = itemOfStage(pc->browser(), doc->stageIndex("vtkSbContourCorrespondence"));
    QVERIFY2(item->text(2).contains("not run: no stroke lies along"), qPrintable(item->text(2)));
    // The sketch back: deformed again.
    doc->setSketch(sketch);
    doc->setGuidedCurves(session.curves);
    QCOMPARE(sb::geometryHash(doc->stageOutput(lme)), sb::geometryHash(runner.output("vtkSbLaplacianDeform")));
  }

  void cleanup() {
    delete w;
    w = nullptr;
  }
};

SB_GUI_TEST_MAIN(PipelineControllerTest)

#include "test_pipeline_controller.moc"
