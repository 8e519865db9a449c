#pragma once
// Entry point of the Qt workbench, called by `sketchbench gui`.
#include <string>

namespace sb::app {

struct GuiOptions {
  std::string project;    // "" = the embedded default project
  std::string screenshot; // save a PNG of the whole window after loading, then quit
  std::string workspace;  // Template, Hybrid, Boxes or Retrieval (default: the last one used)
  int quitAfterMs = -1;   // quit after this many ms (with --screenshot: when to take it)
  bool noRecover = false; // ignore an autosave left by a crash
  bool recover = false;   // open that autosave without asking (scripts, tests)
};

// Sets the OpenGL surface format, creates the QApplication and runs the
// event loop; returns the process exit code.
int runGui(const GuiOptions& options, int argc, char** argv);

// Must precede QApplication (PLATFORM.md: 3.2 core, depth 24, no multisampling).
void setDefaultSurfaceFormat();

} // namespace sb::app
