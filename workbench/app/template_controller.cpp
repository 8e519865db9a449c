// The Template workspace's controller (template_controller.h).
#include "workbench/app/template_controller.h"

#include <algorithm>
#include <cmath>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QFileDialog>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QMouseEvent>
#include <QScreen>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <opencv2/imgproc.hpp>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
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
#include "algorithms/deformation/model_from_sketch.h"
#include "algorithms/skeleton/joint_pairing.h"
#include "algorithms/skeleton/skin_weights.h"
#include "datasets/dataset_paths.h"
#include "datasets/makehuman.h"
#include "datasets/rig_cache.h"
#include "evaluation/deformation_comparison.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "evaluation/modelling_metrics.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/interaction_mode.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/status_progress.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/app/workspaces.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/template_pipeline.h"
#include "workbench/filters/vtkSbHandleDeform.h"
#include "workbench/filters/vtkSbModelFromSketch.h"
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
class TemplateController::GuidedContourMode : public InteractionMode {
public:
  explicit GuidedContourMode(TemplateController* w) : w_(w) {}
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
  TemplateController* w_;
  bool drawing_ = false;
  sb::Polyline2 stroke_;
};

// Template > Add anchor pairs (3.3.4) and Pair joints (3.3.5.1): a click in
// the sketch pane, then the matching click in the 3D view.
class TemplateController::PairingMode : public InteractionMode {
public:
  enum class Kind { Anchors, Joints };
  PairingMode(TemplateController* w, Kind kind) : w_(w), kind_(kind) {}
  QString name() const override { return kind_ == Kind::Anchors ? QObject::tr("add anchor pairs") : QObject::tr("pair joints"); }
  SketchInput sketchInput() const override { return SketchInput::Clicks; }
  void enter() override {
    pending_.reset();
    if (kind_ == Kind::Anchors) {
      w_->log(QObject::tr("anchor pairs: click a sketch stroke, then the matching point of its guided contour in the 3D view"));
      return;
    }
    w_->guarded(QObject::tr("Pair joints"), [&] {
      if (!w_->host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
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
  TemplateController* w_;
  Kind kind_;
  std::optional<Eigen::Vector2d> pending_; // the sketch point waiting for its 3D click
};

// Not a tool but the 3D view's default: after an LME deformation, Ctrl+drag
// moves the nearest handle's target and re-solves; the release is one undo step.
class TemplateController::HandleDragMode : public InteractionMode {
public:
  explicit HandleDragMode(TemplateController* w) : w_(w) {}
  QString name() const override { return QObject::tr("drag LME handles"); }
  bool viewMouse(const QMouseEvent& e, const Eigen::Vector2d&) override { return w_->handleDragEvent(e); }

private:
  TemplateController* w_;
};


TemplateController::TemplateController(ControllerHost host) : QObject(host.window), host_(std::move(host)) {
  guidedContourMode_ = std::make_unique<GuidedContourMode>(this);
  anchorPairMode_ = std::make_unique<PairingMode>(this, PairingMode::Kind::Anchors);
  jointPairMode_ = std::make_unique<PairingMode>(this, PairingMode::Kind::Joints);
  handleDragMode_ = std::make_unique<HandleDragMode>(this);
  buildMenu();
  buildDeformationPanel();
  Document* doc = host_.doc;
  connect(doc, &Document::meshChanged, this, [this](bool) {
    if (curveRig_ && curveRig_->weights.rows() != host_.doc->sourceMesh().vertexCount()) curveRig_.reset();
    refreshGuides();
    refreshJointMarkers();
  });
  connect(doc, &Document::sketchChanged, this, [this] { refreshGuides(); });
  connect(doc, &Document::guidedCurvesChanged, this, [this] { refreshGuidedCurves(); });
  connect(doc, &Document::projectLoaded, this, [this] { dropHandleEditor(); });
  connect(host_.undo, &QUndoStack::indexChanged, this, [this](int index) {
    // Undo or redo moves the shown mesh away from the handle editor's state: end the editing.
    if (index != host_.undo->count() || index < lastUndoIndex_) dropHandleEditor();
    lastUndoIndex_ = index;
  });
}

TemplateController::~TemplateController() = default; // the window turns every mode off before its controllers go

InteractionMode* TemplateController::viewFallback() const { return handleDragMode_.get(); }

void TemplateController::buildMenu() {
  QMenu* tpl = menu_ = new QMenu(tr("&Template"), host_.window);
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
    const QString path = QFileDialog::getSaveFileName(host_.window, tr("Export session"), QString(), tr("Sessions (*.json)"));
    if (!path.isEmpty()) exportSession(path);
  });
  tpl->addSeparator();
  QAction* guided = tpl->addAction(tr("Draw guided contour on the mesh"));
  guided->setToolTip(tr("Left-drag over the template in the 3D view: the stroke is picked onto the surface and "
                        "fitted with a cubic B-spline (thesis 3.3.3)"));
  host_.modes->bind(guided, guidedContourMode_.get());
  QAction* anchors = tpl->addAction(tr("Add anchor pairs"));
  anchors->setToolTip(tr("Click a sketch stroke, then the matching point of its guided contour in the 3D view (3.3.4)"));
  host_.modes->bind(anchors, anchorPairMode_.get());
  tpl->addAction(tr("Clear guided contours and anchors"), this, [this] {
    if (!host_.doc->guidedCurves().empty()) host_.undo->push(new SetGuidedCurvesCommand(host_.doc, {}, tr("Clear guided contours")));
  });
  QAction* joints = tpl->addAction(tr("Pair joints"));
  joints->setToolTip(tr("Click in the sketch to place a joint, then near a template joint (shown as dots) in the 3D view"));
  host_.modes->bind(joints, jointPairMode_.get());
  tpl->addAction(tr("Clear joint pairs"), this, [this] {
    if (host_.doc->jointPairs().empty()) return;
    sb::Sketch s = host_.doc->sketch();
    s.joints.clear();
    host_.undo->push(new SetJointPairsCommand(host_.doc, s, {}, tr("Clear joint pairs")));
  });
  tpl->addAction(tr("Open MakeHuman template..."), this, [this] {
    bool ok = false;
    const QString spec = QInputDialog::getText(host_.window, tr("MakeHuman template"),
                                               tr("Variant (GENDER-LEVELmuscle-LEVELweight-POSE, optional @TRIANGLES):"),
                                               QLineEdit::Normal, "female-averagemuscle-averageweight-A", &ok);
    if (ok) openMakeHumanTemplate(spec);
  });
  autoJoints_ = tpl->addAction(tr("Automatic joint pairs (skeleton step)"));
  autoJoints_->setCheckable(true);
  autoJoints_->setToolTip(tr("Deformations start with the skeleton step: the sketch's skeleton paired with the template's "
                             "(its rig, or a curve skeleton by mean-curvature flow)"));

  // The Template workspace's tools: the menu's actions as buttons.
  dock_ = new QDockWidget(tr("Template"), host_.window);
  dock_->setObjectName("templateDock");
  QWidget* buttons = actionButtons(tpl);
  buttons->setObjectName("templateTools");
  dock_->setWidget(scrollable(buttons));
}

void TemplateController::buildDeformationPanel() {
  auto* deform = new QSplitter(Qt::Horizontal);
  deformChart_ = new ChartView;
  deformChart_->setObjectName("deformationChart");
  deformTable_ = new QTableWidget(0, 0);
  deformTable_->setObjectName("deformationTable");
  deformTable_->verticalHeader()->hide();
  deformTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  compareView_ = new VtkViewWidget;
  compareView_->setObjectName("comparisonView");
  deform->addWidget(deformChart_);
  deform->addWidget(deformTable_);
  deform->addWidget(compareView_);
  host_.evaluation->addTab(deform, tr("Deformation: MVC vs LME vs ARAP"));
}

void TemplateController::refreshGuides() {
  // The occluding contours of the sketch camera: under the sketch (2D) and on the mesh (3D view, thesis Fig. 35).
  if (!contourActor_) {
    contourActor_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> m;
    m->SetResolveCoincidentTopologyToPolygonOffset();
    contourActor_->SetMapper(m);
    contourActor_->GetProperty()->SetColor(0.35, 0.7, 0.95);
    contourActor_->GetProperty()->SetLineWidth(2);
    contourActor_->GetProperty()->SetLighting(false);
    host_.view->renderer()->AddActor(contourActor_);
  }
  contourActor_->SetVisibility(false);
  if (!host_.doc->hasMesh() || !host_.doc->sketch().camera) {
    host_.sketch->setGuides({});
    host_.view->update();
    return;
  }
  guarded(tr("Contour guides"), [&] {
    vtkPolyData* pd = host_.doc->displayedMesh();
    const sb::TriMesh m = sb::fromPolyData(pd);
    const sb::Camera& cam = *host_.doc->sketch().camera;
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
    host_.sketch->setGuides(sb::projectCurves(visible, cam));
    vtkPolyDataMapper::SafeDownCast(contourActor_->GetMapper())->SetInputData(sb::polylinesToPolyData(visible));
    contourActor_->SetVisibility(true);
    host_.view->update();
  });
}

bool TemplateController::useViewAsSketchCamera() {
  return guarded(tr("Sketch in this view"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
    sb::Sketch s = host_.doc->sketch();
    host_.view->renderer()->ResetCameraClippingRange();
    s.camera = sb::cameraFromVtk(host_.view->renderer()->GetActiveCamera(), s.canvasWidth, s.canvasHeight);
    host_.undo->push(new SetSketchCommand(host_.doc, s, tr("Sketch in this view")));
    log(tr("sketch camera set from the 3D view; draw along the blue silhouette to reshape the template"));
  });
}

sb::Session TemplateController::sessionFromSketch(const sb::TriMesh& mesh) {
  std::vector<int> skipped;
  sb::Session session = sb::sessionForTemplate(mesh, host_.doc->sketch(), host_.doc->guidedCurves(), host_.doc->jointPairs(), &skipped);
  QStringList numbers;
  for (int i : skipped) numbers << QString::number(i + 1);
  if (!numbers.isEmpty()) log(tr("strokes %1 are not near the silhouette and were not used").arg(numbers.join(", ")));
  return session;
}

void TemplateController::setUpHandleEditor(const sb::TriMesh& rest, vtkPolyData* handles) {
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
    host_.view->renderer()->AddActor(handleActor_);
  }
  vtkPolyDataMapper::SafeDownCast(handleActor_->GetMapper())->SetInputData(editHandles_);
  handleActor_->VisibilityOn();
  log(tr("%1 handles stay editable: Ctrl+drag one in the 3D view to re-solve from the stored factorisation")
          .arg(editHandles_->GetNumberOfPoints()));
}

void TemplateController::dropHandleEditor() {
  handleEditor_ = nullptr;
  editHandles_ = nullptr;
  draggedHandle_ = -1;
  if (handleActor_) handleActor_->VisibilityOff();
}

int TemplateController::handleCount() const { return editHandles_ ? static_cast<int>(editHandles_->GetNumberOfPoints()) : 0; }

int TemplateController::handleFactorisations() const { return handleEditor_ ? handleEditor_->GetSetupCount() : 0; }

Eigen::Vector3d TemplateController::handleTarget(int handle) const {
  double p[3] = {0, 0, 0};
  if (editHandles_ && handle >= 0 && handle < handleCount()) editHandles_->GetPoint(handle, p);
  return {p[0], p[1], p[2]};
}

void TemplateController::moveHandle(int handle, const Eigen::Vector3d& target) {
  if (!handleEditor_ || handle < 0 || handle >= handleCount())
    throw sb::Error(sb::ErrorCode::InvalidArgument, "no editable handle " + std::to_string(handle));
  editHandles_->GetPoints()->SetPoint(handle, target.x(), target.y(), target.z());
  editHandles_->Modified();
  sb::updateOrThrow(handleEditor_, "interactive LME");
  vtkPolyDataMapper::SafeDownCast(host_.meshActor->GetMapper())->SetInputData(handleEditor_->GetOutput());
  host_.view->update();
}

bool TemplateController::dragHandle(int handle, const Eigen::Vector3d& target) {
  return guarded(tr("Move handle"), [&] {
    moveHandle(handle, target);
    host_.undo->push(new ReplaceMeshCommand(host_.doc, sb::fromPolyData(handleEditor_->GetOutput()), host_.doc->meshName(), host_.doc->meshPath(),
                                       false, tr("Move handle")));
  });
}

bool TemplateController::handleDragEvent(const QMouseEvent& e) {
  const QMouseEvent* me = &e;
  const qreal dpr = host_.view->devicePixelRatioF();
  const QEvent* event = &e;
  if (!handleEditor_ || handleCount() == 0) return false;
  vtkRenderer* ren = host_.view->renderer();
  auto toDisplay = [&](const Eigen::Vector3d& w) {
    ren->SetWorldPoint(w.x(), w.y(), w.z(), 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    return Eigen::Vector3d(d[0], d[1], d[2]);
  };
  const Eigen::Vector2d mouse(me->position().x() * dpr, (host_.view->height() - 1 - me->position().y()) * dpr);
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
      host_.undo->push(new ReplaceMeshCommand(host_.doc, sb::fromPolyData(handleEditor_->GetOutput()), host_.doc->meshName(),
                                         host_.doc->meshPath(), false, tr("Move handle")));
    });
    return true;
  }
  return false;
}

