#include "workbench/app/interaction_mode.h"

#include <algorithm>

#include <QAction>
#include <QSignalBlocker>

namespace sb::app {

ModeSwitch::ModeSwitch(std::function<void(InteractionMode::SketchInput)> applySketchInput, QObject* parent)
    : QObject(parent), applySketchInput_(std::move(applySketchInput)) {}

void ModeSwitch::set(InteractionMode* mode) {
  if (mode == current_) return;
  InteractionMode* old = current_;
  current_ = nullptr; // a leave() that switches modes itself finds none on
  if (old) old->leave();
  current_ = mode;
  if (applySketchInput_) applySketchInput_(mode ? mode->sketchInput() : InteractionMode::SketchInput::Any);
  syncActions();
  if (mode) mode->enter();
  emit changed(mode);
}

void ModeSwitch::release(InteractionMode* mode) {
  if (mode && current_ == mode) set(nullptr);
}

void ModeSwitch::bind(QAction* action, InteractionMode* mode) {
  action->setCheckable(true);
  bound_.emplace_back(action, mode);
  connect(action, &QAction::toggled, this, [this, mode](bool on) {
    if (on) set(mode);
    else release(mode);
  });
  connect(action, &QObject::destroyed, this, [this, action] {
    bound_.erase(std::remove_if(bound_.begin(), bound_.end(), [action](const auto& b) { return b.first == action; }), bound_.end());
  });
}

void ModeSwitch::syncActions() {
  for (const auto& [action, mode] : bound_) {
    const QSignalBlocker block(action);
    action->setChecked(mode == current_);
  }
}

bool ModeSwitch::stroke(const sb::Stroke& s) { return current_ && current_->stroke(s); }

void ModeSwitch::sketchClick(const Eigen::Vector2d& canvasPx) {
  if (current_) current_->sketchClick(canvasPx);
}

bool ModeSwitch::viewMouse(const QMouseEvent& e, const Eigen::Vector2d& viewPx) {
  if (current_ && current_->viewMouse(e, viewPx)) return true;
  return fallback_ && fallback_->viewMouse(e, viewPx);
}

void ModeSwitch::surfaceClick(const Eigen::Vector3d& world) {
  if (current_) current_->surfaceClick(world);
}

bool ModeSwitch::key(const QKeyEvent& e) { return current_ && current_->key(e); }

} // namespace sb::app
