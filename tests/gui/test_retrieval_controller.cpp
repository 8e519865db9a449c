// The Retrieval workspace's controller (RetrievalController) under Xvfb:
// an index of two CGAL classes, a hand-drawn-like sketch of Homer from a
// camera between the indexed views retrieves Homer
// first and loads him with that view's camera (undoable), live retrieval
// while drawing (off the GUI thread, the newest sketch's top five), and the
// descriptor precision-recall panel.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QScreen>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

#include "algorithms/retrieval/line_drawing.h"
#include "algorithms/retrieval/sketch_index.h"
#include "datasets/dataset_paths.h"
#include "evaluation/sketch_queries.h"
#include "tests/gui/gui_test_util.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/gui_main.h"
#include "workbench/app/main_window.h"
#include "workbench/app/retrieval_controller.h"
#include "workbench/app/workspaces.h"
#include "workbench/filters/mesh_io.h"
#include "tests/gui/workbench_fixture.h"

using namespace sb::app;
using sb::test::grayVariance;

namespace {

// A small index: 4 azimuths at one elevation, 128 px views, a 40-word vocabulary.
sb::IndexParams smallIndexParams() {
  sb::IndexParams p;
  p.views.elevationsDeg = {15};
  p.views.azimuths = 4;
  p.views.size = p.galif.size = 128;
  p.vocabulary = 40;
  p.trainingModels = 4;
  p.lines.suggestive = false;
  return p;
}

// Homer drawn as a person would (never an indexed view): seen from
// azimuth 60, elevation 5, between the small index's views (azimuths 0, 90,
// ..., elevation 15), his visible lines wobbled, broken and over-stroked
// (sketchify with the sketch-query benchmark's noise, seeded), as the strokes
// of the canvas.
std::vector<sb::Stroke> homerStrokes(const sb::LineDrawingParams& lines) {
  const sb::TriMesh homer = sb::readMesh(sb::cgalMesh("homer.off"));
  const sb::Camera cam = sb::cameraForView({60, 5}, homer, 600);
  std::vector<sb::Polyline2> drawn;
  for (const auto& line : sb::visibleLines(homer, cam, nullptr, lines)) {
    sb::Polyline2 pl = line;
    if (pl.closed && !pl.points.empty()) pl.points.push_back(pl.points.front()), pl.closed = false;
    drawn.push_back(pl);
  }
  std::vector<sb::Stroke> strokes;
  for (const auto& line : sb::sketchify(drawn, sb::SketchQueryStyle::defaultNoise(), 7)) {
    sb::Stroke st;
    for (const auto& q : line.points) st.points.push_back({q + Eigen::Vector2d(100, 50), 0, 1});
    strokes.push_back(st);
  }
  return strokes;
}

} // namespace

class RetrievalControllerTest : public QObject {
  Q_OBJECT
  MainWindow* w = nullptr;
  RetrievalController* rc = nullptr;

private slots:
  void init() {
    SB_INIT_DEFAULT_WORKBENCH(w);
    rc = w->retrievalController();
    QVERIFY(rc);
  }