sb::TemplatePipelineOptions TemplateController::pipelineOptions(const std::string& method) const {
  sb::TemplatePipelineOptions o;
  o.method = method;
  o.automaticJoints = autoJoints_ && autoJoints_->isChecked();
  // The rig of the skeleton step: the template's own, else a curve skeleton already built for pairing.
  if (host_.doc->rig()) o.rig = host_.doc->rig().get();
  else if (curveRig_ && curveRig_->weights.rows() == host_.doc->sourceMesh().vertexCount()) o.rig = curveRig_.get();
  return o;
}

const sb::Rig& TemplateController::templateRig() {
  if (host_.doc->rig()) return *host_.doc->rig();
  if (!curveRig_) {
    const WaitCursor wait;
    sb::Timer t;
    curveRig_ = std::make_shared<const sb::Rig>(sb::cachedCurveSkeletonRig(host_.doc->sourceMesh()));
    log(tr("curve skeleton of the template (mean-curvature flow): %1 bones in %2 ms").arg(curveRig_->bones.size()).arg(t.milliseconds(), 0, 'f', 0));
  }
  return *curveRig_;
}

void TemplateController::setJointMode(bool on) {
  if (on) host_.modes->set(jointPairMode_.get());
  else host_.modes->release(jointPairMode_.get());
}

