// The Boxes workspace's controller (BoxesController) under Xvfb: boxes
// clicked corner by corner (thesis Fig. 69) and drawn as strokes (Fig. 67),
// posed along a line of action, refined into muscles, sculpted with every
// tool, saved with the project, and every step undone exactly; its modes are
// exclusive with the other workflows' (interaction_mode.h).
#include <algorithm>
#include <cmath>
#include <random>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScreen>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <Eigen/Geometry>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_strokes.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/mesh_validation.h"
#include "datasets/box_drawings.h"
#include "tests/gui/gui_test_util.h"
#include "tests/gui/workbench_fixture.h"
#include "workbench/app/boxes_controller.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/hybrid_controller.h"
#include "workbench/app/interaction_mode.h"
#include "workbench/app/main_window.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/app/workspaces.h"

using namespace sb::app;
using sb::test::drag;
using sb::test::grayVariance;

class BoxesControllerTest : public QObject {
  Q_OBJECT
  MainWindow* w = nullptr;

private slots:
  void init() { SB_INIT_DEFAULT_WORKBENCH(w); }

  void boxesAreInferredFromClickedCornersAndUndoable() {
    const int start = w->undoStack()->index();
    SketchPane* pane = w->sketchPane();
    w->boxesController()->setBoxMode(true);
    QCOMPARE(pane->tool(), SketchPane::Tool::Pick);
    // A box 120 x 90 x 150 canvas px, turned, clicked corner by corner in the order F, G, E, B, H, C, A.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1.5, 0.4).normalized()).toRotationMatrix();
    const Eigen::Vector3d L(120, 90, 150);
    const auto corners = sb::projectBox({420, 620}, R, L);
    for (char c : {'F', 'G', 'E', 'B', 'H', 'C', 'A'}) {
      const QPointF wp = pane->toWidget(corners.at(c));
      QTest::mouseClick(pane, Qt::LeftButton, Qt::NoModifier, wp.toPoint());
    }
    QCOMPARE(int(w->document()->boxes().size()), 1);
    QCOMPARE(w->boxesController()->pendingBoxCorners(), 0);
    QCOMPARE(int(pane->overlay().size()), 12); // the box's edges drawn over the sketch
    const sb::BoxSolution& b = w->document()->boxes().front().box;
    // Clicks land on whole widget pixels: the canvas corners are off by up to a canvas-per-widget pixel.
    const double tol = 0.06 * L.maxCoeff();
    QVERIFY2((b.lengths - L).cwiseAbs().maxCoeff() < tol, qPrintable(QString("lengths %1 %2 %3").arg(b.lengths.x()).arg(b.lengths.y()).arg(b.lengths.z())));
    QVERIFY(Eigen::AngleAxisd(Eigen::Matrix3d(b.rotation.transpose() * R)).angle() < 0.1);
    QTest::qWait(200);
    QVERIFY(grayVariance(w->modelView()->grabFramebuffer()) > 50.0);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-boxes.png"));
    // Four corners and Finish: the closed form alone; three corners: refused with the reason.
    for (char c : {'F', 'G', 'E', 'B'}) QVERIFY(w->boxesController()->addBoxCorner(corners.at(c) + Eigen::Vector2d(300, 0)));
    QVERIFY(w->boxesController()->finishBox());
    QCOMPARE(int(w->document()->boxes().size()), 2);
    for (char c : {'F', 'G', 'E'}) QVERIFY(w->boxesController()->addBoxCorner(corners.at(c)));
    QVERIFY(!w->boxesController()->finishBox());
    QCOMPARE(int(w->document()->boxes().size()), 2);
    // Pose the two boxes along a stroke (the line of action), undoably.
    w->boxesController()->setBoxMode(false);
    sb::Stroke loa;
    for (int k = 0; k <= 30; ++k) loa.points.push_back({Eigen::Vector2d(300 + 8 * k, 300 + 4 * k), 0.01 * k, 1.0});
    w->undoStack()->push(new AddStrokeCommand(w->document(), loa));
    const Eigen::Matrix3d before = w->document()->boxes().front().box.rotation;
    QVERIFY(w->boxesController()->poseBoxesAlongLastStroke());
    QVERIFY(!w->document()->boxes().front().box.rotation.isApprox(before, 1e-6));
    w->undoStack()->undo(); // the pose
    QVERIFY(w->document()->boxes().front().box.rotation.isApprox(before, 1e-12));
    w->undoStack()->undo(); // the stroke
    w->boxesController()->setBoxMode(true);
    w->undoStack()->undo();
    QCOMPARE(int(w->document()->boxes().size()), 1);
    w->boxesController()->setBoxMode(false);
    QCOMPARE(pane->tool(), SketchPane::Tool::Draw);
    while (w->undoStack()->index() > start) w->undoStack()->undo();
    QVERIFY(w->document()->boxes().empty());
    // Boxes are saved with the project and come back with it.
    QVERIFY(w->boxesController()->addBoxCorner(corners.at('F')) && w->boxesController()->addBoxCorner(corners.at('G')) && w->boxesController()->addBoxCorner(corners.at('E')) &&
            w->boxesController()->addBoxCorner(corners.at('B')) && w->boxesController()->finishBox());
    QTemporaryDir dir;
    QVERIFY(w->saveProjectAs(dir.filePath("boxes.sbproj")));
    w->undoStack()->undo();
    QVERIFY(w->document()->boxes().empty());
    QVERIFY(w->openProject(dir.filePath("boxes.sbproj")));
    QCOMPARE(int(w->document()->boxes().size()), 1);
    QVERIFY((w->document()->boxes().front().box.lengths - L).cwiseAbs().maxCoeff() < 0.06 * L.maxCoeff());
    w->undoStack()->push(new SetBoxesCommand(w->document(), {}, "clear"));
    QVERIFY(w->document()->boxes().empty());
  }

