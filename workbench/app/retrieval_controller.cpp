#include "workbench/app/retrieval_controller.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QHeaderView>
#include <QTabWidget>
#include <QTableWidget>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QImage>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QMenu>
#include <QUndoStack>
#include <QPixmap>
#include <QPushButton>
#include <QThreadPool>
#include <QVBoxLayout>

#include <atomic>
#include <map>
#include <set>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/retrieval/sketch_index.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "evaluation/report.h"
#include "workbench/app/chart_view.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/status_progress.h"
#include "workbench/filters/mesh_io.h"

namespace sb::app {

struct RetrievalController::State {
  std::shared_ptr<const sb::SketchIndex> index; // shared with a running live query
  std::vector<sb::RetrievalHit> hits;
  QString source; // index file or data set spec
  double lastMs = 0;
  // Best-view thumbnails by (model, view), for the current index.
  std::map<std::pair<int, int>, cv::Mat> thumbs;
  // Live queries run one at a time on their own pool; each carries the
  // generation it was asked for, and only the newest one's result is shown.
  QThreadPool pool;
  std::atomic<unsigned> generation{0};
  std::atomic<int> pending{0};
  void reset(std::shared_ptr<const sb::SketchIndex> idx, const QString& from) {
    ++generation; // queries of the old index are stale
    index = std::move(idx);
    source = from;
    hits.clear();
    thumbs.clear();
  }
};

namespace {
QPixmap drawingPixmap(const cv::Mat& gray) {
  if (gray.empty()) return {};
  QImage img(gray.data, gray.cols, gray.rows, static_cast<int>(gray.step), QImage::Format_Grayscale8);
  return QPixmap::fromImage(img.copy());
}

// The best view's line drawing of a hit (CPU rasterised: safe off the GUI
// thread); empty when the model's file is gone since the build.
cv::Mat hitThumbnail(const sb::SketchIndex& idx, const sb::RetrievalHit& h) {
  try {
    const sb::TriMesh mesh = sb::readMesh(idx.models[static_cast<std::size_t>(h.model)].source.file);
    sb::LineDrawingParams lines = idx.params.lines;
    lines.suggestive = false; // thumbnails: silhouette and occluding contours are enough
    return sb::renderLineDrawing(mesh, sb::viewCamera(idx, h.model, h.view), nullptr, lines);
  } catch (const sb::Error&) {
    return {};
  }
}

// Descriptor + ranking of a sketch: the GALIF words and the drawing's region layout (sketch_index.h).
std::vector<sb::RetrievalHit> rankSketch(const sb::SketchIndex& idx, const sb::Sketch& sketch, int topK) {
  const cv::Mat drawing = sb::sketchDrawing(sketch, idx.params);
  return sb::retrieve(idx, sb::describeDrawing(idx, drawing), topK, sb::queryShape(idx, drawing));
}
} // namespace

RetrievalController::RetrievalController(ControllerHost host, std::function<void()> showRetrieval)
    : QObject(host.window), host_(std::move(host)), showRetrieval_(std::move(showRetrieval)) {
  state_ = std::make_shared<State>();
  doc_ = host_.doc;
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  retrievalStatus_ = new QLabel(tr("no index: Retrieval > Build index of the CGAL set, or open one"));
  retrievalStatus_->setWordWrap(true);
  retrievalStatus_->setObjectName("retrievalStatus");
  layout->addWidget(retrievalStatus_);
  auto* buttons = new QHBoxLayout;
  auto* retrieveButton = new QPushButton(tr("Retrieve from sketch"));
  retrieveButton->setObjectName("retrieveButton");
  buttons->addWidget(retrieveButton);
  retrievalLive_ = new QCheckBox(tr("Live"));
  retrievalLive_->setObjectName("retrievalLive");
  retrievalLive_->setChecked(true);
  retrievalLive_->setToolTip(tr("Retrieve the top five after each stroke, without blocking the pen"));
  buttons->addWidget(retrievalLive_);
  state_->pool.setMaxThreadCount(1);
  layout->addLayout(buttons);
  retrievalList_ = new QListWidget;
  retrievalList_->setObjectName("retrievalList");
  retrievalList_->setViewMode(QListView::IconMode);
  retrievalList_->setIconSize(QSize(96, 96));
  retrievalList_->setResizeMode(QListView::Adjust);
  retrievalList_->setToolTip(tr("Models ranked by their best view; double-click to load the template with that view's camera"));
  layout->addWidget(retrievalList_);
  retrievalDock_ = new QDockWidget(tr("Retrieval"), host_.window);
  retrievalDock_->setObjectName("retrievalDock");
  retrievalDock_->setWidget(panel);
  connect(retrieveButton, &QPushButton::clicked, this, [this] { retrieveFromSketch(); });
  connect(doc_, &Document::sketchChanged, this, [this] { scheduleLiveRetrieval(); });
  connect(retrievalList_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) { loadRetrievedTemplate(retrievalList_->row(item)); });