const sb::Rig* TemplateController::pairingRig() const { return host_.doc->rig() ? host_.doc->rig().get() : curveRig_.get(); }

void TemplateController::refreshJointMarkers() {
  std::vector<sb::Polyline3> bones;
  const sb::Rig* rig = host_.doc->rig() ? host_.doc->rig().get() : curveRig_.get();
  if (host_.modes->isOn(jointPairMode_.get()) && rig)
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
    overlay->SetActiveCamera(host_.view->renderer()->GetActiveCamera());
    host_.view->renderWindow()->SetNumberOfLayers(2);
    host_.view->renderWindow()->AddRenderer(overlay);
    overlay->AddActor(jointActor_);
  }
  vtkPolyDataMapper::SafeDownCast(jointActor_->GetMapper())->SetInputData(sb::polylinesToPolyData(bones));
  jointActor_->SetVisibility(!bones.empty());
  host_.view->update();
}

bool TemplateController::addJointPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx) {
  return guarded(tr("Pair joints"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
    const sb::Rig& rig = templateRig();
    const sb::Camera cam = viewCamera();
    const auto joints = sb::projectedJoints(rig.bones, cam, 0.0);
    int best = -1;
    double bestD = 20.0 * host_.view->devicePixelRatioF();
    for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
      const double d = (joints[static_cast<std::size_t>(j)].pixel - viewPx).norm();
      if (d < bestD) bestD = d, best = j;
    }
    if (best < 0) throw sb::Error(sb::ErrorCode::InvalidSketch, "no template joint near that point of the 3D view");
    const std::string key = joints[static_cast<std::size_t>(best)].key;
    sb::Sketch s = host_.doc->sketch();
    std::vector<sb::JointPair> pairs = host_.doc->jointPairs();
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
    host_.undo->push(new SetJointPairsCommand(host_.doc, s, pairs, tr("Pair joint %1").arg(QString::fromStdString(key))));
    log(tr("joint pair: %1 <-> sketch joint %2").arg(QString::fromStdString(key), QString::fromStdString(name)));
  });
}

