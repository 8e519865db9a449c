#include "workbench/app/scenario_player.h"

#include <filesystem>

#include <QFileDialog>
#include <QMenu>
#include <QUndoStack>

#include "algorithms/boxes/box_parts.h"
#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/sketch.h"
#include "algorithms/primitives/primitive_editing.h"
#include "algorithms/primitives/primitives.h"
#include "evaluation/scenario.h"
#include "datasets/scenarios.h"
#include "datasets/template_meshes.h"
#include "workbench/app/boxes_controller.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/hybrid_controller.h"
#include "workbench/app/main_window.h"
#include "workbench/app/template_controller.h"
#include "workbench/app/workspaces.h"

namespace sb::app {

namespace {

Polyline2 polylineOf(const nlohmann::json& a) {
  Polyline2 p;
  for (const auto& q : a) p.points.emplace_back(q[0].get<double>(), q[1].get<double>());
  return p;
}

Stroke strokeOf(const Polyline2& p) {
  Stroke s;
  for (std::size_t k = 0; k < p.points.size(); ++k) s.points.push_back({p.points[k], 0.01 * static_cast<double>(k), 1.0});
  return s;
}

} // namespace

ScenarioPlayer::ScenarioPlayer(MainWindow* window) : QObject(window), w_(window) {
  // Undoing past a step's start steps the player back to that step.
  connect(w_->undoStack(), &QUndoStack::indexChanged, this, [this](int index) {
    while (next_ > 0 && index < stepStart_[static_cast<std::size_t>(next_ - 1)]) {
      --next_;
      const ScenarioStep& undone = scenario_.steps[static_cast<std::size_t>(next_)];
      if ((undone.action == "box" || undone.action == "primitive") && !partNames_.empty()) partNames_.pop_back();
      if (undone.action == "mirror")
        for (std::size_t k = 0; k < undone.args["names"].size() && !partNames_.empty(); ++k) partNames_.pop_back();
    }
  });
}

bool ScenarioPlayer::open(const QString& nameOrPath) {
  try {
    Scenario s = findScenario(nameOrPath.toStdString());
    scenario_ = std::move(s);
  } catch (const Error& e) {
    w_->log(tr("Open scenario: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  next_ = 0;
  stepStart_.assign(scenario_.steps.size(), 0);
  partNames_.clear();
  if (scenario_.system == "boxes") w_->setWorkspace(Workspace::Boxes);
  if (scenario_.system == "template") w_->setWorkspace(Workspace::Template);
  if (scenario_.system == "hybrid") w_->setWorkspace(Workspace::Hybrid);
  w_->log(tr("scenario %1 (%2): %3 steps; File > Scenario > Next step (Ctrl+Shift+N) or Run to the end")
              .arg(QString::fromStdString(scenario_.name))
              .arg(QString::fromStdString(scenario_.thesisFigures))
              .arg(scenario_.steps.size()));
  return true;
}

int ScenarioPlayer::partIndex(const std::string& name) const {
  for (std::size_t i = 0; i < partNames_.size(); ++i)
    if (partNames_[i] == name) return static_cast<int>(i);
  throw Error(ErrorCode::InvalidArgument, "the scenario's part '" + name + "' is not in the document");
}

bool ScenarioPlayer::runModelStep(const nlohmann::json& a) {
  // The template in the 3D view (unless it is the document's already), seen in the step's view.
  const std::string spec = a["template"].get<std::string>();
  const std::string path = templateMeshPath(spec);
  if (!w_->document()->hasMesh() || std::filesystem::path(w_->document()->meshPath().toStdString()) != std::filesystem::absolute(path))
    if (!w_->openMesh(QString::fromStdString(path))) return false;
  const sb::TriMesh mesh = w_->document()->sourceMesh();
  const ModelFrame frame = templateModelFrame(spec);
  const BoundingBox box = boundingBox(mesh);
  sb::Sketch sketch = w_->document()->sketch();
  w_->lookFrom(cameraForView(parseViewSpec(a.value("view", std::string("0,0"))), box.center(), 0.5 * box.diagonal(), sketch.canvasWidth, frame));
  // The strokes, drawn in the sketch pane on a clear sheet, then Template > Model from sketch.
  sketch.strokes.clear();
  sketch.joints.clear();
  sketch.anchors.clear();
  for (const auto& st : a["strokes"]) sketch.strokes.push_back(strokeOf(polylineOf(st)));
  w_->undoStack()->push(new SetSketchCommand(w_->document(), sketch, tr("Scenario sketch")));
  return w_->templateController()->modelFromSketch(QString::fromStdString(a.value("method", std::string("lme"))));
}

bool ScenarioPlayer::runHybridStep(const ScenarioStep& step) {
  // The Hybrid workspace's commands, with the dock's settings the step chooses.
  const nlohmann::json& a = step.args;
  if (step.action == "primitive") {
    w_->hybridController()->setPrimitiveToolSettings(a.value("radius", CylinderStrokeParams{}.radius), a.value("level", GeneralizedCylinderParams{}.subdivisions));
    const std::size_t before = w_->document()->primitives().size();
    const bool ok = w_->hybridController()->addPrimitiveFromStroke(QString::fromStdString(a["type"].get<std::string>()), polylineOf(a["stroke"]));
    if (ok && w_->document()->primitives().size() == before + 1) partNames_.push_back(a["part"].get<std::string>());
    return ok;
  }
  if (step.action == "section") {
    const Eigen::Vector3d s(a["su"].get<double>(), a["sv"].get<double>(), a.value("theta_deg", 0.0) * M_PI / 180);
    return w_->hybridController()->setPrimitiveSection(partIndex(a["part"].get<std::string>()), a.value("control", -1), s);
  }
  if (step.action == "mirror") {
    std::vector<int> sel;
    for (const auto& p : a["parts"]) sel.push_back(partIndex(p.get<std::string>()));
    w_->hybridController()->selectPrimitives(sel);
    const bool ok = w_->hybridController()->mirrorSelectedPrimitives();
    w_->hybridController()->selectPrimitives({});
    if (ok)
      for (const auto& n : a["names"]) partNames_.push_back(n.get<std::string>());
    return ok;
  }
  if (step.action == "union") return w_->hybridController()->buildBaseMesh();
  if (step.action == "relief") {
    const ScenarioRelief r = scenarioRelief(a);
    w_->hybridController()->setSfsOptions(r.options);
    w_->hybridController()->setReliefHeightScale(r.heightScale);
    return w_->hybridController()->setReliefPhoto(r.photo, QString::fromStdString("'" + a["pattern"].get<std::string>() + "' (rendered by the scenario)")) && w_->hybridController()->computeRelief();
  }
  if (step.action == "paint") {
    // A click on the mesh at the front-view pixel: the vertex under it, as the view's pick finds it.
    w_->hybridController()->setPaintRadius(a["radius"].get<double>());
    w_->hybridController()->setPaintMode(true);
    const sb::TriMesh& m = w_->document()->sourceMesh();
    const int v = frontVertexAtPixel(m, Eigen::Vector2d(a["at"][0].get<double>(), a["at"][1].get<double>()));
    if (v < 0) throw Error(ErrorCode::InvalidArgument, "the click misses the mesh");
    const bool ok = w_->hybridController()->paintDetailAt(m.V.row(v).transpose());
    w_->hybridController()->setPaintMode(false);
    return ok;
  }
  if (step.action == "transfer") return w_->hybridController()->transferDetail(a.value("radius", 0.0));
  return false;
}

bool ScenarioPlayer::runStep(const ScenarioStep& step) {
  const nlohmann::json& a = step.args;
  if (step.action == "model") return runModelStep(a);
  if (scenario_.system == "hybrid") return runHybridStep(step);
  const BoxView view = boxViewFromName(a.value("view", std::string("front")));
  const BoxView before = w_->boxesController()->boxView();
  w_->boxesController()->setBoxView(view);
  bool ok = false;
  if (step.action == "box") {
    w_->boxesController()->setBoxStrokeMode(true);
    for (const auto& s : a["strokes"]) w_->boxesController()->addBoxStroke(polylineOf(s));
    const std::size_t parts = w_->document()->boxes().size();
    ok = w_->boxesController()->finishBox() && w_->document()->boxes().size() == parts + 1;
    w_->boxesController()->setBoxStrokeMode(false);
    if (ok) partNames_.push_back(a["part"].get<std::string>());
  } else if (step.action == "muscle") {
    std::vector<int> sel;
    for (const auto& p : a["parts"]) sel.push_back(partIndex(p.get<std::string>()));
    w_->boxesController()->selectParts(sel);
    ok = w_->boxesController()->retrieveMuscles(false); // the scenario's choice: the best match
  } else if (step.action == "sculpt") {
    w_->boxesController()->selectParts({partIndex(a["part"].get<std::string>())});
    ok = w_->boxesController()->sculptWithStroke(sculptOpFromName(a["op"].get<std::string>()), polylineOf(a["stroke"]));
  } else if (step.action == "pose" || step.action == "align") {
    std::vector<int> sel;
    if (step.action == "align")
      for (const auto& p : a["parts"]) sel.push_back(partIndex(p.get<std::string>()));
    w_->boxesController()->selectParts(sel);
    w_->undoStack()->push(new AddStrokeCommand(w_->document(), strokeOf(polylineOf(a["stroke"]))));
    ok = step.action == "pose" ? w_->boxesController()->poseBoxesAlongLastStroke() : w_->boxesController()->alignSelectedToLastStroke();
  }
  w_->boxesController()->selectParts({});
  w_->boxesController()->setBoxView(before);
  return ok;
}

bool ScenarioPlayer::next() {
  if (!isOpen() || next_ >= stepCount()) return false;
  const ScenarioStep& step = scenario_.steps[static_cast<std::size_t>(next_)];
  const int start = w_->undoStack()->index();
  bool ok = false;
  w_->undoStack()->beginMacro(tr("Scenario step %1 (%2)").arg(next_ + 1).arg(QString::fromStdString(step.action)));
  try {
    ok = runStep(step);
  } catch (const Error& e) {
    w_->log(tr("scenario step %1: %2").arg(next_ + 1).arg(QString::fromUtf8(e.what())));
  }
  w_->undoStack()->endMacro();
  if (!ok) {
    // A failed step leaves nothing behind: its macro (whatever it pushed) is undone.
    if (w_->undoStack()->index() > start) w_->undoStack()->undo();
    w_->log(tr("scenario %1: step %2 (%3) did not run").arg(QString::fromStdString(scenario_.name)).arg(next_ + 1).arg(QString::fromStdString(step.action)));
    return false;
  }
  stepStart_[static_cast<std::size_t>(next_)] = start + 1; // the macro is one command: undoing it goes below start + 1
  ++next_;
  w_->log(tr("scenario %1: step %2 of %3 (%4) done").arg(QString::fromStdString(scenario_.name)).arg(next_).arg(stepCount()).arg(QString::fromStdString(step.action)));
  return true;
}

bool ScenarioPlayer::runToEnd() {
  while (next_ < stepCount())
    if (!next()) return false;
  return isOpen();
}

bool ScenarioPlayer::previous() {
  if (next_ <= 0) return false;
  w_->undoStack()->undo(); // one macro per step; the index watcher steps the player back
  return true;
}

QMenu* ScenarioPlayer::menu() {
  if (menu_) return menu_;
  menu_ = new QMenu(tr("Scenario"), w_);
  for (const auto& f : shippedScenarioFiles()) {
    const QString name = QString::fromStdString(std::filesystem::path(f).stem().string());
    menu_->addAction(tr("Open %1").arg(name), this, [this, name] { open(name); });
  }
  menu_->addAction(tr("Open scenario file..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(w_, tr("Open scenario"), QString::fromStdString(shippedScenarioDir()), tr("Scenarios (*.json)"));
    if (!p.isEmpty()) open(p);
  });
  menu_->addSeparator();
  QAction* step = menu_->addAction(tr("Next step"), this, [this] { next(); });
  step->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
  menu_->addAction(tr("Run to the end"), this, [this] { runToEnd(); });
  menu_->addAction(tr("Previous step"), this, [this] { previous(); });
  return menu_;
}

} // namespace sb::app
