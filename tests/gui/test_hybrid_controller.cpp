// The Hybrid workspace's controller (HybridController) under Xvfb: primitives
// drawn with the mouse and from strokes, connected, mirrored, re-sectioned
// from the dock, united into a watertight base mesh, a vertex edit, a relief
// by shape from shading transferred onto a painted region, the SFS sweep
// panel, and every step undone back to the start.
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

#include "algorithms/core/mesh_validation.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "tests/gui/gui_test_util.h"
#include "tests/gui/workbench_fixture.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/document.h"
#include "workbench/app/hybrid_controller.h"
#include "workbench/app/main_window.h"
#include "workbench/app/property_panel.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/vtk_view_widget.h"

using namespace sb::app;
using sb::test::drag;
using sb::test::grayVariance;
using sb::test::writeShadedSphere;

class HybridControllerTest : public QObject {
  Q_OBJECT
  MainWindow* w = nullptr;

private slots:
  void init() { SB_INIT_DEFAULT_WORKBENCH(w); }

  // The hybrid modeller (thesis ch. 4, Figs. 51-55): a simple character (torso,
  // head, arms, legs, feet) from strokes, the limbs connected and mirrored,
  // united into one watertight mesh and exported; a vertex edit; a relief from
  // a shaded photo transferred onto a painted region; the sweep panel; and
  // undo back to the start restores the template exactly.
  void hybridModellerBuildsDetailsAndUndoes() {
    const int start = w->undoStack()->index();
    const sb::TriMesh before = w->document()->sourceMesh();
    const std::size_t strokes = w->document()->sketch().strokes.size();
    vtkCamera* camera = w->modelView()->renderer()->GetActiveCamera();
    double pos[3], focal[3], up[3];
    camera->GetPosition(pos);
    camera->GetFocalPoint(focal);
    camera->GetViewUp(up);
    SketchPane* pane = w->sketchPane();
    const auto at = [&](double x, double y) { return pane->toWidget(Eigen::Vector2d(x, y)); };
    const auto line = [](Eigen::Vector2d a, Eigen::Vector2d b) {
      sb::Polyline2 p;
      for (int k = 0; k <= 20; ++k) p.points.push_back(a + (b - a) * (k / 20.0));
      return p;
    };
    w->hybridController()->setPrimitiveTool("ellipsoid");
    drag(pane, at(260, 200), at(380, 380), 16); // the torso, drawn with the mouse
    QCOMPARE(int(w->document()->primitives().size()), 1);
    QCOMPARE(w->document()->sketch().strokes.size(), strokes); // a primitive, not a sketch stroke
    QVERIFY(w->hybridController()->addPrimitiveFromStroke("ellipsoid", line({290, 120}, {350, 215})));  // head
    QVERIFY(w->hybridController()->addPrimitiveFromStroke("cylinder", line({370, 240}, {470, 300})));   // arm, from the torso's rim
    const auto& arm = w->document()->primitives()[2];
    QVERIFY(std::abs(arm.controls.front().x() - 370) > 1.0); // connected: drawn into the torso
    w->hybridController()->selectPrimitives({2});
    QVERIFY(w->hybridController()->mirrorSelectedPrimitives());
    QVERIFY(w->hybridController()->addPrimitiveFromStroke("cylinder", line({300, 360}, {290, 500}))); // leg
    QVERIFY(w->hybridController()->addPrimitiveFromStroke("box", line({268, 490}, {318, 515})));      // foot
    w->hybridController()->selectPrimitives({4, 5});
    QVERIFY(w->hybridController()->mirrorSelectedPrimitives());
    QCOMPARE(int(w->document()->primitives().size()), 8);
    QVERIFY(w->hybridController()->mirrorSelectedPrimitives()); // mirroring again is allowed: two more; undone at once
    QCOMPARE(int(w->document()->primitives().size()), 10);
    w->undoStack()->undo();
    QCOMPARE(int(w->document()->primitives().size()), 8);
    w->hybridController()->selectPrimitives({1});
    QVERIFY(w->hybridController()->setPrimitiveSubdivisions(2, 4));
    QCOMPARE(w->document()->primitives()[2].subdivisions, 4);
    QVERIFY(w->hybridController()->transformSelectedPrimitives(Eigen::Vector3d(0, 2, 0), 1.05));
    // One section of the arm through the dock: control 1 flattened and turned.
    w->hybridController()->selectPrimitives({2});
    w->findChild<QSpinBox*>("sectionControl")->setValue(1);
    w->findChild<QDoubleSpinBox*>("sectionSu")->setValue(20);
    w->findChild<QDoubleSpinBox*>("sectionSv")->setValue(8);
    w->findChild<QDoubleSpinBox*>("sectionTheta")->setValue(30);
    QTest::mouseClick(w->findChild<QPushButton*>("applySection"), Qt::LeftButton);
    const auto& sections = w->document()->primitives()[2].sections;
    QCOMPARE(int(sections.size()), int(w->document()->primitives()[2].controls.size())); // per control from now on
    QCOMPARE(sections[1].x(), 20.0);
    QVERIFY(std::abs(sections[1].z() - M_PI / 6) < 1e-12);
    // The others keep the radius the arm was drawn with: the dock's default, the cylinder schema's.
    QCOMPARE(sections[0].x(), std::get<double>(sb::cylinderStrokeSchema().field("Radius").spec.defaultValue));
    w->hybridController()->setPrimitiveTool("");
    QVERIFY(!w->sketchPane()->overlay().empty()); // outlines over the sketch
    QVERIFY(w->hybridController()->buildBaseMesh());
    const sb::TriMesh base = w->document()->sourceMesh();
    const sb::MeshReport rep = sb::validateMesh(base);
    QVERIFY(rep.closed() && rep.manifold());
    QCOMPARE(rep.components, 1);
    QTemporaryDir dir;
    QVERIFY(w->exportMesh(dir.filePath("base.obj")));
    QVERIFY(sb::validateMesh(Document::readMesh(dir.filePath("base.obj"))).closed());
    QTest::qWait(100);
    QVERIFY(grayVariance(w->modelView()->grabFramebuffer()) > 50.0);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-hybrid-base.png"));

    // A vertex edit: the picked vertex moves, undo restores the base mesh.
    int front = 0;
    base.V.col(2).maxCoeff(&front);
    QVERIFY(w->hybridController()->pickEditVertex(base.V.row(front).transpose()));
    QCOMPARE(w->hybridController()->editVertex(), front);
    sb::FalloffTransform pull;
    pull.translation = Eigen::Vector3d(0, 0, 6);
    QVERIFY(w->hybridController()->editVertices(pull));
    QCOMPARE(w->document()->sourceMesh().V(front, 2), base.V(front, 2) + 6);
    w->undoStack()->undo();
    QVERIFY(w->document()->sourceMesh().V == base.V);

    // Detail: a shaded sphere as the photo, its relief on the chest.
    QVERIFY(writeShadedSphere(dir.filePath("photo.png"), 48, 20, Eigen::Vector3d(0.3, 0.2, 1)));
    QVERIFY(!w->hybridController()->transferDetail()); // nothing painted, no relief: refused, nothing lost
    QVERIFY(w->hybridController()->openReliefPhoto(dir.filePath("photo.png")));
    // The SFS panel is generated from the method's schema: the photo's light, Tsai-Shah.
    auto* sfs = w->findChild<PropertyPanel*>("sfsProperties");
    QVERIFY(sfs);
    QCOMPARE(sfs->editorCount(), int(sb::shapeFromShadingSchema().fields().size()));
    QCOMPARE(sfs->findChild<QSpinBox*>("property_TsaiShahIterations")->value(), sb::TsaiShahParams{}.iterations);
    sfs->findChild<QComboBox*>("property_Method")->setCurrentText("tsai-shah");
    sfs->findChild<QDoubleSpinBox*>("property_LightX")->setValue(0.3);
    sfs->findChild<QDoubleSpinBox*>("property_LightY")->setValue(0.2);
    QVERIFY(sfs->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-sfs-panel.png"));
    w->findChild<QDoubleSpinBox*>("reliefScale")->setValue(3.0);
    // The reconstructing method is in the method list: its relief of the shaded sphere is a dome (centre above the rim).
    sfs->findChild<QComboBox*>("property_Method")->setCurrentText("height-lm");
    QVERIFY(w->hybridController()->computeRelief());
    {
      const sb::TriMesh& dome = w->hybridController()->reliefMesh();
      QVERIFY(!dome.empty());
      Eigen::Index top = 0;
      dome.V.col(2).maxCoeff(&top);
      const Eigen::RowVector3d lo = dome.V.colwise().minCoeff(), hi = dome.V.colwise().maxCoeff();
      const double offCentre = (dome.V.row(top).head<2>() - 0.5 * (lo + hi).head<2>()).norm(), width = hi.x() - lo.x();
      QVERIFY2(offCentre < 0.2 * width, qPrintable(QString("the highest point is %1 of the width off centre").arg(offCentre / width)));
      QVERIFY(hi.z() - lo.z() > 0.2 * width); // a dome, not a flat relief
    }
    sfs->findChild<QComboBox*>("property_Method")->setCurrentText("tsai-shah");
    QVERIFY(w->hybridController()->computeRelief());
    QVERIFY(!w->hybridController()->reliefMesh().empty());
    QVERIFY(!w->hybridController()->reliefPreview()->pixmap().isNull());
    w->hybridController()->setPaintMode(true);
    QVERIFY(w->hybridController()->paintDetailAt(base.V.row(front).transpose()));
    QVERIFY(w->hybridController()->paintedVertexCount() > 3);
    QVERIFY(w->hybridController()->transferDetail());
    QVERIFY(w->document()->sourceMesh().vertexCount() > base.vertexCount());
    QCOMPARE(w->document()->meshName(), QString("base mesh (detailed)"));
    w->hybridController()->setPaintMode(false);
    QTest::qWait(100);
    QVERIFY(w->grab().toImage().save(QString(SB_BINARY_DIR) + "/gui-test-hybrid-detail.png"));
    w->undoStack()->undo();
    QCOMPARE(w->document()->sourceMesh().vertexCount(), base.vertexCount());

    // The sweep panel.
    QVERIFY(w->hybridController()->runSfsSweep("mu"));
    QVERIFY(w->hybridController()->sweepChart()->plotCount() >= 1);
    QVERIFY(w->hybridController()->runSfsSweep("noise")); // every method, height-lm included
    QCOMPARE(w->hybridController()->sweepChart()->plotCount(), 3);
    QVERIFY(!w->hybridController()->runSfsSweep("nonsense"));

    while (w->undoStack()->index() > start) w->undoStack()->undo();
    QVERIFY(w->document()->primitives().empty());
    QVERIFY(w->document()->sourceMesh().V == before.V);
    camera->SetPosition(pos); // the template's view for the tests after this one
    camera->SetFocalPoint(focal);
    camera->SetViewUp(up);
    w->modelView()->renderer()->ResetCameraClippingRange();
  }

  void cleanup() {
    delete w;
    w = nullptr;
  }
};

SB_GUI_TEST_MAIN(HybridControllerTest)

#include "test_hybrid_controller.moc"