bool TemplateController::openMakeHumanTemplate(const QString& spec) {
  return guarded(tr("Open MakeHuman template %1").arg(spec), [&] {
    const WaitCursor wait;
    const std::string dir = sb::resolveDataset("makehuman").path;
    sb::HumanTemplate h = sb::makeHumanTemplate(sb::loadMakeHuman(dir), spec.toStdString());
    auto rig = std::make_shared<const sb::Rig>(sb::Rig{h.bones, h.weights});
    host_.undo->push(new ReplaceMeshCommand(host_.doc, std::move(h.mesh), "makehuman:" + spec, QString(), true,
                                       tr("Open MakeHuman template %1").arg(spec), rig));
    log(tr("MakeHuman template %1: %2 triangles, %3 bones (joints pair with its rig)")
            .arg(spec)
            .arg(host_.doc->sourceMesh().faceCount())
            .arg(rig->bones.size()));
  });
}

void TemplateController::setAutomaticJoints(bool on) { autoJoints_->setChecked(on); }

sb::Camera TemplateController::viewCamera() const {
  const qreal dpr = host_.view->devicePixelRatioF();
  host_.view->renderer()->ResetCameraClippingRange();
  return sb::cameraFromVtk(host_.view->renderer()->GetActiveCamera(), static_cast<int>(host_.view->width() * dpr),
                           static_cast<int>(host_.view->height() * dpr));
}

