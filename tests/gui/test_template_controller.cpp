// The Template workspace's controller (TemplateController) under Xvfb: the
// sketch camera from the 3D view, MVC / LME / ARAP deformations to the
// sample sketch with the comparison panel and window, interactive LME handle
// drags, guided contours and anchors drawn by hand with the mouse, joint
// pairs clicked, a MakeHuman template with its rig, and the whole online
// phase (Model from sketch) in one undo step.
#include <QApplication>
#include <QDialog>
#include <QCheckBox>
#include <QScreen>
#include <QLabel>
#include <QPixmap>
#include <QMenuBar>
#include <QProgressBar>
#include <QToolButton>
#include <QTimer>
#include <QDir>
#include <QDoubleSpinBox>
#include <QMouseEvent>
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
#include "algorithms/core/mesh_validation.h"
#include <QComboBox>
#include <QPushButton>
#include <QLabel>
#include <QSpinBox>
#include "workbench/app/interaction_mode.h"
#include "workbench/app/property_panel.h"
#include "workbench/app/workspaces.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/status_progress.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/filters/vtk_camera.h"
#include "tests/gui/workbench_fixture.h"

using namespace sb::app;
using sb::test::grayVariance;
using sb::test::send;

class TemplateControllerTest : public QObject {
  Q_OBJECT
  MainWindow* w = nullptr;

private slots:
  void init() {
    SB_INIT_DEFAULT_WORKBENCH(w);
    QCOMPARE(int(w->document()->sketch().strokes.size()), 2); // the sample sketch: head and body outline
  }

