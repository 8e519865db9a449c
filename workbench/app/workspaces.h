#pragma once
// Workspaces (as Blender's): the workbench's four workflows, Template
// (thesis ch. 3), Hybrid (ch. 4), Boxes (ch. 5) and Retrieval (ch. 2), each
// with its own tool dock beside the shared pipeline browser, properties, undo
// history, evaluation and log. A tab bar switches between them. Each
// workspace's default arrangement is computed from the window's size so that
// every dock is on screen at 1366x768 as at 1920x1080 (long docks scroll
// instead of pushing the window past the screen); the arrangement a user makes
// is kept per workspace in QSettings, and View > Reset layout returns to the
// defaults.
#include <QByteArray>
#include <QObject>
#include <QString>
#include <array>
#include <optional>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;
class QTabBar;
class QWidget;

namespace sb::app {

enum class Workspace { Template = 0, Hybrid = 1, Boxes = 2, Retrieval = 3 };
constexpr int kWorkspaceCount = 4;

QString workspaceName(Workspace ws); // "Template", "Hybrid", "Boxes", "Retrieval"
std::optional<Workspace> workspaceFromName(const QString& name); // case-insensitive

// Wraps a dock's contents so that a dock shorter than its contents scrolls
// rather than drawing them over its neighbours (its minimum height is small).
QWidget* scrollable(QWidget* contents);

// A column of full-width buttons for a menu's actions (a tool dock's tools):
// each button is the action itself (checkable modes stay in step with the
// menu), a submenu becomes a drop-down button, a separator a gap.
QWidget* actionButtons(const QMenu* menu);

class Workspaces : public QObject {
  Q_OBJECT
public:
  struct Docks {
    std::array<QDockWidget*, kWorkspaceCount> tools{}; // one tool dock per workspace, by Workspace
    QDockWidget* pipeline = nullptr;
    QDockWidget* properties = nullptr;
    QDockWidget* history = nullptr;
    QDockWidget* evaluation = nullptr;
    QDockWidget* log = nullptr;
  };
  Workspaces(QMainWindow* window, const Docks& docks);

  QTabBar* switcher() const { return bar_; }
  Workspace current() const { return current_; }
  // Keeps the arrangement of the workspace left, then shows the one of WS:
  // the user's own if one was kept, else the default.
  void setCurrent(Workspace ws);
  // The current workspace again: its kept arrangement, else the default (once
  // the window has its size on screen).
  void showCurrent() { show(current_, true); }
  // The default arrangement of the current workspace, sized to the window.
  void applyDefaultLayout();
  // Every workspace back to its default (View > Reset layout); forgets the kept arrangements.
  void resetLayout();

  // Persistence (QSettings): the settings file, or the user's default settings
  // when empty. Off until enabled, so tests and scripted runs never depend on
  // what a user arranged.
  void enablePersistence(const QString& settingsFile = {});
  bool persistent() const { return persistent_; }
  void restore(); // the last workspace and every kept arrangement
  void save();    // the current arrangement and which workspace is current

signals:
  void currentChanged(sb::app::Workspace ws);

private:
  QDockWidget* dock(Workspace ws) const { return docks_.tools[static_cast<std::size_t>(ws)]; }
  void show(Workspace ws, bool useKept);

  QMainWindow* window_;
  Docks docks_;
  QTabBar* bar_;
  Workspace current_ = Workspace::Template;
  std::array<QByteArray, kWorkspaceCount> kept_; // saveState() of each workspace, empty: default
  bool persistent_ = false;
  QString settingsFile_;
};

} // namespace sb::app
