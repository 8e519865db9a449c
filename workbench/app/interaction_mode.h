#pragma once
// Interaction modes: the tools a user picks before drawing or clicking (draw a
// guided contour, click a box's corners, draw primitives, sculpt, paint
// detail, ...). One mode at a time is on, as in Blender's and ParaView's tool
// modes; while it is on the window gives it the sketch pane's strokes and
// clicks and the 3D view's mouse, and with no mode on a stroke is a sketch
// stroke. Each workflow's controller implements its modes; MainWindow holds
// the ModeSwitch and only routes input to it.
#include <functional>
#include <utility>
#include <vector>

#include <QObject>
#include <QString>
#include <Eigen/Core>

class QAction;
class QKeyEvent;
class QMouseEvent;

namespace sb {
struct Stroke;
}

namespace sb::app {

class InteractionMode {
public:
  virtual ~InteractionMode() = default;
  virtual QString name() const = 0;

  // What the sketch pane takes while the mode is on: strokes (its Draw tool),
  // clicks (its Pick tool), or whatever tool the user chose (a mode that
  // works in the 3D view).
  enum class SketchInput { Strokes, Clicks, Any };
  virtual SketchInput sketchInput() const { return SketchInput::Any; }

  virtual void enter() {}
  virtual void leave() {}

  // A finished stroke in the sketch pane (its Draw tool); false: the stroke
  // goes into the sketch, as with no mode on.
  virtual bool stroke(const sb::Stroke&) { return false; }
  // A click in the sketch pane (its Pick tool), in canvas pixels.
  virtual void sketchClick(const Eigen::Vector2d&) {}
  // A mouse press, move or release in the 3D view at viewPx (device pixels,
  // y down as sb::Camera); true: consumed (the camera does not move).
  virtual bool viewMouse(const QMouseEvent&, const Eigen::Vector2d&) { return false; }
  // A click on the shown surface in the 3D view (world coordinates).
  virtual void surfaceClick(const Eigen::Vector3d&) {}
  // A key pressed in the sketch pane or the 3D view; true: consumed.
  virtual bool key(const QKeyEvent&) { return false; }
};

// The mode that is on, and the switching between modes: turning one on turns
// the previous one off (its leave() runs first), so every mode is exclusive.
class ModeSwitch : public QObject {
  Q_OBJECT
public:
  // Sets the sketch pane's tool for a mode's SketchInput.
  explicit ModeSwitch(std::function<void(InteractionMode::SketchInput)> applySketchInput, QObject* parent = nullptr);

  InteractionMode* current() const { return current_; }
  bool isOn(const InteractionMode* mode) const { return mode && current_ == mode; }
  // nullptr: no mode (strokes are sketch strokes). Setting the current mode again does nothing.
  void set(InteractionMode* mode);
  void clear() { set(nullptr); }
  // Turns `mode` off if it is the one on.
  void release(InteractionMode* mode);
  // A checkable action that shows and switches `mode`: checking it turns the
  // mode on, unchecking it turns the mode off, and the action follows the
  // mode when another one takes over.
  void bind(QAction* action, InteractionMode* mode);

  // Input from the window, routed to the mode that is on; false: no mode took it.
  bool stroke(const sb::Stroke& s);
  void sketchClick(const Eigen::Vector2d& canvasPx);
  // The fallback gets the 3D view's mouse when no mode is on or the mode did
  // not consume it (the template workflow's Ctrl+drag of LME handles).
  void setViewFallback(InteractionMode* fallback) { fallback_ = fallback; }
  bool viewMouse(const QMouseEvent& e, const Eigen::Vector2d& viewPx);
  void surfaceClick(const Eigen::Vector3d& world);
  bool key(const QKeyEvent& e);

signals:
  void changed(sb::app::InteractionMode* now);

private:
  std::function<void(InteractionMode::SketchInput)> applySketchInput_;
  InteractionMode* current_ = nullptr;
  InteractionMode* fallback_ = nullptr;
  std::vector<std::pair<QAction*, InteractionMode*>> bound_;
  void syncActions();
};

} // namespace sb::app
