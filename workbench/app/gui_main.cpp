#include "workbench/app/gui_main.h"

#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include "datasets/dataset_paths.h"
#include "workbench/app/document.h"
#include "workbench/app/main_window.h"
#include "workbench/app/workspaces.h"

namespace sb::app {

namespace {

// Sends VTK's warnings and errors to the workbench log instead of a console window.
class LogOutputWindow : public vtkOutputWindow {
public:
  static LogOutputWindow* New();
  vtkTypeMacro(LogOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override {
    if (window && text) window->log(QString::fromUtf8(text).trimmed(), true);
    else if (text) std::fputs(text, stderr);
  }
  MainWindow* window = nullptr;
};
vtkStandardNewMacro(LogOutputWindow);

} // namespace

void setDefaultSurfaceFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setDepthBufferSize(24);
  fmt.setAlphaBufferSize(8);
  fmt.setStencilBufferSize(0);
  fmt.setSamples(0);
  QSurfaceFormat::setDefaultFormat(fmt);
}

int runGui(const GuiOptions& options, int argc, char** argv) {
  std::optional<Workspace> workspace;
  if (!options.workspace.empty() && !(workspace = workspaceFromName(QString::fromStdString(options.workspace)))) {
    std::fprintf(stderr, "sketchbench: error: unknown workspace '%s' (Template, Hybrid, Boxes or Retrieval)\n",
                 options.workspace.c_str());
    return 2;
  }
  setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("SketchBench");
  QApplication::setOrganizationName("SketchBench");

  MainWindow window;
  const bool scripted = !options.screenshot.empty() || options.quitAfterMs >= 0;
  window.setInteractive(!scripted);
  // A user's own arrangement of the docks is kept between sessions; scripted
  // runs (screenshots, --quit-after) always show the default layout.
  if (!scripted) window.enableLayoutPersistence();
  if (workspace) window.setWorkspace(*workspace);
  vtkNew<LogOutputWindow> out;
  out->window = &window;
  vtkOutputWindow::SetInstance(out);

  // An autosave left behind means the last session did not close cleanly.
  const QString autosave = window.autosavePath();
  const QString toOpen = QString::fromStdString(options.project.empty() ? sb::defaultProjectPath() : options.project);
  bool recover = false;
  if (QFileInfo::exists(autosave) && !options.noRecover) {
    if (options.recover) {
      recover = true;
    } else if (scripted) {
      window.log(QObject::tr("an autosave from an earlier session exists at %1 (not recovered in a scripted run; --recover opens it)").arg(autosave));
    } else {
      recover = QMessageBox::question(nullptr, QObject::tr("SketchBench"),
                                      QObject::tr("SketchBench did not close cleanly last time. Recover the autosaved project?"),
                                      QMessageBox::Yes | QMessageBox::No) == QMessageBox::Yes;
    }
  } else if (options.recover) {
    window.log(QObject::tr("--recover: there is no autosave at %1").arg(autosave));
  }
  window.show();
  // A recovery that fails (an unreadable autosave) falls back to the project asked for.
  const bool recovered = recover && window.recoverAutosave();
  if (recovered) {
    const QString origin = window.document()->projectPath();
    std::printf("sketchbench: recovered the autosave %s (of %s); save it to keep it\n", qPrintable(autosave),
                origin.isEmpty() ? "an untitled project" : qPrintable(origin));
    std::fflush(stdout);
  }
  int exitCode = 0;
  if (!recovered && !window.openProject(toOpen) && !options.project.empty()) {
    std::fprintf(stderr, "sketchbench: error: cannot open project %s (see the log panel)\n", options.project.c_str());
    // A scripted run (a screenshot, a timed quit) says so in its exit status: 3 file not found, 4 malformed.
    if (!options.screenshot.empty() || options.quitAfterMs >= 0) exitCode = QFileInfo::exists(toOpen) ? 4 : 3;
  }
  if (!options.screenshot.empty()) {
    const int delay = options.quitAfterMs >= 0 ? options.quitAfterMs : 1500;
    QTimer::singleShot(delay, &window, [&] {
      QApplication::processEvents();
      const QImage shot = window.grab().toImage();
      if (shot.isNull() || !shot.save(QString::fromStdString(options.screenshot))) {
        std::fprintf(stderr, "sketchbench: error: cannot write screenshot %s\n", options.screenshot.c_str());
        exitCode = 1;
      }
      window.close();
    });
  } else if (options.quitAfterMs >= 0) {
    QTimer::singleShot(options.quitAfterMs, &window, [&] { window.close(); });
  }
  const int rc = app.exec();
  vtkOutputWindow::SetInstance(nullptr);
  return exitCode ? exitCode : rc;
}

} // namespace sb::app