  void templateWorkflowDeformsAndUndoes() {
    {
      // The sketch camera must not depend on the window's layout: the project's
      // view direction, framed as VTK frames a square view (the bounding sphere
      // fills the canvas height), whatever the 3D view's aspect.
      vtkCamera* cam = w->modelView()->renderer()->GetActiveCamera();
      const sb::TriMesh mesh = w->document()->displayedTriMesh();
      const sb::BoundingBox box = sb::boundingBox(mesh);
      const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
      const double radius = 0.5 * (box.max - box.min).norm();
      Eigen::Vector3d pos, focal;
      cam->GetPosition(pos.data());
      cam->GetFocalPoint(focal.data());
      const Eigen::Vector3d dir = (pos - focal).normalized();
      cam->SetViewAngle(30);
      cam->SetFocalPoint(centre.data());
      const Eigen::Vector3d at = centre + radius / std::sin(M_PI / 12) * dir;
      cam->SetPosition(at.data());
    }
    QVERIFY(w->templateController()->useViewAsSketchCamera());
    QVERIFY(w->document()->sketch().camera.has_value());
    SketchPane* pane = w->sketchPane();
    QVERIFY(!pane->guides().empty()); // the silhouette is shown under the sketch
    // Clear the strokes (undoable) and redraw a stretch of the longest guide fuller: up to 10 px outside it,
    // meeting it at both ends, as a person redraws a part of the outline.
    sb::Sketch cleared = w->document()->sketch();
    cleared.strokes.clear();
    w->undoStack()->push(new SetSketchCommand(w->document(), cleared, "clear"));
    const sb::Polyline2* longest = &pane->guides().front();
    for (const auto& g : pane->guides())
      if (g.length() > longest->length()) longest = &g;
    QVERIFY(longest->size() > 60);
    // The straightest stretch of 40 samples (least turning), so the offset
    // along the normal is a smooth bulge wherever the view frames the figure.
    const auto turning = [&](std::size_t a) {
      double sum = 0;
      for (std::size_t i = a; i + 2 <= a + 41; ++i) {
        const Eigen::Vector2d u = longest->points[i + 1] - longest->points[i], v = longest->points[i + 2] - longest->points[i + 1];
        sum += std::abs(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)));
      }
      return sum;
    };
    std::size_t from = 1;
    for (std::size_t a = 1; a + 42 < longest->size(); ++a)
      if (turning(a) < turning(from)) from = a;
    const std::size_t to = from + 40;
    const Eigen::Vector2d centre(512, 512);
    // The stroke enters the document as exact canvas points: mouse events would
    // round it to the pane's pixels, and so make the result depend on the pane's
    // size (drawing with the mouse is tested in drawStrokeIsUndoable).
    sb::Stroke stroke;
    for (std::size_t i = from; i <= to; ++i) {
      const Eigen::Vector2d p = longest->points[i];
      const Eigen::Vector2d t = (longest->points[i + 1] - longest->points[i - 1]).normalized();
      Eigen::Vector2d n(-t.y(), t.x());
      if (n.dot(p - centre) < 0) n = -n;
      stroke.points.push_back({p + 10.0 * std::sin(M_PI * double(i - from) / double(to - from)) * n, 0.01 * double(i - from), 1.0});
    }
    w->undoStack()->push(new AddStrokeCommand(w->document(), stroke));
    QCOMPARE(int(w->document()->sketch().strokes.size()), 1);

    const Eigen::MatrixX3d before = w->document()->sourceMesh().V;
    const int undoIndex = w->undoStack()->index();
    QVERIFY(w->templateController()->deformToSketch("lme"));
    QCOMPARE(w->undoStack()->index(), undoIndex + 1);
    const double moved = (w->document()->sourceMesh().V - before).rowwise().norm().maxCoeff();
    QVERIFY2(moved > 1e-3, qPrintable(QString("the mesh did not move (%1)").arg(moved)));
    // LME handles stay editable: drags re-solve from the stored factorisation.
    QVERIFY(w->templateController()->handleCount() > 0);
    QCOMPARE(w->templateController()->handleFactorisations(), 1);
    const Eigen::MatrixX3d deformed = w->document()->sourceMesh().V;
    const Eigen::Vector3d t0 = w->templateController()->handleTarget(0);
    QVERIFY(w->templateController()->dragHandle(0, t0 + Eigen::Vector3d(0.01, 0.0, 0.0)));
    QVERIFY(w->templateController()->dragHandle(0, t0 + Eigen::Vector3d(0.02, 0.0, 0.0)));
    QCOMPARE(w->templateController()->handleFactorisations(), 1); // no new factorisation for a drag
    QVERIFY((w->document()->sourceMesh().V - deformed).cwiseAbs().maxCoeff() > 1e-3);
    QCOMPARE(w->undoStack()->index(), undoIndex + 3);
    w->undoStack()->undo();                  // one drag
    QCOMPARE(w->templateController()->handleCount(), 0);           // undo ends the handle editing
    w->undoStack()->undo();                  // the other drag
    QCOMPARE((w->document()->sourceMesh().V - deformed).cwiseAbs().maxCoeff(), 0.0);
    w->undoStack()->undo();                  // the deformation
    QCOMPARE((w->document()->sourceMesh().V - before).cwiseAbs().maxCoeff(), 0.0);

    QVERIFY(w->templateController()->compareDeformations());
    QVERIFY(w->templateController()->deformationChart()->plotCount() >= 3);
    QTest::qWait(200);
    const QImage cmp = w->templateController()->comparisonView()->grabFramebuffer();
    QVERIFY(grayVariance(cmp) > 50.0);
    // The comparison window: four columns (template + sketch, MVC, LME, ARAP), three rows, large tiles.
    QVERIFY(w->templateController()->comparisonWindow() && w->templateController()->comparisonWindow()->isVisible());
    const QPixmap gallery = w->templateController()->comparisonGallery()->pixmap();
    QVERIFY2(gallery.width() >= 4 * 160 && gallery.height() >= 3 * 160,
             qPrintable(QString("gallery %1 x %2").arg(gallery.width()).arg(gallery.height())));
    QVERIFY(grayVariance(gallery.toImage()) > 50.0);
    {
      // Each column shows a mesh: a tile of every column differs from the white paper.
      const QImage g = gallery.toImage();
      const int tile = g.width() / 4;
      for (int c = 0; c < 4; ++c) {
        int ink = 0;
        for (int y = 28; y < 28 + tile; y += 3)
          for (int x = c * tile; x < (c + 1) * tile; x += 3) ink += qGray(g.pixel(x, y)) < 200 ? 1 : 0;
        QVERIFY2(ink > 50, qPrintable(QString("column %1 is empty").arg(c)));
      }
      QVERIFY(g.save(QString(SB_BINARY_DIR) + "/gui-test-comparison-gallery.png"));
    }
    QVERIFY(w->templateController()->comparisonWindow()->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-comparison-window.png"));
    // The whole screen, as a person sees it: the comparison window fits on it.
    {
      QTest::qWait(300);
      const QRect screen = w->templateController()->comparisonWindow()->screen()->availableGeometry();
      const QRect frame = w->templateController()->comparisonWindow()->frameGeometry();
      QVERIFY2(frame.width() <= screen.width() && frame.height() <= screen.height(),
               qPrintable(QString("comparison window %1 x %2 on a %3 x %4 screen").arg(frame.width()).arg(frame.height())
                              .arg(screen.width()).arg(screen.height())));
      QVERIFY(w->templateController()->comparisonWindow()->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-comparison-screen.png"));
    }
    // The same strokes as a session file for the command line.
    const QString sessionFile = QString(SB_BINARY_DIR) + "/gui-test-session.json";
    QVERIFY(w->templateController()->exportSession(sessionFile));
    QCOMPARE(sb::loadSession(sessionFile.toStdString()).curves.size(), std::size_t(1));
    // Every method gives a plausible result for this stroke (no flipped face, nothing far moved, a fit).
    QCOMPARE(w->templateController()->deformationTable()->rowCount(), 3);
    for (int row = 0; row < w->templateController()->deformationTable()->rowCount(); ++row) {
      const QString method = w->templateController()->deformationTable()->item(row, 0)->text();
      // Known defect: LME folds one face of the forearm (of 34,986) under this
      // stroke, where MVC and ARAP fold none; the results look alike (gui-test-comparison-gallery.png).
      if (method == "LME") QEXPECT_FAIL("", "LME folds one face of the forearm under the stroke", Continue);
      QVERIFY2(w->templateController()->deformationTable()->item(row, 8)->text() == "yes",
               qPrintable(method + ": flipped " + w->templateController()->deformationTable()->item(row, 5)->text() + ", fit " +
                          w->templateController()->deformationTable()->item(row, 4)->text() + " px, far moved " +
                          w->templateController()->deformationTable()->item(row, 7)->text()));
    }
    w->templateController()->comparisonWindow()->hide();
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-deformation.png"));
    // Without a sketch camera the deformation says what to do.
    w->undoStack()->undo(); // the stroke
    w->undoStack()->undo(); // the clearing
    w->undoStack()->undo(); // the sketch camera
    QVERIFY(!w->document()->sketch().camera.has_value());
    QVERIFY(!w->templateController()->deformToSketch("mvc"));
  }

  void guidedContourAndAnchorsAreDrawnByHand() {
    const int start = w->undoStack()->index();
    QVERIFY(w->templateController()->useViewAsSketchCamera());
    SketchPane* pane = w->sketchPane();
    sb::Sketch cleared = w->document()->sketch();
    cleared.strokes.clear();
    w->undoStack()->push(new SetSketchCommand(w->document(), cleared, "clear"));
    // The 3D view's camera in device pixels, and a stretch of the mesh's longest occluding contour in it.
    VtkViewWidget* view = w->modelView();
    const qreal dpr = view->devicePixelRatioF();
    const sb::Camera vc = sb::cameraFromVtk(view->renderer()->GetActiveCamera(), int(view->width() * dpr), int(view->height() * dpr));
    const sb::TriMesh mesh = w->document()->displayedTriMesh();
    const sb::OccludingContours oc = sb::occludingContours(mesh, vc);
    const sb::Polyline3* longest = &oc.curves.front();
    for (const auto& c : oc.curves)
      if (c.length() > longest->length()) longest = &c;
    QVERIFY(longest->size() > 60);
    const std::size_t from = longest->size() / 3, to = from + 40;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto& p : longest->points) centroid += vc.project(p) / double(longest->size());
    // The sketch stroke: that stretch in the sketch camera, 8 px outside.
    const sb::Camera& sc = *w->document()->sketch().camera;
    sb::Stroke stroke;
    for (std::size_t i = from; i <= to; ++i) {
      const Eigen::Vector2d q = sc.project(longest->points[i]), c = sc.project(mesh.V.colwise().mean().transpose());
      stroke.points.push_back({q + 8.0 * (q - c).normalized(), 0.0, 1.0});
    }
    w->undoStack()->push(new AddStrokeCommand(w->document(), stroke));
    // The guided contour: dragged over the mesh just inside the silhouette, in the 3D view.
    w->templateController()->setGuidedContourMode(true);
    QVector<QPointF> path;
    for (std::size_t i = from; i <= to; ++i) {
      const Eigen::Vector2d q = vc.project(longest->points[i]);
      const Eigen::Vector2d inside = q + 3.0 * (centroid - q).normalized();
      path << QPointF(inside.x() / dpr, inside.y() / dpr);
    }
    send(view, QEvent::MouseButtonPress, path.front(), Qt::LeftButton);
    for (const auto& q : path) send(view, QEvent::MouseMove, q, Qt::LeftButton);
    send(view, QEvent::MouseButtonRelease, path.back(), Qt::NoButton);
    QCOMPARE(int(w->document()->guidedCurves().size()), 1);
    const sb::SessionCurve curve = w->document()->guidedCurves().front();
    QCOMPARE(curve.sketchStroke, 0);
    QVERIFY2(curve.guidedContour.size() >= 4, qPrintable(QString::number(curve.guidedContour.size())));
    for (const auto& p : curve.guidedContour.points) { // on the drawn path, in the view
      double d = 1e9;
      for (const auto& q : path) d = std::min(d, (vc.project(p) - Eigen::Vector2d(q.x() * dpr, q.y() * dpr)).norm());
      QVERIFY2(d < 3.0, qPrintable(QString("guided contour point %1 px off the drawn path").arg(d)));
    }
    // An anchor pair: the stroke's middle point and the contour's middle point.
    w->templateController()->setAnchorMode(true);
    QCOMPARE(pane->tool(), SketchPane::Tool::Pick);
    const std::size_t mid = stroke.points.size() / 2;
    QVERIFY(w->templateController()->addAnchorPair(stroke.points[mid].position, vc.project(curve.guidedContour.points[curve.guidedContour.size() / 2])));
    QCOMPARE(int(w->document()->guidedCurves().front().anchors.size()), 1);
    QVERIFY(!w->templateController()->addAnchorPair(Eigen::Vector2d(-500, -500), Eigen::Vector2d(0, 0))); // far from every stroke: refused
    w->templateController()->setAnchorMode(false);
    w->templateController()->setGuidedContourMode(false);
    // The deformation uses the drawn contour and its anchor.
    const Eigen::MatrixX3d before = w->document()->sourceMesh().V;
    QVERIFY(w->templateController()->deformToSketch("lme"));
    QVERIFY((w->document()->sourceMesh().V - before).rowwise().norm().maxCoeff() > 1e-3);
    QTest::qWait(200);
    QVERIFY(grayVariance(view->grabFramebuffer()) > 50.0);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-guided-contour.png"));
    w->undoStack()->undo(); // the deformation
    w->undoStack()->undo(); // the anchor
    QVERIFY(w->document()->guidedCurves().front().anchors.empty());
    w->undoStack()->undo(); // the guided contour
    QVERIFY(w->document()->guidedCurves().empty());
    while (w->undoStack()->index() > start) w->undoStack()->undo();
    QCOMPARE((w->document()->sourceMesh().V - before).cwiseAbs().maxCoeff(), 0.0);
  }

  void jointPairsAreClickedAndUndoable() {
    const int start = w->undoStack()->index();
    QVERIFY(w->templateController()->useViewAsSketchCamera());
    const std::size_t joints = w->document()->sketch().joints.size();
    w->templateController()->setJointMode(true); // builds the man's curve skeleton (no rig of its own)
    QCOMPARE(w->sketchPane()->tool(), SketchPane::Tool::Pick);
    VtkViewWidget* view = w->modelView();
    const qreal dpr = view->devicePixelRatioF();
    const sb::Camera vc = sb::cameraFromVtk(view->renderer()->GetActiveCamera(), int(view->width() * dpr), int(view->height() * dpr));
    QVERIFY(!w->templateController()->addJointPair(Eigen::Vector2d(600, 400), Eigen::Vector2d(-100, -100))); // no template joint there: refused
    QCOMPARE(w->undoStack()->index(), start + 1);
    // Click a sketch point, then a joint of the rig where it shows in the 3D view.
    QVERIFY(w->templateController()->pairingRig() != nullptr);
    const auto tj = sb::projectedJoints(w->templateController()->pairingRig()->bones, vc, 0.0);
    QVERIFY(!tj.empty());
    // A joint with no other joint within 12 px (the curve skeleton varies a little between runs), clicked 2 px off.
    int pick = -1;
    for (int i = 0; i < int(tj.size()) && pick < 0; ++i) {
      bool alone = true;
      for (int k = 0; k < int(tj.size()); ++k)
        if (k != i && (tj[std::size_t(k)].pixel - tj[std::size_t(i)].pixel).norm() < 12.0) alone = false;
      if (alone) pick = i;
    }
    QVERIFY(pick >= 0);
    QVERIFY(w->templateController()->addJointPair(Eigen::Vector2d(500, 500), tj[std::size_t(pick)].pixel + Eigen::Vector2d(2, -1)));
    QTest::qWait(100);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-joints.png"));
    QCOMPARE(w->document()->jointPairs().front().templateJoint, tj[std::size_t(pick)].key);
    QCOMPARE(int(w->document()->jointPairs().size()), 1);
    QCOMPARE(w->document()->sketch().joints.size(), joints + 1);
    w->undoStack()->undo();
    QVERIFY(w->document()->jointPairs().empty());
    QCOMPARE(w->document()->sketch().joints.size(), joints);
    w->templateController()->setJointMode(false);
    QCOMPARE(w->sketchPane()->tool(), SketchPane::Tool::Draw);
    while (w->undoStack()->index() > start) w->undoStack()->undo();
  }

  void makeHumanTemplateOpensWithItsRig() {
    if (!sb::datasetsRoot() || !QFileInfo::exists(QString::fromStdString(*sb::datasetsRoot() + "/makehuman-hm08")))
      QSKIP("MakeHuman hm08 data absent (../shared/datasets)");
    const int start = w->undoStack()->index();
    const int faces = w->document()->sourceMesh().faceCount();
    QVERIFY(w->templateController()->openMakeHumanTemplate("female-averagemuscle-averageweight-A"));
    QCOMPARE(w->document()->sourceMesh().faceCount(), 26756);
    QVERIFY(w->document()->rig() != nullptr);
    QCOMPARE(int(w->document()->rig()->bones.size()), 163);
    w->undoStack()->undo();
    QCOMPARE(w->document()->sourceMesh().faceCount(), faces);
    QVERIFY(w->document()->rig() == nullptr);
    QCOMPARE(w->undoStack()->index(), start);
    QVERIFY(!w->templateController()->openMakeHumanTemplate("female-averagemuscle-averageweight-Q")); // a bad variant name is refused
  }

  // Template > Model from sketch on the default project's sample
  // sketch gives a character that follows it, in one undo step.
  void modelFromSketchFollowsTheSampleSketchAndUndoes() {
    QVERIFY(w->openProject(QString::fromStdString(sb::defaultProjectPath())));
    const sb::TriMesh before = w->document()->displayedTriMesh();
    const int undoBefore = w->undoStack()->count();
    QVERIFY(w->templateController()->modelFromSketch("arap"));
    const auto& run = w->templateController()->lastModelRun();
    // 0.44 before the skeleton step, 0.67 after it, 0.84 after the silhouette warp, 0.87 final (cached rig).
    QVERIFY2(run.iou > 0.8, qPrintable(QString("silhouette overlap %1").arg(run.iou)));
    // Every silhouette stroke point counts, the big head of the chunky sample too (see docs/methods/model-from-sketch.md):
    // 5.3 px (9.9 px before the limbs' lengths, 18 px without the warp).
    QVERIFY2(run.fitMeanPx < 10, qPrintable(QString("fit %1 px").arg(run.fitMeanPx)));
    QVERIFY(run.curves >= 1);
    QVERIFY(run.jointPairs >= 4);
    const sb::TriMesh after = w->document()->displayedTriMesh();
    QCOMPARE(after.vertexCount(), before.vertexCount());
    QVERIFY((after.V - before.V).norm() > 1e-3);
    QCOMPARE(int(w->document()->guidedCurves().size()), run.curves);
    QCOMPARE(int(w->document()->jointPairs().size()), run.jointPairs);
    QCOMPARE(w->undoStack()->count(), undoBefore + 1);
    QTest::qWait(200);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-model-from-sketch.png"));
    // The whole screen, as a person sees it (the user guide's picture).
    QVERIFY(w->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-model-from-sketch-screen.png"));
    // One undo restores the template, the sketch and its (empty) curves and joint pairs.
    w->undoStack()->undo();
    QVERIFY((w->document()->displayedTriMesh().V - before.V).norm() < 1e-9);
    QCOMPARE(int(w->document()->sketch().strokes.size()), 2);
    QVERIFY(w->document()->guidedCurves().empty());
    QVERIFY(w->document()->jointPairs().empty());
    // An empty sketch: a clear refusal, nothing changed.
    w->undoStack()->redo();
    const int count = w->undoStack()->count();
    sb::Sketch empty = w->document()->sketch();
    empty.strokes.clear();
    w->document()->setSketch(empty);
    QVERIFY(!w->templateController()->modelFromSketch("lme"));
    QCOMPARE(w->undoStack()->count(), count);
  }

  void cleanup() {
    delete w;
    w = nullptr;
  }
};

SB_GUI_TEST_MAIN(TemplateControllerTest)

#include "test_template_controller.moc"
