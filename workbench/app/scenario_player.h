#pragma once
// The workbench's scenario player (File > Scenario): opens a shipped scenario
// (evaluation/scenario.h) and replays it step by step through the very
// commands a person uses (Boxes > Draw box as strokes, Retrieve muscle, the
// sculpt tools, Pose / Align along a stroke; for a template scenario the
// template opened in its view, the strokes in the sketch pane and Template >
// Model from sketch; for a hybrid scenario the primitive tools and their
// strokes, the section editor, Mirror, Build base mesh, the relief's photo,
// a painting click and Transfer detail), each step undoable like any
// edit, so a newcomer can watch how a character is built and take over at
// any step. Undoing past a step's start (Edit > Undo) steps the player back.
#include <vector>

#include <QObject>
#include <QString>

#include "evaluation/scenario.h"

class QMenu;

namespace sb::app {

class MainWindow;

class ScenarioPlayer : public QObject {
  Q_OBJECT
public:
  explicit ScenarioPlayer(MainWindow* window);
  // A shipped scenario's name or a scenario file; false (logged) when it cannot be read.
  bool open(const QString& nameOrPath);
  // Runs the next step; false at the end, or (logged, the document as the step's commands left it) when it fails.
  bool next();
  // Runs the remaining steps; false when one fails.
  bool runToEnd();
  // Undoes the last step run (all of its commands).
  bool previous();
  bool isOpen() const { return !scenario_.steps.empty(); }
  int nextStep() const { return next_; }
  int stepCount() const { return static_cast<int>(scenario_.steps.size()); }
  const Scenario& scenario() const { return scenario_; }
  // File > Scenario: open a shipped one or a file, next step, run to the end, previous step.
  QMenu* menu();

private:
  bool runStep(const ScenarioStep& step);
  bool runModelStep(const nlohmann::json& args);
  bool runHybridStep(const ScenarioStep& step);
  int partIndex(const std::string& name) const;
  MainWindow* w_;
  Scenario scenario_;
  int next_ = 0;
  std::vector<int> stepStart_;       // the undo stack's index before each step run
  std::vector<std::string> partNames_; // the parts (boxes, or primitives) the scenario's steps drew, in order
  QMenu* menu_ = nullptr;
};

} // namespace sb::app
