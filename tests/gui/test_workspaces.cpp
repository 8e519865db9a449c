// The workbench's workspaces at screen level, as a person sees them: ctest
// runs this under its own Xvfb at 1366x768 and at 1920x1080. A fresh window
// per test. For each workspace: the window and every visible dock lie inside
// the screen, no two docks overlap, no dock is smaller than its contents
// (they would be drawn over a neighbour), the views keep a usable size, and a
// grab of the whole screen is saved (build/gui-screen-WORKSPACE-WxH.png) to be
// looked at.
#include <QApplication>
#include <QDockWidget>
#include <QScreen>
#include <QSettings>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "datasets/dataset_paths.h"
#include "tests/gui/gui_test_util.h"
#include "workbench/app/gui_main.h"
#include "workbench/app/boxes_controller.h"
#include "workbench/app/main_window.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/app/workspaces.h"
#include "tests/gui/workbench_fixture.h"

using namespace sb::app;

using sb::test::grayVariance;

namespace {

constexpr Workspace kAll[] = {Workspace::Template, Workspace::Hybrid, Workspace::Boxes, Workspace::Retrieval};

// Docks a person sees: shown, and not a tab hidden behind another.
QList<QDockWidget*> seenDocks(const MainWindow& w) {
  QList<QDockWidget*> out;
  for (QDockWidget* d : w.findChildren<QDockWidget*>())
    if (d->isVisible() && !d->visibleRegion().isEmpty()) out << d;
  return out;
}

QRect globalRect(const QWidget* w) { return QRect(w->mapToGlobal(QPoint(0, 0)), w->size()); }


void settle(int ms = 150) {
  QApplication::processEvents();
  QTest::qWait(ms);
}

} // namespace

class WorkspaceTest : public QObject {
  Q_OBJECT
  MainWindow* w = nullptr;
  QTemporaryDir settingsDir;

  QString settingsFile() const { return settingsDir.filePath("layout.ini"); }

private slots:
  void init() {
    SB_INIT_DEFAULT_WORKBENCH(w);
    settle();
  }

  void cleanup() {
    delete w;
    w = nullptr;
  }

