#pragma once
// The Retrieval workspace's controller (thesis 3.3.2): the Retrieval dock
// and menu, and the descriptor precision-recall panel of the Evaluation
// dock. It builds or opens a sketch-retrieval index, ranks its models for
// the sketch in the sketch pane (thumbnails of their best views with
// scores), live while the user draws (off the GUI thread, a newer stroke
// superseding an older query), and loads the chosen template with the camera
// of its best view (undoable), as the template workflow continues from
// there. Like the other controllers it only assembles the pipeline
// (algorithms/retrieval, datasets/model_collection.h, evaluation/report.h).
#include <functional>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

#include "workbench/app/controller_host.h"

class QCheckBox;
class QComboBox;
class QDockWidget;
class QLabel;
class QListWidget;
class QMainWindow;
class QMenu;
class QTabWidget;
class QTableWidget;
class QUndoStack;
class QWidget;

namespace sb {
struct IndexParams;
struct RetrievalHit;
} // namespace sb

namespace sb::app {

class ChartView;
class Document;
class StatusProgress;

class RetrievalController : public QObject {
  Q_OBJECT
public:
  // The window's services (controller_host.h), and how to bring the Retrieval workspace to the front.
  RetrievalController(ControllerHost host, std::function<void()> showRetrieval);
  ~RetrievalController() override; // waits for a live query

  QDockWidget* dock() const { return retrievalDock_; }
  QMenu* menu() const { return menu_; }

  // Build (with progress and Cancel in the status bar), open or save an
  // index; each reports errors and returns false, changing nothing.
  bool buildRetrievalIndex(const QString& dataset, const sb::IndexParams* params = nullptr, int maxClasses = 0);
  bool openRetrievalIndex(const QString& path);
  bool saveRetrievalIndex(const QString& path);
  bool retrieveFromSketch(int topK = 8);
  bool loadRetrievedTemplate(int rank); // 0-based; undoable
  int retrievalResultCount() const;
  QString retrievalResultName(int rank) const;
  // Live retrieval: with the dock's "Live" box checked (the default) each
  // sketch change queues a top-five query on a one-thread pool.
  void setLiveRetrieval(bool on);
  bool liveRetrievalPending() const; // a live query is queued or running
  double lastRetrievalMs() const;    // descriptor + ranking of the last shown result
  void stopLiveRetrieval();
  // The descriptor precision-recall panel (Evaluation tab; report section
  // "retrieval"): the chosen descriptors on the chosen data set (a spec such
  // as cgal, psb or mpeg7:DIR), quick = the first classes only.
  bool runDescriptorComparison(const QString& dataset, const QStringList& descriptors, bool quick);
  ChartView* descriptorChart() const { return prChart_; }
  QTableWidget* descriptorTable() const { return prTable_; }

private:
  struct State;
  void scheduleLiveRetrieval();
  void showRetrievalHits(const std::vector<sb::RetrievalHit>& hits, double ms, const QString& how);
  void refreshDescriptorChoices();

  ControllerHost host_;
  std::function<void()> showRetrieval_;
  Document* doc_ = nullptr;
  std::shared_ptr<State> state_;
  QDockWidget* retrievalDock_ = nullptr;
  QMenu* menu_ = nullptr;
  QListWidget* retrievalList_ = nullptr;
  QLabel* retrievalStatus_ = nullptr;
  QCheckBox* retrievalLive_ = nullptr;
  ChartView* prChart_ = nullptr;
  QTableWidget* prTable_ = nullptr;
  QComboBox* prDataset_ = nullptr;
  QListWidget* prDescriptors_ = nullptr;
};

} // namespace sb::app