void TemplateController::setGuidedContourMode(bool on) {
  if (on) host_.modes->set(guidedContourMode_.get());
  else host_.modes->release(guidedContourMode_.get());
}

void TemplateController::setAnchorMode(bool on) {
  if (on) host_.modes->set(anchorPairMode_.get());
  else host_.modes->release(anchorPairMode_.get());
}

bool TemplateController::addGuidedContour(const sb::Polyline2& viewPixels) {
  return guarded(tr("Draw guided contour"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "open a template mesh first");
    const sb::Sketch& sk = host_.doc->sketch();
    if (!sk.camera) throw sb::Error(sb::ErrorCode::InvalidSketch, "no sketch camera: use Template > Sketch in this view first");
    if (sk.strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "sketch the stroke the contour belongs to first");
    const sb::TriMesh mesh = host_.doc->displayedTriMesh();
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
    std::vector<sb::SessionCurve> curves = host_.doc->guidedCurves();
    curves.erase(std::remove_if(curves.begin(), curves.end(),
                                [&](const sb::SessionCurve& c) { return c.sketchStroke == curve.sketchStroke; }),
                 curves.end());
    curves.push_back(curve);
    host_.undo->push(new SetGuidedCurvesCommand(host_.doc, curves, tr("Draw guided contour")));
    log(tr("guided contour of %1 points for stroke %2").arg(curve.guidedContour.size()).arg(curve.sketchStroke + 1));
  });
}