  QMenu* menu = menu_ = new QMenu(tr("&Retrieval"), host_.window);
  menu->addAction(tr("Build index of the CGAL set"), this, [this] { buildRetrievalIndex("cgal"); });
  menu->addAction(tr("Build index of a PSB folder..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(host_.window, tr("PSB-style folder (Class/m<id>.obj and a .cla file)"));
    if (!dir.isEmpty()) buildRetrievalIndex("psb:" + dir);
  });
  menu->addAction(tr("Open index..."), this, [this] {
    const QString p = QFileDialog::getOpenFileName(host_.window, tr("Open index"), {}, tr("SketchBench indexes (*.sbidx);;All files (*)"));
    if (!p.isEmpty()) openRetrievalIndex(p);
  });
  menu->addAction(tr("Save index..."), this, [this] {
    const QString p = QFileDialog::getSaveFileName(host_.window, tr("Save index"), {}, tr("SketchBench indexes (*.sbidx)"));
    if (!p.isEmpty()) saveRetrievalIndex(p);
  });
  menu->addAction(tr("Retrieve from sketch"), this, [this] { retrieveFromSketch(); });
  retrievalDock_->toggleViewAction()->setText(tr("Retrieval panel"));
  menu->addAction(retrievalDock_->toggleViewAction());

  // The descriptor precision-recall panel, beside the other evaluation panels.
  auto* pr = new QWidget;
  auto* pl = new QVBoxLayout(pr);
  auto* row = new QHBoxLayout;
  prDataset_ = new QComboBox;
  prDataset_->setObjectName("prDataset");
  prDataset_->setEditable(true); // any spec: psb:DIR, mpeg7:DIR, ...
  prDataset_->setToolTip(tr("cgal (embedded), psb, makehuman, mpeg7, kimia99, tari (research sets), or NAME:DIR"));
  prDataset_->addItem("cgal");
  if (sb::datasetsRoot())
    for (const char* name : {"kimia99", "mpeg7", "tari", "psb", "makehuman"}) prDataset_->addItem(name);
  auto* browse = new QPushButton(tr("Folder..."));
  auto* quick = new QCheckBox(tr("quick"));
  quick->setObjectName("prQuick");
  quick->setToolTip(tr("the first classes only (10 silhouette classes, 4 mesh classes)"));
  auto* runPr = new QPushButton(tr("Compare"));
  runPr->setObjectName("runDescriptorComparison");
  row->addWidget(new QLabel(tr("Data set:")));
  row->addWidget(prDataset_, 1);
  row->addWidget(browse);
  row->addWidget(quick);
  row->addWidget(runPr);
  pl->addLayout(row);
  prDescriptors_ = new QListWidget;
  prDescriptors_->setObjectName("prDescriptors");
  prDescriptors_->setFlow(QListView::LeftToRight);
  prDescriptors_->setWrapping(true);
  prDescriptors_->setMaximumHeight(56);
  pl->addWidget(prDescriptors_);
  prChart_ = new ChartView;
  prChart_->setObjectName("prChart");
  pl->addWidget(prChart_, 3);
  prTable_ = new QTableWidget;
  prTable_->setObjectName("prTable");
  prTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  pl->addWidget(prTable_, 2);
  host_.evaluation->addTab(pr, tr("Descriptor precision-recall"));
  refreshDescriptorChoices();
  connect(prDataset_, &QComboBox::currentTextChanged, this, [this] { refreshDescriptorChoices(); });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(host_.window, tr("Data set folder (MPEG-7, Kimia-99, Tari-1000, PSB or MakeHuman)"));
    if (dir.isEmpty()) return;
    const QString kind = QInputDialog::getItem(host_.window, tr("Data set kind"), tr("The folder holds:"), {"mpeg7", "kimia99", "tari", "psb", "makehuman"}, 0, false);
    if (!kind.isEmpty()) prDataset_->setCurrentText(kind + ":" + dir);
  });
  connect(runPr, &QPushButton::clicked, this, [this, quick] {
    QStringList chosen;
    for (int i = 0; i < prDescriptors_->count(); ++i)
      if (prDescriptors_->item(i)->checkState() == Qt::Checked) chosen << prDescriptors_->item(i)->text();
    runDescriptorComparison(prDataset_->currentText(), chosen, quick->isChecked());
  });
}

