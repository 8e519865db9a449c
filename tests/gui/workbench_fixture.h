#pragma once
// What every workbench GUI test starts from: a fresh scripted window (no
// dialogs), shown, on the embedded default project, and a test main() that
// sets the OpenGL surface format before the application exists.
#include <QApplication>
#include <QFile>
#include <QtTest>

#include "datasets/dataset_paths.h"
#include "workbench/app/gui_main.h"
#include "workbench/app/main_window.h"

namespace sb::test {

inline bool cgalMeshesPresent() { return QFile::exists(QString::fromStdString(sb::cgalDataDir() + "/man.off")); }

inline sb::app::MainWindow* showScriptedWorkbench() {
  auto* w = new sb::app::MainWindow;
  w->setInteractive(false);
  w->show();
  return w;
}

} // namespace sb::test

// In a test's init(): skips without the CGAL demo meshes; else `w` is a fresh
// scripted window, exposed, on the default project. QSKIP and QVERIFY return
// from init(), so this is a macro.
#define SB_INIT_DEFAULT_WORKBENCH(w)                                                   \
  do {                                                                                \
    if (!sb::test::cgalMeshesPresent()) QSKIP("CGAL demo meshes absent: run ./run setup"); \
    (w) = sb::test::showScriptedWorkbench();                                          \
    QVERIFY(QTest::qWaitForWindowExposed(w));                                         \
    QVERIFY((w)->openProject(QString::fromStdString(sb::defaultProjectPath())));      \
  } while (0)

#define SB_GUI_TEST_MAIN(TestClass)            \
  int main(int argc, char** argv) {           \
    setDefaultSurfaceFormat();                \
    QApplication app(argc, argv);             \
    TestClass t;                              \
    return QTest::qExec(&t, argc, argv);      \
  }