bool TemplateController::addAnchorPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx) {
  return guarded(tr("Add anchor pair"), [&] {
    const sb::Sketch& sk = host_.doc->sketch();
    // The sketch point: the nearest point of any stroke that has a guided contour.
    std::vector<sb::SessionCurve> curves = host_.doc->guidedCurves();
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
    best = 20.0 * host_.view->devicePixelRatioF();
    const auto& g = curves[static_cast<std::size_t>(curve)].guidedContour.points;
    for (int i = 0; i < static_cast<int>(g.size()); ++i)
      if ((cam.project(g[static_cast<std::size_t>(i)]) - viewPx).norm() < best)
        best = (cam.project(g[static_cast<std::size_t>(i)]) - viewPx).norm(), contourPoint = i;
    if (contourPoint < 0) throw sb::Error(sb::ErrorCode::InvalidSketch, "the click is not near that stroke's guided contour in the 3D view");
    auto& anchors = curves[static_cast<std::size_t>(curve)].anchors;
    if (anchors.size() >= 10) throw sb::Error(sb::ErrorCode::InvalidSketch, "a curve takes at most 10 anchor pairs (thesis 3.3.4)");
    anchors.emplace_back(strokePoint, contourPoint);
    std::sort(anchors.begin(), anchors.end());
    host_.undo->push(new SetGuidedCurvesCommand(host_.doc, curves, tr("Add anchor pair")));
    log(tr("anchor pair: stroke point %1 <-> contour point %2").arg(strokePoint).arg(contourPoint));
  });
}

void TemplateController::refreshGuidedCurves() {
  std::vector<sb::Polyline3> lines;
  for (const auto& c : host_.doc->guidedCurves()) lines.push_back(c.guidedContour);
  if (!guidedActor_) {
    guidedActor_ = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> m;
    guidedActor_->SetMapper(m);
    guidedActor_->GetProperty()->SetColor(0.95, 0.75, 0.1);
    guidedActor_->GetProperty()->SetLineWidth(3);
    guidedActor_->GetProperty()->SetLighting(false);
    host_.view->renderer()->AddActor(guidedActor_);
  }
  vtkPolyDataMapper::SafeDownCast(guidedActor_->GetMapper())->SetInputData(sb::polylinesToPolyData(lines));
  guidedActor_->SetVisibility(!lines.empty());
  host_.view->update();
}