  void boxesAreReadFromDrawnStrokesAndUndoable() {
    // A box drawn as a person draws it (Fig. 67): its visible edges as wobbly,
    // overshooting mouse strokes in the sketch pane, then Finish box.
    w->setWorkspace(Workspace::Boxes);
    SketchPane* pane = w->sketchPane();
    const int start = w->undoStack()->index();
    const int sketchStrokes = int(w->document()->sketch().strokes.size());
    w->boxesController()->setBoxStrokeMode(true);
    QCOMPARE(pane->tool(), SketchPane::Tool::Draw);
    sb::BoxSolution truth;
    truth.rotation = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY())).toRotationMatrix();
    truth.lengths = Eigen::Vector3d(220, 160, 180);
    truth.originPx = Eigen::Vector2d(520, 640);
    std::mt19937_64 rng(3);
    sb::BoxDrawingStyle style;
    style.wobblePx = 1.5;
    const std::vector<sb::Polyline2> strokes = sb::drawBoxStrokes(truth, style, rng);
    for (const auto& st : strokes) {
      QTest::mousePress(pane, Qt::LeftButton, Qt::NoModifier, pane->toWidget(st.points.front()).toPoint());
      for (std::size_t k = 1; k < st.points.size(); k += 2) QTest::mouseMove(pane, pane->toWidget(st.points[k]).toPoint(), 2);
      QTest::mouseRelease(pane, Qt::LeftButton, Qt::NoModifier, pane->toWidget(st.points.back()).toPoint());
    }
    QCOMPARE(w->boxesController()->pendingBoxStrokes(), int(strokes.size()));
    QVERIFY(w->logText().contains("reads as a box (9 edges)")); // the log says when the drawing is a whole box
    QCOMPARE(int(w->document()->sketch().strokes.size()), sketchStrokes); // box strokes are not the sketch's
    QCOMPARE(int(pane->overlay().size()), int(strokes.size()));
    QTest::qWait(100);
    QVERIFY(w->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-box-strokes-drawn-screen.png"));
    QVERIFY(w->boxesController()->finishBox());
    QCOMPARE(int(w->document()->boxes().size()), 1);
    QCOMPARE(w->boxesController()->pendingBoxStrokes(), 0);
    QCOMPARE(int(pane->overlay().size()), 12); // the inferred box's edges replace the strokes
    const sb::BoxSolution got = sb::boxToView(w->document()->boxes().front().box, w->boxesController()->boxView());
    const sb::BoxComparison c = sb::compareBoxes(truth.rotation, truth.lengths, got);
    // Mouse events land on whole widget pixels (a canvas pixel is about one): a little more than the drawing's own error.
    QVERIFY2(c.rotationDeg < 5 && c.maxLengthError < 0.06, qPrintable(QString("rotation %1 deg, lengths %2").arg(c.rotationDeg).arg(c.maxLengthError)));
    QTest::qWait(200);
    QVERIFY(grayVariance(w->modelView()->grabFramebuffer()) > 50.0); // the box in the 3D view
    QVERIFY(w->screen()->grabWindow(0).save(QString(SB_BINARY_DIR) + "/gui-test-box-strokes-screen.png"));
    // A rectangle is not a box: refused with the reason, its strokes kept to be completed, nothing added.
    for (const auto& [a, b] : std::vector<std::pair<QPointF, QPointF>>{{{100, 100}, {300, 100}}, {{300, 100}, {300, 200}},
                                                                       {{300, 200}, {100, 200}}, {{100, 200}, {100, 100}}})
      drag(pane, pane->toWidget(Eigen::Vector2d(a.x(), a.y())), pane->toWidget(Eigen::Vector2d(b.x(), b.y())));
    QCOMPARE(w->boxesController()->pendingBoxStrokes(), 4);
    QVERIFY(!w->boxesController()->finishBox());
    QCOMPARE(w->boxesController()->pendingBoxStrokes(), 4);
    QCOMPARE(int(w->document()->boxes().size()), 1);
    w->boxesController()->setBoxStrokeMode(false);
    QCOMPARE(w->boxesController()->pendingBoxStrokes(), 0);
    // One undo removes the drawn box.
    w->undoStack()->undo();
    QVERIFY(w->document()->boxes().empty());
    QCOMPARE(w->undoStack()->index(), start);
  }

  void boxyCharacterIsConnectedRefinedSculptedAndUndoable() {
    const int start = w->undoStack()->index();
    SketchPane* pane = w->sketchPane();
    const int strokes = int(w->document()->sketch().strokes.size());
    // A torso and an arm that starts at the torso's G corner: the arm is joined to the torso automatically.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
    const auto torso = sb::projectBox({300, 600}, R, Eigen::Vector3d(110, 160, 90));
    const auto arm = sb::projectBox(torso.at('G'), R, Eigen::Vector3d(120, 40, 40));
    w->boxesController()->setBoxMode(true);
    for (const auto* box : {&torso, &arm}) {
      for (char c : {'F', 'G', 'E', 'B', 'H', 'C', 'A'}) QVERIFY(w->boxesController()->addBoxCorner(box->at(c)));
    }
    w->boxesController()->setBoxMode(false);
    QCOMPARE(int(w->document()->boxes().size()), 2);
    QCOMPARE(w->document()->boxes()[1].parent, 0);
    // A click near a box's corner snaps onto it; one far from every corner stays where it is.
    QVERIFY((w->boxesController()->snapBoxCorner(torso.at('G') + Eigen::Vector2d(3, -4)) - torso.at('G')).norm() < 1e-6);
    const Eigen::Vector2d far(20, 20);
    QVERIFY((w->boxesController()->snapBoxCorner(far) - far).norm() == 0.0);
    QCOMPARE(w->boxesController()->partList()->count(), 2);
    // The arm gets a muscle from the database, fitted by cage deformation (non-interactive: the best match).
    w->boxesController()->selectParts({1});
    QVERIFY(w->boxesController()->retrieveMuscles());
    QVERIFY(!w->document()->boxes()[1].muscle.empty());
    QVERIFY(w->document()->boxes()[1].shape.faceCount() > 100);
    QVERIFY(w->boxesController()->partList()->item(1)->text().contains(QString::fromStdString(w->document()->boxes()[1].muscle)));
    // The cut tool: a stroke drawn across the torso cuts it instead of joining the sketch.
    w->boxesController()->selectParts({});
    w->boxesController()->setSculptTool(sb::SculptOp::Cut);
    QCOMPARE(pane->tool(), SketchPane::Tool::Draw);
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& [label, p] : torso) c += p / 8.0;
    const double before = sb::meshVolume(sb::partMesh(w->document()->boxes()[0]));
    drag(pane, pane->toWidget(c + Eigen::Vector2d(25, -70)), pane->toWidget(c + Eigen::Vector2d(25, 70)), 20);
    QCOMPARE(int(w->document()->sketch().strokes.size()), strokes);
    const sb::TriMesh cut = sb::partMesh(w->document()->boxes()[0]);
    QVERIFY(cut.faceCount() > 12);
    QVERIFY(sb::meshVolume(cut) < before - 1.0 && sb::meshVolume(cut) > 0.5 * before);
    QVERIFY(sb::validateMesh(cut).closed());
    w->undoStack()->undo();
    QCOMPARE(w->document()->boxes()[0].shape.faceCount(), 0);
    w->undoStack()->redo();
    w->boxesController()->setSculptTool(std::nullopt);
    // Break the torso with a stroke: three parts; undo.
    sb::Polyline2 across;
    for (int k = 0; k <= 20; ++k) across.points.push_back(c + Eigen::Vector2d(-10, -70 + 7 * k));
    QVERIFY(w->boxesController()->sculptWithStroke(sb::SculptOp::Break, across));
    QCOMPARE(int(w->document()->boxes().size()), 3);
    w->undoStack()->undo();
    QCOMPARE(int(w->document()->boxes().size()), 2);
    // Copy and mirror the arm, then delete the copies: all undoable.
    w->boxesController()->selectParts({1});
    QVERIFY(w->boxesController()->copySelectedParts());
    QCOMPARE(int(w->document()->boxes().size()), 3);
    QCOMPARE(w->boxesController()->selectedParts(), std::vector<int>{2});
    QVERIFY(w->boxesController()->deleteSelectedParts());
    QCOMPARE(int(w->document()->boxes().size()), 2);
    w->boxesController()->selectParts({1});
    QVERIFY(w->boxesController()->mirrorSelectedParts());
    QCOMPARE(int(w->document()->boxes().size()), 3);
    const sb::BoxPart& mirrored = w->document()->boxes()[2];
    QCOMPARE(mirrored.parent, 0);
    QCOMPARE(mirrored.muscle, w->document()->boxes()[1].muscle);
    QVERIFY(std::abs(sb::meshVolume(mirrored.shape) - sb::meshVolume(w->document()->boxes()[1].shape)) < 1e-6);
    QTest::qWait(200);
    const QImage shot = w->modelView()->grabFramebuffer();
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-boxy-character.png"));
    int orange = 0; // the selection (the mirrored arm) is drawn orange
    for (int y = 0; y < shot.height(); y += 2)
      for (int x = 0; x < shot.width(); x += 2) {
        const QColor q = shot.pixelColor(x, y);
        if (q.red() > 150 && q.red() > q.blue() + 60 && q.green() > q.blue() + 20) ++orange;
      }
    QVERIFY2(orange > 30, qPrintable(QString("orange pixels %1").arg(orange)));
    // Saved and reopened with the connections, the muscle and the sculpted surface.
    QTemporaryDir dir;
    QVERIFY(w->saveProjectAs(dir.filePath("boxy.sbproj")));
    const std::vector<sb::BoxPart> saved = w->document()->boxes();
    QVERIFY(w->openProject(dir.filePath("boxy.sbproj")));
    QCOMPARE(int(w->document()->boxes().size()), 3);
    for (std::size_t i = 0; i < saved.size(); ++i) {
      QCOMPARE(w->document()->boxes()[i].parent, saved[i].parent);
      QCOMPARE(w->document()->boxes()[i].muscle, saved[i].muscle);
      QCOMPARE(w->document()->boxes()[i].shape.faceCount(), saved[i].shape.faceCount());
    }
    QVERIFY(w->boxesController()->exportBoxyCharacter(dir.filePath("boxy.obj")));
    QVERIFY(QFileInfo(dir.filePath("boxy.obj")).size() > 1000);
    // Bad requests are refused with the reason and change nothing.
    w->boxesController()->selectParts({});
    QVERIFY(!w->boxesController()->joinSelectedParts());
    QVERIFY(!w->boxesController()->deleteSelectedParts());
    QCOMPARE(int(w->document()->boxes().size()), 3);
    w->undoStack()->push(new SetBoxesCommand(w->document(), {}, "clear"));
    QVERIFY(w->document()->boxes().empty());
    (void)start;
  }

  void everySculptToolIsUndoneAndRedoneExactly() {
    const int start = w->undoStack()->index();
    const auto makePart = [](double lx, double ly, double lz, double turnY) {
      sb::BoxPart p;
      p.box.lengths = Eigen::Vector3d(lx, ly, lz);
      p.box.rotation = Eigen::AngleAxisd(turnY, Eigen::Vector3d::UnitY()).toRotationMatrix();
      return p;
    };
    // An oblique 40 x 20 x 20 box (its front face seen at an angle) and a 40 x 10 x 10 bar facing the viewer, at 200 px.
    std::vector<sb::BoxPart> parts = {makePart(40, 20, 20, M_PI / 6), makePart(40, 10, 10, 0)};
    parts[1].box.originPx = Eigen::Vector2d(200, 0);
    w->undoStack()->push(new SetBoxesCommand(w->document(), parts, "two boxes"));
    const auto line = [](Eigen::Vector2d a, Eigen::Vector2d b) {
      sb::Polyline2 p;
      for (int k = 0; k <= 20; ++k) p.points.push_back(a + (b - a) * (k / 20.0));
      return p;
    };
    sb::Polyline2 bend;
    bend.points = {Eigen::Vector2d(195, -5), Eigen::Vector2d(220, -5), Eigen::Vector2d(235, -25)};
    const sb::Polyline2 second = line({30, -1}, {30, -19}); // on the front face; the first stroke on the x = 0 face
    const struct {
      sb::SculptOp op;
      int target;
      sb::Polyline2 stroke;
      const sb::Polyline2* second;
    } steps[] = {{sb::SculptOp::Cut, 0, line({30, -1}, {30, -19}), nullptr},
                 {sb::SculptOp::Cut, 0, line({3, -1}, {3, -19}), &second},
                 {sb::SculptOp::Break, 0, line({30, -1}, {30, -19}), nullptr},
                 {sb::SculptOp::Stretch, 0, line({30, -10}, {40, -10}), nullptr},
                 {sb::SculptOp::Bend, 1, bend, nullptr},
                 {sb::SculptOp::Extrude, 1, line({239, -5}, {255, -5}), nullptr}};
    const auto same = [](const std::vector<sb::BoxPart>& a, const std::vector<sb::BoxPart>& b) {
      if (a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const sb::TriMesh &u = a[i].shape, &v = b[i].shape;
        if (u.V.rows() != v.V.rows() || u.F.rows() != v.F.rows() || u.V != v.V || u.F != v.F || a[i].box.lengths != b[i].box.lengths ||
            a[i].parent != b[i].parent)
          return false;
      }
      return true;
    };
    for (const auto& s : steps) {
      const std::vector<sb::BoxPart> before = w->document()->boxes();
      w->boxesController()->selectParts({s.target});
      QVERIFY2(w->boxesController()->sculptWithStroke(s.op, s.stroke, s.second), sb::sculptOpName(s.op));
      const std::vector<sb::BoxPart> after = w->document()->boxes();
      QVERIFY2(!same(before, after), sb::sculptOpName(s.op));
      for (const auto& p : after) QVERIFY(sb::validateMesh(sb::partMesh(p)).closed());
      w->undoStack()->undo();
      QVERIFY2(same(w->document()->boxes(), before), sb::sculptOpName(s.op));
      w->undoStack()->redo();
      QVERIFY2(same(w->document()->boxes(), after), sb::sculptOpName(s.op));
      w->undoStack()->undo(); // each tool on the original boxes
    }
    // Join (two selected), mirror, copy and delete the same way.
    const std::vector<sb::BoxPart> before = w->document()->boxes();
    for (bool (BoxesController::*action)() : {&BoxesController::joinSelectedParts, &BoxesController::mirrorSelectedParts,
                                              &BoxesController::copySelectedParts, &BoxesController::deleteSelectedParts}) {
      w->boxesController()->selectParts({0, 1});
      QVERIFY((w->boxesController()->*action)());
      const std::vector<sb::BoxPart> after = w->document()->boxes();
      QVERIFY(!same(before, after));
      w->undoStack()->undo();
      QVERIFY(same(w->document()->boxes(), before));
      w->undoStack()->redo();
      QVERIFY(same(w->document()->boxes(), after));
      w->undoStack()->undo();
    }
    while (w->undoStack()->index() > start) w->undoStack()->undo();
    QVERIFY(w->document()->boxes().empty());
  }

  void cleanup() {
    delete w;
    w = nullptr;
  }
};

SB_GUI_TEST_MAIN(BoxesControllerTest)

#include "test_boxes_controller.moc"