  // Retrieval panel: index two CGAL classes, sketch Homer's view
  // (its visible lines as strokes), retrieve, load the best template with its
  // view's camera, then undo back to the start.
  void retrievalPanelRetrievesAndLoadsTheSketchedTemplate() {
    const sb::IndexParams p = smallIndexParams();
    QVERIFY(!rc->retrieveFromSketch()); // no index yet: refused, nothing changes
    QVERIFY(rc->buildRetrievalIndex("cgal", &p, 2));
    Document* doc = w->document();
    const int undoAtStart = w->undoStack()->index();
    const std::optional<sb::Camera> cameraAtStart = doc->viewCamera();
    const int facesAtStart = doc->sourceMesh().faceCount();
    // The user's sketch: Homer from azimuth 60, elevation 5, drawn by hand on the canvas.
    const sb::TriMesh homer = sb::readMesh(sb::cgalMesh("homer.off"));
    sb::Sketch sketch = doc->sketch();
    sketch.strokes = homerStrokes(p.lines);
    w->undoStack()->push(new SetSketchCommand(doc, sketch, "retrieval sketch"));
    QVERIFY(rc->retrieveFromSketch(3));
    QCOMPARE(rc->retrievalResultCount(), 3);
    QCOMPARE(rc->retrievalResultName(0), QString("homer"));
    auto* list = w->findChild<QListWidget*>("retrievalList");
    QVERIFY(list);
    QCOMPARE(list->count(), 3);
    QVERIFY(!list->item(0)->icon().isNull());
    QVERIFY(!rc->loadRetrievedTemplate(5)); // out of range: refused
    QVERIFY(rc->loadRetrievedTemplate(0));
    QCOMPARE(doc->sourceMesh().faceCount(), homer.faceCount());
    QVERIFY(doc->viewCamera());
    // The camera is the retrieved view's: one of the index's, at elevation 15 (not the sketch's 5).
    const Eigen::Vector3d dir = doc->viewCamera()->viewDirection();
    QVERIFY2(std::abs(std::asin(std::clamp(-dir.y(), -1.0, 1.0)) - 15 * M_PI / 180) < 1e-6, "the camera is one of the indexed views");
    QTest::qWait(100);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-retrieval.png"));
    while (w->undoStack()->index() > undoAtStart) w->undoStack()->undo();
    if (cameraAtStart) doc->setViewCamera(*cameraAtStart);
    QCOMPARE(doc->sourceMesh().faceCount(), facesAtStart);
    QVERIFY(doc->sketch().strokes.size() != sketch.strokes.size());
  }