  void everyDockOfEveryWorkspaceIsOnScreen() {
    const QRect screen = w->screen()->availableGeometry();
    const QString size = QString("%1x%2").arg(w->screen()->geometry().width()).arg(w->screen()->geometry().height());
    QVERIFY2(screen.contains(w->frameGeometry()),
             qPrintable(QString("window %1,%2 %3x%4 on a %5 screen").arg(w->frameGeometry().x()).arg(w->frameGeometry().y())
                            .arg(w->frameGeometry().width()).arg(w->frameGeometry().height()).arg(size)));
    for (Workspace ws : kAll) {
      w->setWorkspace(ws);
      settle();
      const QString name = workspaceName(ws);
      QCOMPARE(w->workspace(), ws);
      auto* bar = w->findChild<QTabBar*>("workspaceSwitcher");
      QVERIFY(bar);
      QCOMPARE(bar->tabText(bar->currentIndex()), name);

      // The workspace's evaluation panel is in front.
      auto* tabs = w->findChild<QTabWidget*>("evaluationTabs");
      QVERIFY(tabs);
      const char* front = ws == Workspace::Hybrid ? "SFS parameter sweeps" : ws == Workspace::Retrieval ? "Descriptor precision-recall" : "Mesh quality";
      QCOMPARE(tabs->tabText(tabs->currentIndex()), QString(front));

      const QList<QDockWidget*> docks = seenDocks(*w);
      QStringList names;
      for (QDockWidget* d : docks) names << d->objectName();
      // The workspace's own tool dock is in sight, the other workspaces' are not.
      for (Workspace other : kAll) {
        const QString dock = workspaceName(other).toLower() + "Dock";
        QCOMPARE(names.contains(dock), other == ws);
      }
      for (const char* shared : {"pipelineDock", "evaluationDock", "logDock"})
        if (ws == Workspace::Template) QVERIFY2(names.contains(shared), qPrintable(name + ": " + shared));
      QVERIFY2(names.contains("evaluationDock") && names.contains("logDock"), qPrintable(name + ": " + names.join(", ")));

      for (QDockWidget* d : docks) {
        const QRect r = globalRect(d);
        QVERIFY2(screen.contains(r), qPrintable(QString("%1: %2 at %3,%4 %5x%6 leaves the %7 screen").arg(name, d->objectName())
                                                    .arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height()).arg(size)));
        // A dock smaller than its contents' minimum draws them over its neighbours.
        const QSize need = d->widget()->minimumSizeHint();
        const QSize got = d->widget()->size();
        QVERIFY2(got.width() >= need.width() && got.height() >= need.height(),
                 qPrintable(QString("%1: %2 is %3x%4, its contents need %5x%6").arg(name, d->objectName()).arg(got.width())
                                .arg(got.height()).arg(need.width()).arg(need.height())));
      }
      for (int i = 0; i < docks.size(); ++i)
        for (int j = i + 1; j < docks.size(); ++j) {
          const QRect a = globalRect(docks[i]), b = globalRect(docks[j]);
          const QRect both = a.intersected(b);
          QVERIFY2(both.width() <= 1 || both.height() <= 1,
                   qPrintable(QString("%1: %2 and %3 overlap by %4x%5").arg(name, docks[i]->objectName(), docks[j]->objectName())
                                  .arg(both.width()).arg(both.height())));
        }
      // The modelling views keep room to work in.
      for (const char* view : {"sketchPane", "modelView"}) {
        auto* v = w->findChild<QWidget*>(view);
        QVERIFY(v);
        QVERIFY(screen.contains(globalRect(v)));
        QVERIFY2(v->width() >= 300 && v->height() >= 300,
                 qPrintable(QString("%1: %2 is %3x%4").arg(name, view).arg(v->width()).arg(v->height())));
      }

      const QImage shot = w->screen()->grabWindow(0).toImage();
      QCOMPARE(shot.size(), w->screen()->geometry().size());
      QVERIFY(grayVariance(shot.scaled(shot.width() / 4, shot.height() / 4)) > 100);
      QVERIFY(shot.save(QString(SB_BINARY_DIR) + "/gui-screen-" + name.toLower() + "-" + size + ".png"));
    }
  }

  void theSwitcherChangesWorkspaceAndEndsTheModeLeft() {
    w->setWorkspace(Workspace::Boxes);
    settle();
    w->boxesController()->setBoxMode(true);
    auto* bar = w->findChild<QTabBar*>("workspaceSwitcher");
    QVERIFY(bar);
    // A click on the Template tab, as a person switches.
    QTest::mouseClick(bar, Qt::LeftButton, Qt::NoModifier, bar->tabRect(int(Workspace::Template)).center());
    settle();
    QCOMPARE(w->workspace(), Workspace::Template);
    auto* boxMode = [&]() -> QAction* {
      for (QAction* a : w->findChildren<QAction*>())
        if (a->text() == "Draw box by corners") return a;
      return nullptr;
    }();
    QVERIFY(boxMode);
    QVERIFY(!boxMode->isChecked());
    // Ctrl+4 is the Retrieval workspace.
    w->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w));
    QTest::keyClick(w, Qt::Key_4, Qt::ControlModifier);
    settle();
    QCOMPARE(w->workspace(), Workspace::Retrieval);
  }

  void eachWorkspaceKeepsItsLayoutAcrossSessionsUntilReset() {
    QSettings(settingsFile(), QSettings::IniFormat).clear();
    w->enableLayoutPersistence(settingsFile());
    w->setWorkspace(Workspace::Template);
    settle();
    auto* log = w->findChild<QDockWidget*>("logDock");
    QVERIFY(log && log->isVisible());
    log->close(); // the user closes the log in the Template workspace
    settle();
    w->setWorkspace(Workspace::Hybrid);
    settle();
    QVERIFY(log->isVisible()); // other workspaces keep their own arrangement
    w->setWorkspace(Workspace::Template);
    settle();
    QVERIFY(!log->isVisible());
    QVERIFY(w->close()); // saves the layout

    delete w;
    w = new MainWindow;
    w->setInteractive(false);
    w->enableLayoutPersistence(settingsFile());
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    settle();
    QCOMPARE(w->workspace(), Workspace::Template); // the last workspace used
    log = w->findChild<QDockWidget*>("logDock");
    QVERIFY(!log->isVisible());
    w->workspaces()->resetLayout(); // View > Reset layout
    settle();
    QVERIFY(log->isVisible());
    w->setWorkspace(Workspace::Boxes);
    settle();
    QVERIFY(log->isVisible());
  }
};

SB_GUI_TEST_MAIN(WorkspaceTest)

#include "test_workspaces.moc"
