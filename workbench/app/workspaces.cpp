#include "workbench/app/workspaces.h"

#include <QDockWidget>
#include <QAction>
#include <QFrame>
#include <QMenu>
#include <QToolButton>
#include <QVBoxLayout>
#include <QMainWindow>
#include <QScrollArea>
#include <QSettings>
#include <QTabBar>

#include <algorithm>
#include <memory>

namespace sb::app {

namespace {
constexpr int kStateVersion = 1; // bump when the set of docks changes: older kept arrangements are then dropped
constexpr Workspace kAll[] = {Workspace::Template, Workspace::Hybrid, Workspace::Boxes, Workspace::Retrieval};

std::unique_ptr<QSettings> openSettings(const QString& file) {
  if (file.isEmpty()) return std::make_unique<QSettings>("SketchBench", "workbench");
  return std::make_unique<QSettings>(file, QSettings::IniFormat);
}

int clampInt(double v, int lo, int hi) { return std::clamp(static_cast<int>(v), lo, std::max(lo, hi)); }
} // namespace

QString workspaceName(Workspace ws) {
  switch (ws) {
  case Workspace::Template: return QStringLiteral("Template");
  case Workspace::Hybrid: return QStringLiteral("Hybrid");
  case Workspace::Boxes: return QStringLiteral("Boxes");
  case Workspace::Retrieval: return QStringLiteral("Retrieval");
  }
  return {};
}

std::optional<Workspace> workspaceFromName(const QString& name) {
  for (Workspace ws : kAll)
    if (workspaceName(ws).compare(name.trimmed(), Qt::CaseInsensitive) == 0) return ws;
  return std::nullopt;
}

QWidget* scrollable(QWidget* contents) {
  auto* area = new QScrollArea;
  area->setWidget(contents);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  area->setObjectName(contents->objectName().isEmpty() ? QStringLiteral("scrollArea") : contents->objectName() + "Scroll");
  return area;
}

QWidget* actionButtons(const QMenu* menu) {
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->setSpacing(2);
  for (QAction* a : menu->actions()) {
    if (a->isSeparator()) {
      layout->addSpacing(6);
      continue;
    }
    auto* b = new QToolButton;
    b->setDefaultAction(a);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    if (a->menu()) b->setPopupMode(QToolButton::InstantPopup);
    layout->addWidget(b);
  }
  layout->addStretch(1);
  return panel;
}

Workspaces::Workspaces(QMainWindow* window, const Docks& docks) : QObject(window), window_(window), docks_(docks) {
  bar_ = new QTabBar;
  bar_->setObjectName("workspaceSwitcher");
  bar_->setDrawBase(false);
  bar_->setExpanding(false);
  for (Workspace ws : kAll) {
    const int i = bar_->addTab(workspaceName(ws));
    bar_->setTabToolTip(i, tr("%1 workspace (Ctrl+%2)").arg(workspaceName(ws)).arg(i + 1));
  }
  connect(bar_, &QTabBar::currentChanged, this, [this](int i) {
    if (i >= 0 && i < kWorkspaceCount && static_cast<Workspace>(i) != current_) setCurrent(static_cast<Workspace>(i));
  });
}

void Workspaces::setCurrent(Workspace ws) {
  if (ws == current_) return;
  kept_[static_cast<std::size_t>(current_)] = window_->saveState(kStateVersion);
  current_ = ws;
  show(ws, true);
  emit currentChanged(ws);
}

void Workspaces::show(Workspace ws, bool useKept) {
  {
    const QSignalBlocker block(bar_);
    bar_->setCurrentIndex(static_cast<int>(ws));
  }
  const QByteArray& kept = kept_[static_cast<std::size_t>(ws)];
  if (useKept && !kept.isEmpty() && window_->restoreState(kept, kStateVersion)) return;
  applyDefaultLayout();
}

void Workspaces::applyDefaultLayout() {
  const Workspace ws = current_;
  std::vector<QDockWidget*> all(docks_.tools.begin(), docks_.tools.end());
  for (QDockWidget* d : {docks_.pipeline, docks_.properties, docks_.history, docks_.evaluation, docks_.log}) all.push_back(d);
  for (QDockWidget* d : all) {
    window_->removeDockWidget(d); // hides it
    d->setFloating(false);
  }

  // Left column: the workspace's tools over the pipeline browser and the
  // property panel. In the Template workspace the browser and the properties
  // both stay in sight (one selects a stage, the other edits it); elsewhere
  // they share tabs below the tools, which need the height.
  QDockWidget* tools = dock(ws);
  window_->addDockWidget(Qt::LeftDockWidgetArea, tools, Qt::Vertical);
  window_->addDockWidget(Qt::LeftDockWidgetArea, docks_.pipeline, Qt::Vertical);
  const bool template_ = ws == Workspace::Template;
  if (template_) {
    window_->addDockWidget(Qt::LeftDockWidgetArea, docks_.properties, Qt::Vertical);
    window_->tabifyDockWidget(docks_.properties, docks_.history);
  } else {
    window_->tabifyDockWidget(docks_.pipeline, docks_.properties);
    window_->tabifyDockWidget(docks_.properties, docks_.history);
  }
  // Bottom row: evaluation panels beside the log.
  window_->addDockWidget(Qt::BottomDockWidgetArea, docks_.evaluation);
  window_->splitDockWidget(docks_.evaluation, docks_.log, Qt::Horizontal);
  for (QDockWidget* d : {tools, docks_.pipeline, docks_.properties, docks_.history, docks_.evaluation, docks_.log}) d->show();
  (template_ ? docks_.properties : docks_.pipeline)->raise();

  // Sizes from the window's: the views in the middle keep most of the screen.
  const int w = window_->width(), h = window_->height();
  const int leftW = clampInt(0.24 * w, 260, 440);
  const int bottomH = clampInt(0.25 * h, 170, 300);
  const int leftH = std::max(200, h - 80); // the full height, less menu, tool and status bars
  window_->resizeDocks({tools}, {leftW}, Qt::Horizontal);
  window_->resizeDocks({docks_.evaluation}, {bottomH}, Qt::Vertical);
  const int bottomW = std::max(500, w - leftW);
  window_->resizeDocks({docks_.evaluation, docks_.log}, {clampInt(0.64 * bottomW, 300, w), clampInt(0.36 * bottomW, 200, w)},
                       Qt::Horizontal);
  if (template_)
    window_->resizeDocks({tools, docks_.pipeline, docks_.properties},
                         {clampInt(0.42 * leftH, 80, leftH), clampInt(0.20 * leftH, 60, leftH), clampInt(0.38 * leftH, 80, leftH)},
                         Qt::Vertical);
  else
    window_->resizeDocks({tools, docks_.pipeline}, {clampInt(0.70 * leftH, 80, leftH), clampInt(0.30 * leftH, 60, leftH)},
                         Qt::Vertical);
}

void Workspaces::resetLayout() {
  for (auto& k : kept_) k.clear();
  applyDefaultLayout();
  if (persistent_) save();
}

void Workspaces::enablePersistence(const QString& settingsFile) {
  persistent_ = true;
  settingsFile_ = settingsFile;
}

void Workspaces::restore() {
  if (!persistent_) return;
  auto s = openSettings(settingsFile_);
  for (Workspace ws : kAll) kept_[static_cast<std::size_t>(ws)] = s->value("workspaces/" + workspaceName(ws) + "/state").toByteArray();
  const auto ws = workspaceFromName(s->value("workspaces/current").toString());
  current_ = ws.value_or(Workspace::Template);
  show(current_, true);
}

void Workspaces::save() {
  if (!persistent_) return;
  kept_[static_cast<std::size_t>(current_)] = window_->saveState(kStateVersion);
  auto s = openSettings(settingsFile_);
  s->setValue("workspaces/current", workspaceName(current_));
  for (Workspace ws : kAll) {
    const QString key = "workspaces/" + workspaceName(ws) + "/state";
    if (kept_[static_cast<std::size_t>(ws)].isEmpty()) s->remove(key);
    else s->setValue(key, kept_[static_cast<std::size_t>(ws)]);
  }
  s->sync();
}

} // namespace sb::app