  // Live retrieval: with the dock's Live box checked, each stroke
  // queues a query off the GUI thread; strokes that come faster than queries
  // supersede them, and only the newest sketch's top five are shown, with the
  // time of descriptor + ranking in the dock.
  void retrievalPanelRetrievesLiveWhileDrawing() {
    const sb::IndexParams p = smallIndexParams();
    QVERIFY(rc->buildRetrievalIndex("cgal", &p, 2));
    auto* live = w->findChild<QCheckBox*>("retrievalLive");
    QVERIFY(live);
    QVERIFY(live->isChecked()); // on by default
    Document* doc = w->document();
    const int undoAtStart = w->undoStack()->index();
    const std::vector<sb::Stroke> strokes = homerStrokes(p.lines);
    QVERIFY(!strokes.empty());
    w->setWorkspace(Workspace::Retrieval); // the dock's top five in view while drawing (the user guide's picture)
    // Stroke by stroke, as fast as the pen goes: each is one undoable step.
    sb::Sketch sketch = doc->sketch();
    sketch.strokes.clear();
    for (const sb::Stroke& st : strokes) {
      sketch.strokes.push_back(st);
      w->undoStack()->push(new SetSketchCommand(doc, sketch, "stroke"));
    }
    QVERIFY(QTest::qWaitFor([&] { return !rc->liveRetrievalPending(); }, 60000));
    QCOMPARE(rc->retrievalResultCount(), 5);
    QCOMPARE(rc->retrievalResultName(0), QString("homer")); // the whole sketch's ranking, not a partial one's
    QVERIFY(rc->lastRetrievalMs() > 0);
    auto* status = w->findChild<QLabel*>("retrievalStatus");
    QVERIFY(status && status->text().contains("live") && status->text().contains("ms"));
    QCOMPARE(w->findChild<QListWidget*>("retrievalList")->count(), 5);
    QTest::qWait(100);
    QVERIFY(w->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-live-retrieval-screen.png"));
    // Off: a stroke changes nothing in the list.
    rc->setLiveRetrieval(false);
    w->undoStack()->undo();
    QVERIFY(!rc->liveRetrievalPending());
    QCOMPARE(rc->retrievalResultName(0), QString("homer"));
    while (w->undoStack()->index() > undoAtStart) w->undoStack()->undo();
    rc->setLiveRetrieval(true);
  }

  // The descriptor precision-recall panel on the embedded CGAL set: the chosen
  // descriptors (the dataset combo's choices follow the data set's kind), one
  // PR curve per descriptor, one summary row each; refusals change nothing.
  void descriptorPanelComparesChosenDescriptors() {
    auto* combo = w->findChild<QComboBox*>("prDataset");
    auto* choices = w->findChild<QListWidget*>("prDescriptors");
    QVERIFY(combo && choices);
    combo->setCurrentText("mpeg7");
    QCOMPARE(choices->item(0)->text(), QString("fd")); // silhouette descriptors for a silhouette set
    const auto findChoice = [&](const QString& name) -> QListWidgetItem* {
      const auto found = choices->findItems(name, Qt::MatchExactly);
      return found.isEmpty() ? nullptr : found.front();
    };
    for (const char* slow : {"idsc", "idsc+diffusion", "sc+diffusion"}) { // beyond the thesis, offered unchecked: long runs
      QVERIFY2(findChoice(slow), slow);
      QCOMPARE(findChoice(slow)->checkState(), Qt::Unchecked);
    }
    QCOMPARE(findChoice("fd")->checkState(), Qt::Checked);
    const auto root = sb::datasetsRoot();
    if (root && std::filesystem::exists(*root + "/kimia99")) { // IDSC and its re-ranking in the panel (first 10 classes: 10 s)
      combo->setCurrentText("kimia99"); // the panel as a user sets it up for this run (the picture of the user guide)
      for (int i = 0; i < choices->count(); ++i)
        choices->item(i)->setCheckState(choices->item(i)->text().startsWith("idsc") ? Qt::Checked : Qt::Unchecked);
      QVERIFY(rc->runDescriptorComparison("kimia99", {"idsc", "idsc+diffusion"}, true));
      QCOMPARE(rc->descriptorChart()->plotCount(), 2);
      QCOMPARE(rc->descriptorTable()->rowCount(), 2);
      QCOMPARE(rc->descriptorTable()->item(1, 1)->text(), QString("idsc+diffusion"));
      QTest::qWait(100);
      const QImage idscPanel = rc->descriptorChart()->parentWidget()->grab().toImage();
      QVERIFY(grayVariance(idscPanel) > 10.0);
      QVERIFY(idscPanel.save(QString(SB_BINARY_DIR) + "/gui-test-descriptor-pr-idsc.png")); // docs/images/descriptor-pr-idsc.png
    }
    combo->setCurrentText("cgal");
    QCOMPARE(choices->item(0)->text(), QString("d2"));
    QVERIFY(!rc->runDescriptorComparison("cgal", {}, true));          // nothing chosen: refused
    QVERIFY(!rc->runDescriptorComparison("cgal", {"zernike"}, true)); // a silhouette descriptor on meshes: refused
    QVERIFY(rc->runDescriptorComparison("cgal", {"d2", "spectrum", "esf"}, true));
    QCOMPARE(rc->descriptorChart()->plotCount(), 3);
    QTableWidget* table = rc->descriptorTable();
    QCOMPARE(table->rowCount(), 3);
    QCOMPARE(table->item(0, 1)->text(), QString("d2"));
    QCOMPARE(table->item(2, 1)->text(), QString("esf"));
    QTest::qWait(100);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-descriptor-pr.png"));
    const QImage panel = rc->descriptorChart()->parentWidget()->grab().toImage();
    QVERIFY(grayVariance(panel) > 10.0); // curves and table drawn, not a blank panel
    QVERIFY(panel.save(QString(SB_BINARY_DIR) + "/gui-test-descriptor-pr-panel.png"));
  }

  void cleanup() {
    delete w;
    w = nullptr;
  }
};

SB_GUI_TEST_MAIN(RetrievalControllerTest)

#include "test_retrieval_controller.moc"