// The descriptors that apply to the chosen data set's kind (silhouettes or
// meshes); the slow ones start unchecked.
void RetrievalController::refreshDescriptorChoices() {
  const QString spec = prDataset_->currentText();
  const QString kind = spec.section(':', 0, 0);
  const bool meshes = kind == "cgal" || kind == "psb" || kind == "makehuman";
  // The report's own list; the matching descriptors (sc, idsc and their re-rankings: a million matchings on MPEG-7) and galif start unchecked.
  prDescriptors_->clear();
  for (const std::string& name : sb::retrievalDescriptors(meshes)) {
    const QString n = QString::fromStdString(name);
    const bool slow = n == "galif" || n == "sc" || n.startsWith("sc+") || n.startsWith("idsc");
    auto* item = new QListWidgetItem(n, prDescriptors_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(slow ? Qt::Unchecked : Qt::Checked);
  }
}

bool RetrievalController::runDescriptorComparison(const QString& dataset, const QStringList& descriptors, bool quick) {
  return host_.guarded(tr("Compare descriptors on %1").arg(dataset), [&] {
    if (descriptors.isEmpty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "choose at least one descriptor to compare");
    const StatusProgress::Task task = host_.progress->begin(tr("Comparing descriptors"));
    sb::ReportContext ctx;
    ctx.quick = quick;
    ctx.dataset = dataset.toStdString();
    for (const QString& d : descriptors) ctx.descriptors.push_back(d.toStdString());
    ctx.command = "workbench: descriptor precision-recall on " + ctx.dataset;
    ctx.progress = task.progress();
    sb::Timer t;
    const sb::SectionResult r = sb::retrievalSection(ctx);
    if (r.tables.empty() || r.charts.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, r.summary);
    prChart_->setChart(r.charts.front().spec);
    fillResultsTable(prTable_, r.tables.front());
    host_.showEvaluationPanel(prChart_);
    host_.log(tr("%1 descriptors compared on %2 in %3 s").arg(descriptors.size()).arg(dataset).arg(t.milliseconds() / 1000.0, 0, 'f', 1), false);
  });
}

bool RetrievalController::buildRetrievalIndex(const QString& dataset, const sb::IndexParams* params, int maxClasses) {
  return host_.guarded(tr("Build retrieval index of %1").arg(dataset), [&] {
    const std::vector<sb::ModelSource> collection = sb::modelCollection(dataset.toStdString(), maxClasses);
    const StatusProgress::Task task = host_.progress->begin(tr("Building the retrieval index"));
    sb::Timer t;
    auto idx = std::make_unique<sb::SketchIndex>(sb::buildIndex(
        collection, sb::fileMeshLoader(), params ? *params : sb::IndexParams{}, dataset.toStdString(), 0, 1,
        task.progress()));
    state_->reset(std::move(idx), dataset);
    retrievalList_->clear();
    retrievalStatus_->setText(tr("index of %1: %2 models x %3 views (built in %4 s)")
                                  .arg(dataset)
                                  .arg(state_->index->models.size())
                                  .arg(state_->index->viewCount())
                                  .arg(t.milliseconds() / 1000.0, 0, 'f', 1));
    host_.log(retrievalStatus_->text(), false);
  });
}

bool RetrievalController::openRetrievalIndex(const QString& path) {
  return host_.guarded(tr("Open index %1").arg(path), [&] {
    auto idx = std::make_unique<sb::SketchIndex>(sb::loadIndex(path.toStdString()));
    state_->reset(std::move(idx), path);
    retrievalList_->clear();
    retrievalStatus_->setText(tr("index %1: %2 models x %3 views").arg(QFileInfo(path).fileName()).arg(state_->index->models.size()).arg(state_->index->viewCount()));
    host_.log(retrievalStatus_->text(), false);
  });
}

bool RetrievalController::saveRetrievalIndex(const QString& path) {
  return host_.guarded(tr("Save index %1").arg(path), [&] {
    if (!state_->index) throw sb::Error(sb::ErrorCode::InvalidArgument, "there is no index to save: build or open one first");
    sb::saveIndex(*state_->index, path.toStdString());
    host_.log(tr("saved index %1").arg(path), false);
  });
}

bool RetrievalController::retrieveFromSketch(int topK) {
  return host_.guarded(tr("Retrieve from sketch"), [&] {
    if (!state_->index) throw sb::Error(sb::ErrorCode::InvalidArgument, "there is no retrieval index: Retrieval > Build index of the CGAL set, or open one");
    ++state_->generation; // a live query still running is superseded
    sb::Timer t;
    const std::vector<sb::RetrievalHit> hits = rankSketch(*state_->index, doc_->sketch(), topK);
    const double ms = t.milliseconds();
    for (const sb::RetrievalHit& h : hits)
      if (!state_->thumbs.count({h.model, h.view})) state_->thumbs[{h.model, h.view}] = hitThumbnail(*state_->index, h);
    // Show the ranking: in the Retrieval workspace unless the user keeps the Retrieval dock in this one.
    if (!retrievalDock_->isVisibleTo(host_.window)) showRetrieval_();
    retrievalDock_->raise();
    showRetrievalHits(hits, ms, tr("retrieved"));
  });
}

void RetrievalController::showRetrievalHits(const std::vector<sb::RetrievalHit>& hits, double ms, const QString& how) {
  const sb::SketchIndex& idx = *state_->index;
  state_->hits = hits;
  state_->lastMs = ms;
  retrievalList_->clear();
  for (const sb::RetrievalHit& h : hits) {
    const sb::IndexModel& m = idx.models[static_cast<std::size_t>(h.model)];
    const auto thumb = state_->thumbs.find({h.model, h.view});
    auto* item = new QListWidgetItem(QIcon(drawingPixmap(thumb == state_->thumbs.end() ? cv::Mat() : thumb->second)),
                                     QString("%1\n%2  %3").arg(QString::fromStdString(m.source.name), QString::fromStdString(m.source.className)).arg(h.score, 0, 'f', 3));
    retrievalList_->addItem(item);
  }
  const QString best = hits.empty() ? QString("-") : QString::fromStdString(idx.models[static_cast<std::size_t>(hits[0].model)].source.name);
  retrievalStatus_->setText(tr("%1 (%2 models x %3 views): %4 in %5 ms (descriptor + ranking); best: %6")
                                .arg(state_->source)
                                .arg(idx.models.size())
                                .arg(idx.viewCount())
                                .arg(how)
                                .arg(ms, 0, 'f', 1)
                                .arg(best));
  host_.log(tr("%1 %2 models in %3 ms; best: %4 (score %5)").arg(how).arg(hits.size()).arg(ms, 0, 'f', 1).arg(best).arg(hits.empty() ? 0.0 : hits[0].score, 0, 'f', 3), false);
}

void RetrievalController::scheduleLiveRetrieval() {
  if (!retrievalLive_ || !retrievalLive_->isChecked() || !state_->index) return;
  if (doc_->sketch().strokes.empty()) return;
  const unsigned gen = ++state_->generation;
  std::shared_ptr<State> state = state_; // the worker keeps the state (and the index) alive
  std::shared_ptr<const sb::SketchIndex> idx = state_->index;
  const sb::Sketch sketch = doc_->sketch();
  std::set<std::pair<int, int>> cached;
  for (const auto& [key, img] : state_->thumbs) cached.insert(key);
  ++state->pending;
  state->pool.start([this, state, idx, sketch, gen, cached] {
    struct Done {
      std::atomic<int>& n;
      ~Done() { --n; }
    } done{state->pending};
    if (state->generation != gen) return; // a newer stroke came first
    std::vector<sb::RetrievalHit> hits;
    double ms = 0;
    try {
      sb::Timer t;
      hits = rankSketch(*idx, sketch, 5);
      ms = t.milliseconds();
    } catch (const sb::Error&) {
      return; // an unfinished sketch without lines the index knows: keep the last ranking
    }
    std::map<std::pair<int, int>, cv::Mat> thumbs;
    for (const sb::RetrievalHit& h : hits) {
      if (state->generation != gen) return;
      if (!cached.count({h.model, h.view})) thumbs[{h.model, h.view}] = hitThumbnail(*idx, h);
    }
    if (state->generation != gen) return;
    ++state->pending; // held until the GUI thread has shown it
    QMetaObject::invokeMethod(this, [this, state, idx, hits, ms, gen, thumbs] {
      --state->pending;
      if (state->generation != gen || state->index != idx) return;
      for (const auto& [key, img] : thumbs) state->thumbs[key] = img;
      showRetrievalHits(hits, ms, tr("live"));
    }, Qt::QueuedConnection);
  });
}

RetrievalController::~RetrievalController() { stopLiveRetrieval(); }

void RetrievalController::stopLiveRetrieval() {
  if (!state_) return;
  ++state_->generation;
  state_->pool.clear();
  state_->pool.waitForDone();
}

void RetrievalController::setLiveRetrieval(bool on) {
  if (retrievalLive_) retrievalLive_->setChecked(on);
}
bool RetrievalController::liveRetrievalPending() const { return state_ && state_->pending > 0; }
double RetrievalController::lastRetrievalMs() const { return state_ ? state_->lastMs : 0.0; }

bool RetrievalController::loadRetrievedTemplate(int rank) {
  return host_.guarded(tr("Load retrieved template"), [&] {
    if (rank < 0 || rank >= static_cast<int>(state_->hits.size()))
      throw sb::Error(sb::ErrorCode::InvalidArgument, "no retrieved model at rank " + std::to_string(rank + 1) + ": retrieve from the sketch first");
    const sb::SketchIndex& idx = *state_->index;
    const sb::RetrievalHit h = state_->hits[static_cast<std::size_t>(rank)];
    const sb::IndexModel& m = idx.models[static_cast<std::size_t>(h.model)];
    sb::TriMesh mesh = Document::readMesh(QString::fromStdString(m.source.file));
    sb::Camera cam = sb::viewCamera(idx, h.model, h.view);
    cam.width = doc_->sketch().canvasWidth, cam.height = doc_->sketch().canvasHeight;
    doc_->setViewCamera(cam); // the retrieved view fixes the template workflow's camera (thesis 3.3.2.2)
    host_.undo->push(new ReplaceMeshCommand(doc_, std::move(mesh), QString::fromStdString(m.source.name), QString::fromStdString(m.source.file), true,
                                       tr("Load retrieved template %1").arg(QString::fromStdString(m.source.name)), std::shared_ptr<const sb::Rig>()));
    host_.log(tr("loaded template %1 (%2) from view %3").arg(QString::fromStdString(m.source.name), QString::fromStdString(m.source.className)).arg(h.view), false);
  });
}

int RetrievalController::retrievalResultCount() const { return state_ ? static_cast<int>(state_->hits.size()) : 0; }

QString RetrievalController::retrievalResultName(int rank) const {
  if (!state_ || !state_->index || rank < 0 || rank >= static_cast<int>(state_->hits.size())) return {};
  return QString::fromStdString(state_->index->models[static_cast<std::size_t>(state_->hits[static_cast<std::size_t>(rank)].model)].source.name);
}

} // namespace sb::app