bool TemplateController::deformToSketch(const QString& method) {
  return guarded(tr("Deform to sketch (%1)").arg(method), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    const WaitCursor wait;
    const sb::TriMesh mesh = host_.doc->displayedTriMesh();
    const sb::Session session = sessionFromSketch(mesh);
    const sb::TemplatePipelineRun r = sb::runTemplatePipeline(mesh, session, pipelineOptions(method.toStdString()));
    const sb::DeformationQuality q = sb::deformationQuality(mesh, r.mesh, session, r.handles.vertices);
    host_.undo->push(new ReplaceMeshCommand(host_.doc, r.mesh, host_.doc->meshName(), host_.doc->meshPath(), false,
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

bool TemplateController::modelFromSketch(const QString& method) {
  return guarded(tr("Model from sketch (%1)").arg(method.toUpper()), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    if (host_.doc->sketch().strokes.empty())
      throw sb::Error(sb::ErrorCode::InvalidSketch, "the sketch is empty: draw the character's outline in the sketch pane first");
    const WaitCursor wait;
    const sb::TriMesh mesh = host_.doc->displayedTriMesh();
    host_.view->renderer()->ResetCameraClippingRange();
    const sb::Sketch& sketch = host_.doc->sketch();
    const sb::Camera view = sb::cameraFromVtk(host_.view->renderer()->GetActiveCamera(), sketch.canvasWidth, sketch.canvasHeight);
    sb::ModelFromSketchParams params;
    params.deformation.method = sb::parseDeformationMethod(method.toStdString());
    const bool ownRig = host_.doc->rig() && host_.doc->rig()->weights.rows() == mesh.vertexCount();
    const sb::Rig rig = ownRig ? *host_.doc->rig() : sb::cachedCurveSkeletonRig(mesh);
    const StatusProgress::Task task = host_.progress->begin(tr("Model from sketch"));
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
    host_.undo->beginMacro(text);
    // The user's strokes stay as drawn; the silhouette pieces the curves use follow them.
    sb::Sketch kept = r.session.sketch;
    kept.strokes = sketch.strokes;
    kept.strokes.insert(kept.strokes.end(), r.session.sketch.strokes.begin(), r.session.sketch.strokes.end());
    std::vector<sb::SessionCurve> curves = r.session.curves;
    for (auto& c : curves) c.sketchStroke += static_cast<int>(sketch.strokes.size());
    host_.undo->push(new SetJointPairsCommand(host_.doc, kept, r.session.jointPairs, text));
    host_.undo->push(new SetGuidedCurvesCommand(host_.doc, curves, text));
    host_.undo->push(new ReplaceMeshCommand(host_.doc, r.mesh, host_.doc->meshName(), host_.doc->meshPath(), false, text));
    host_.undo->endMacro();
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

bool TemplateController::compareDeformations() {
  return guarded(tr("Compare deformations"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    const WaitCursor wait;
    const sb::TriMesh mesh = host_.doc->displayedTriMesh();
    const sb::Session session = sessionFromSketch(mesh);
    const sb::DeformationComparison cmp = sb::compareDeformationMethods(mesh, session, pipelineOptions("lme"), host_.doc->meshName().toStdString());
    fillResultsTable(deformTable_, cmp.table);
    deformChart_->setChart(cmp.timing);
    // Side by side in the panel's view: each result shifted along the sketch view's right axis.
    compareView_->renderer()->RemoveAllViewProps();
    const double width = (sb::boundingBox(mesh).max - sb::boundingBox(mesh).min).maxCoeff() * 1.1;
    const sb::Camera& c = session.camera;
    const Eigen::Vector3d right = c.viewDirection().cross(c.up).normalized();
    const double colours[3][3] = {{0.0, 0.45, 0.7}, {0.9, 0.62, 0.0}, {0.0, 0.62, 0.45}}; // blue, orange, green
    for (std::size_t k = 0; k < cmp.runs.size(); ++k) {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(sb::toPolyData(cmp.runs[k].run.mesh));
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(colours[k % 3][0], colours[k % 3][1], colours[k % 3][2]);
      const Eigen::Vector3d offset = right * width * (static_cast<double>(k) - 1);
      actor->SetPosition(offset.x(), offset.y(), offset.z());
      compareView_->renderer()->AddActor(actor);
    }
    vtkCamera* cam = compareView_->renderer()->GetActiveCamera();
    cam->SetPosition(session.camera.position.data());
    cam->SetFocalPoint(session.camera.focalPoint.data());
    cam->SetViewUp(session.camera.up.data());
    compareView_->renderer()->ResetCamera();
    compareView_->update();
    host_.showEvaluationPanel(deformChart_);
    showComparisonWindow(cmp.gallery, session);
    log(tr("compared MVC (blue), LME (orange) and ARAP (green) on %1 curve(s)").arg(session.curves.size()));
  });
}

bool TemplateController::exportSession(const QString& path) {
  return guarded(tr("Export session"), [&] {
    if (!host_.doc->hasMesh()) throw sb::Error(sb::ErrorCode::InvalidMesh, "there is no template mesh");
    sb::Session session = sessionFromSketch(host_.doc->displayedTriMesh());
    session.templateMesh = host_.doc->meshPath().toStdString();
    sb::saveSession(session, path.toStdString());
    log(tr("session written to %1 (%2 curve(s)); repeat it with: sketchbench deform --session %1 --out result.obj")
            .arg(path)
            .arg(session.curves.size()));
  });
}

void TemplateController::showComparisonWindow(const std::vector<sb::GalleryColumn>& columns, const sb::Session& session) {
  if (!compareWindow_) {
    compareWindow_ = new QDialog(host_.window);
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
  const QRect avail = host_.window->screen() ? host_.window->screen()->availableGeometry() : QRect(0, 0, 1366, 768);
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

} // namespace sb::app
