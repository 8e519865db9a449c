#include "workbench/app/pipeline_controller.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "algorithms/core/error.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/property_panel.h"
#include "workbench/filters/filter_registry.h"

namespace sb::app {

namespace {

constexpr int kStageRole = Qt::UserRole;      // the stage index on a browser item (-1: the mesh)
constexpr int kTypeRole = Qt::UserRole + 1;   // the filter class on an Add filter item
constexpr int kLinkRole = Qt::UserRole + 2;   // "NODE[:PORT]" on an input chooser entry
constexpr int kEnabledColumn = 0, kShownColumn = 1, kOutputColumn = 2;

QString q(const std::string& s) { return QString::fromStdString(s); }

QString outputText(vtkDataObject* data) {
  if (auto* pd = vtkPolyData::SafeDownCast(data)) {
    if (pd->GetNumberOfPolys() > 0) return QObject::tr("%1 triangles").arg(pd->GetNumberOfPolys());
    if (pd->GetNumberOfLines() > 0) return QObject::tr("%1 lines").arg(pd->GetNumberOfLines());
    return QObject::tr("%1 points").arg(pd->GetNumberOfPoints());
  }
  if (auto* im = vtkImageData::SafeDownCast(data)) {
    int d[3];
    im->GetDimensions(d);
    return QObject::tr("%1 x %2 image").arg(d[0]).arg(d[1]);
  }
  return data ? QString::fromUtf8(data->GetClassName()) : QObject::tr("nothing");
}

// Colours for the stages shown beside the modelling mesh.
const double kPalette[][3] = {{0.35, 0.7, 0.95}, {0.95, 0.55, 0.3}, {0.45, 0.8, 0.45}, {0.85, 0.45, 0.8}, {0.9, 0.8, 0.3}};

} // namespace

PipelineController::PipelineController(QMainWindow* window, Document* doc, QUndoStack* undo, PropertyPanel* properties,
                                       vtkRenderer* renderer, Guard guarded)
    : QObject(window), window_(window), doc_(doc), undo_(undo), properties_(properties), renderer_(renderer),
      guarded_(std::move(guarded)) {
  browser_ = new QTreeWidget;
  browser_->setObjectName("pipelineBrowser");
  browser_->setHeaderLabels({tr("Pipeline"), tr("Shown"), tr("Output")});
  browser_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  browser_->setContextMenuPolicy(Qt::ActionsContextMenu);
  dock_ = new QDockWidget(tr("Pipeline browser"), window);
  dock_->setObjectName("pipelineDock");
  dock_->setWidget(browser_);
  buildMenu();

  connect(browser_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    selected_ = item ? item->data(0, kStageRole).toInt() : -1;
    if (selected_ >= 0 && selected_ < static_cast<int>(doc_->pipeline().size())) {
      auto& st = doc_->pipeline()[static_cast<std::size_t>(selected_)];
      properties_->setTable(&st.provider->properties(), q(st.provider->displayName()));
    } else {
      selected_ = -1;
      properties_->setTable(nullptr, {});
    }
    refreshActions();
  });
  connect(browser_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    const int stage = item->data(0, kStageRole).toInt();
    if (stage < 0 || stage >= static_cast<int>(doc_->pipeline().size())) return;
    const PipelineStage& st = doc_->pipeline()[static_cast<std::size_t>(stage)];
    const bool on = item->checkState(column) == Qt::Checked;
    // Queued: the edit rebuilds the browser, which may not delete the item
    // while Qt is still inside its setData.
    if (column == kEnabledColumn && st.bypassable() && on != st.enabled)
      QMetaObject::invokeMethod(this, [this, stage, on] {
        guarded_(tr("Bypass filter"), [&] { undo_->push(new SetStageEnabledCommand(doc_, stage, on)); });
      }, Qt::QueuedConnection);
    else if (column == kShownColumn && on != st.visible)
      QMetaObject::invokeMethod(this, [this, stage, on] { undo_->push(new SetStageVisibleCommand(doc_, stage, on)); },
                                Qt::QueuedConnection);
  });
  connect(properties_, &PropertyPanel::edited, this, [this](const std::string& name, const sb::PropertyValue& v) {
    if (selected_ < 0) return;
    guarded_(tr("Set %1").arg(q(name)), [&] { undo_->push(new SetPropertyCommand(doc_, selected_, name, v)); });
  });
}

PipelineController::~PipelineController() {
  for (auto& [id, actor] : actors_) renderer_->RemoveActor(actor);
}

void PipelineController::buildMenu() {
  menu_ = new QMenu(tr("F&ilters"), window_);
  menu_->setObjectName("filtersMenu");
  menu_->setToolTipsVisible(true);
  QAction* add = menu_->addAction(tr("&Add filter..."), this, [this] {
    QDialog* d = makeAddFilterDialog();
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->open();
  });
  add->setShortcut(QKeySequence(tr("Ctrl+Space")));
  add->setToolTip(tr("Search every filter by name and add it below the selected stage"));
  menu_->addSeparator();
  // One submenu per category, listing every registered filter; unavailable
  // ones are greyed with the reason as tooltip (checked when the menu opens).
  std::map<std::string, QMenu*> categories;
  for (const sb::FilterInfo& info : sb::filterRegistry()) {
    QMenu*& sub = categories[info.category];
    if (!sub) {
      sub = menu_->addMenu(q(info.category));
      sub->setToolTipsVisible(true);
      connect(sub, &QMenu::aboutToShow, this, [this, sub] {
        for (QAction* a : sub->actions()) {
          const std::string why = unavailableReason(a->data().toString().toStdString());
          a->setEnabled(why.empty());
          a->setToolTip(why.empty() ? a->statusTip() : q(why));
        }
      });
    }
    const std::string type = info.name;
    QAction* a = sub->addAction(q(sb::describeFilter(info).displayName), this, [this, type] { askAndAdd(type); });
    a->setData(q(type));
    a->setStatusTip(q(info.doc));
    a->setObjectName(q("addFilter_" + type));
  }
  menu_->addSeparator();
  inputsAction_ = menu_->addAction(tr("Change &inputs..."), this, [this] { changeInputs(); });
  removeAction_ = menu_->addAction(tr("&Remove filter"), this, [this] { removeSelected(); });
  resultAction_ = menu_->addAction(tr("&Model with this output"), this, [this] {
    if (selected_ < 0) return;
    const std::string id = doc_->pipeline()[static_cast<std::size_t>(selected_)].id;
    guarded_(tr("Model with this output"), [&] { undo_->push(new SetResultStageCommand(doc_, id)); });
  });
  resultAction_->setToolTip(tr("The modelling workflows and File > Export take this stage's output as the mesh"));
  browser_->addAction(add);
  browser_->addAction(inputsAction_);
  browser_->addAction(removeAction_);
  browser_->addAction(resultAction_);
  refreshActions();
}

void PipelineController::refreshActions() {
  const bool stage = selected_ >= 0;
  inputsAction_->setEnabled(stage && !doc_->pipeline()[static_cast<std::size_t>(selected_)].inPorts.empty());
  removeAction_->setEnabled(stage);
  resultAction_->setEnabled(stage);
}

std::string PipelineController::unavailableReason(const std::string& type) const {
  try {
    const PipelineStage st = doc_->makeStage(type);
    for (const sb::FilterPort& port : st.inPorts)
      if (!port.optional && doc_->outputsOfType(port.dataType).empty())
        return "needs a " + port.dataType + " input, and no stage gives one";
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

std::vector<std::vector<sb::PipelineLink>> PipelineController::defaultInputs(const std::string& type) const {
  const PipelineStage st = doc_->makeStage(type);
  // Prefer the selected stage, then the modelling mesh, then the first output of the port's type.
  std::vector<std::string> preferred;
  if (selected_ >= 0) preferred.push_back(doc_->pipeline()[static_cast<std::size_t>(selected_)].id);
  if (selected_ == -1 && browser_->currentItem()) preferred.push_back("mesh");
  const int r = doc_->resultStage();
  preferred.push_back(r >= 0 ? doc_->pipeline()[static_cast<std::size_t>(r)].id : "mesh");
  std::vector<std::vector<sb::PipelineLink>> inputs;
  std::vector<sb::PipelineLink> used;
  for (const sb::FilterPort& port : st.inPorts) {
    const auto outs = doc_->outputsOfType(port.dataType);
    std::vector<sb::PipelineLink> links;
    for (const std::string& id : preferred)
      for (const auto& [link, label] : outs)
        if (links.empty() && link.node == id && std::find(used.begin(), used.end(), link) == used.end()) links.push_back(link);
    for (const auto& [link, label] : outs)
      if (links.empty() && std::find(used.begin(), used.end(), link) == used.end()) links.push_back(link);
    if (links.empty() && !outs.empty() && !port.optional) links.push_back(outs.front().first);
    if (port.optional && links.size() == 1 && std::find(preferred.begin(), preferred.end(), links[0].node) == preferred.end())
      links.clear(); // an optional port stays open unless the selection gives it
    used.insert(used.end(), links.begin(), links.end());
    inputs.push_back(links);
  }
  return inputs;
}

bool PipelineController::addFilter(const std::string& type, const std::vector<std::vector<sb::PipelineLink>>& inputs) {
  return guarded_(tr("Add filter"), [&] {
    PipelineStage st = doc_->makeStage(type);
    st.inputs = inputs;
    if (const std::string why = doc_->inputProblem(st, st.inputs); !why.empty())
      throw sb::Error(sb::ErrorCode::InvalidArgument, why);
    const std::string id = st.id;
    undo_->push(new AddStageCommand(doc_, std::move(st), false));
    select(doc_->stageIndex(id));
  });
}

void PipelineController::askAndAdd(const std::string& type) {
  std::vector<std::vector<sb::PipelineLink>> inputs;
  bool ask = false;
  if (!guarded_(tr("Add filter"), [&] {
        if (const std::string why = unavailableReason(type); !why.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, why);
        inputs = defaultInputs(type);
        const PipelineStage st = doc_->makeStage(type);
        ask = st.inPorts.size() > 1 || (!st.inPorts.empty() && st.inPorts[0].repeatable);
      }))
    return;
  if (ask) {
    QDialog* d = makeInputDialog(type, inputs);
    const bool ok = d->exec() == QDialog::Accepted;
    inputs = chosenInputs(d);
    delete d;
    if (!ok) return;
  }
  addFilter(type, inputs);
}

void PipelineController::changeInputs() {
  if (selected_ < 0) return;
  const int stage = selected_;
  const PipelineStage& st = doc_->pipeline()[static_cast<std::size_t>(stage)];
  QDialog* d = makeInputDialog(st.type, st.inputs);
  const bool ok = d->exec() == QDialog::Accepted;
  const auto inputs = chosenInputs(d);
  delete d;
  if (!ok) return;
  guarded_(tr("Change inputs"), [&] {
    if (const std::string why = doc_->inputProblem(doc_->pipeline()[static_cast<std::size_t>(stage)], inputs); !why.empty())
      throw sb::Error(sb::ErrorCode::InvalidArgument, why);
    undo_->push(new SetStageInputsCommand(doc_, stage, inputs));
  });
}

void PipelineController::removeSelected() {
  if (selected_ < 0) return;
  const int stage = selected_;
  guarded_(tr("Remove filter"), [&] {
    // Checked before the command, so a refused removal leaves no undo step.
    if (const std::string why = doc_->removalProblem(stage); !why.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, why);
    undo_->push(new RemoveStageCommand(doc_, stage));
  });
}

QDialog* PipelineController::makeAddFilterDialog() {
  auto* d = new QDialog(window_);
  d->setObjectName("addFilterDialog");
  d->setWindowTitle(tr("Add filter"));
  auto* layout = new QVBoxLayout(d);
  auto* search = new QLineEdit;
  search->setObjectName("filterSearch");
  search->setPlaceholderText(tr("Search filters (name, class or description)"));
  search->setClearButtonEnabled(true);
  auto* list = new QTreeWidget;
  list->setObjectName("filterList");
  list->setHeaderHidden(true);
  auto* doc = new QLabel;
  doc->setObjectName("filterDoc");
  doc->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  layout->addWidget(search);
  layout->addWidget(list, 1);
  layout->addWidget(doc);
  layout->addWidget(buttons);
  d->resize(460, 520);

  std::map<std::string, QTreeWidgetItem*> categories;
  for (const sb::FilterInfo& info : sb::filterRegistry()) {
    QTreeWidgetItem*& cat = categories[info.category];
    if (!cat) {
      cat = new QTreeWidgetItem(list, {q(info.category)});
      cat->setFlags(Qt::ItemIsEnabled);
    }
    auto* item = new QTreeWidgetItem(cat, {q(sb::describeFilter(info).displayName)});
    item->setData(0, kTypeRole, q(info.name));
    const std::string why = unavailableReason(info.name);
    item->setToolTip(0, q(info.name + ": " + info.doc + (why.empty() ? "" : "\n(unavailable: " + why + ")")));
    if (!why.empty()) item->setFlags(item->flags() & ~Qt::ItemIsEnabled);
  }
  list->expandAll();
  const auto chosen = [list]() -> QTreeWidgetItem* {
    QTreeWidgetItem* it = list->currentItem();
    return it && !it->isHidden() && it->data(0, kTypeRole).isValid() && (it->flags() & Qt::ItemIsEnabled) ? it : nullptr;
  };
  const auto filter = [list, chosen](const QString& text) {
    QTreeWidgetItem* first = nullptr;
    for (int c = 0; c < list->topLevelItemCount(); ++c) {
      QTreeWidgetItem* cat = list->topLevelItem(c);
      int shown = 0;
      for (int i = 0; i < cat->childCount(); ++i) {
        QTreeWidgetItem* it = cat->child(i);
        const bool match = text.isEmpty() || it->text(0).contains(text, Qt::CaseInsensitive) ||
                           it->toolTip(0).contains(text, Qt::CaseInsensitive);
        it->setHidden(!match);
        shown += match;
        if (match && !first && (it->flags() & Qt::ItemIsEnabled)) first = it;
      }
      cat->setHidden(shown == 0);
    }
    if (!chosen()) list->setCurrentItem(first);
  };
  connect(search, &QLineEdit::textChanged, d, filter);
  connect(list, &QTreeWidget::currentItemChanged, d, [doc, buttons, chosen](QTreeWidgetItem* it) {
    doc->setText(it ? it->toolTip(0) : QString());
    buttons->button(QDialogButtonBox::Ok)->setEnabled(chosen() != nullptr);
  });
  connect(list, &QTreeWidget::itemActivated, d, [d, chosen] {
    if (chosen()) d->accept();
  });
  connect(search, &QLineEdit::returnPressed, d, [d, chosen] {
    if (chosen()) d->accept();
  });
  connect(buttons, &QDialogButtonBox::accepted, d, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, d, &QDialog::reject);
  connect(d, &QDialog::accepted, this, [this, chosen] {
    if (QTreeWidgetItem* it = chosen()) askAndAdd(it->data(0, kTypeRole).toString().toStdString());
  });
  filter({});
  buttons->button(QDialogButtonBox::Ok)->setEnabled(chosen() != nullptr);
  search->setFocus();
  return d;
}

QDialog* PipelineController::makeInputDialog(const std::string& type, const std::vector<std::vector<sb::PipelineLink>>& start) {
  const PipelineStage st = doc_->makeStage(type);
  auto* d = new QDialog(window_);
  d->setObjectName("inputDialog");
  d->setWindowTitle(tr("Inputs of %1").arg(q(st.provider->displayName())));
  auto* layout = new QVBoxLayout(d);
  auto* form = new QFormLayout;
  layout->addLayout(form);
  for (std::size_t p = 0; p < st.inPorts.size(); ++p) {
    const sb::FilterPort& port = st.inPorts[p];
    const std::vector<sb::PipelineLink> none;
    const auto& given = p < start.size() ? start[p] : none;
    const QString label = tr("Input %1 (%2%3)").arg(p + 1).arg(q(port.dataType)).arg(port.optional ? tr(", optional") : QString());
    const auto outs = doc_->outputsOfType(port.dataType);
    if (port.repeatable) {
      auto* list = new QListWidget;
      list->setObjectName(QString("input_%1").arg(p));
      for (const auto& [link, text] : outs) {
        if (link.node == st.id) continue;
        auto* it = new QListWidgetItem(q(text), list);
        it->setData(kLinkRole, q(sb::linkText(link)));
        it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
        it->setCheckState(std::find(given.begin(), given.end(), link) != given.end() ? Qt::Checked : Qt::Unchecked);
      }
      form->addRow(label, list);
    } else {
      auto* combo = new QComboBox;
      combo->setObjectName(QString("input_%1").arg(p));
      if (port.optional) combo->addItem(tr("(none)"), QString());
      for (const auto& [link, text] : outs) {
        if (link.node == st.id) continue;
        combo->addItem(q(text), q(sb::linkText(link)));
        if (!given.empty() && given[0] == link) combo->setCurrentIndex(combo->count() - 1);
      }
      form->addRow(label, combo);
    }
  }
  d->setProperty("ports", static_cast<int>(st.inPorts.size()));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, d, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, d, &QDialog::reject);
  layout->addWidget(buttons);
  return d;
}

std::vector<std::vector<sb::PipelineLink>> PipelineController::chosenInputs(QDialog* d) {
  std::vector<std::vector<sb::PipelineLink>> inputs;
  const int ports = d->property("ports").toInt();
  for (int p = 0; p < ports; ++p) {
    std::vector<sb::PipelineLink> links;
    const QString name = QString("input_%1").arg(p);
    if (auto* list = d->findChild<QListWidget*>(name)) {
      for (int i = 0; i < list->count(); ++i)
        if (list->item(i)->checkState() == Qt::Checked)
          links.push_back(sb::parseLinkText(list->item(i)->data(kLinkRole).toString().toStdString(), "input"));
    } else if (auto* combo = d->findChild<QComboBox*>(name)) {
      const QString text = combo->currentData().toString();
      if (!text.isEmpty()) links.push_back(sb::parseLinkText(text.toStdString(), "input"));
    }
    inputs.push_back(links);
  }
  while (!inputs.empty() && inputs.back().empty()) inputs.pop_back(); // open optional ports at the end
  return inputs;
}

void PipelineController::select(int stage) {
  std::function<QTreeWidgetItem*(QTreeWidgetItem*)> find = [&](QTreeWidgetItem* it) -> QTreeWidgetItem* {
    if (it->data(0, kStageRole).toInt() == stage) return it;
    for (int i = 0; i < it->childCount(); ++i)
      if (QTreeWidgetItem* f = find(it->child(i))) return f;
    return nullptr;
  };
  for (int i = 0; i < browser_->topLevelItemCount(); ++i)
    if (QTreeWidgetItem* it = find(browser_->topLevelItem(i))) {
      browser_->setCurrentItem(it);
      return;
    }
}

void PipelineController::refresh() {
  refreshBrowser();
  refreshActors();
  refreshActions();
}

void PipelineController::refreshBrowser() {
  QSignalBlocker block(browser_);
  const auto& stages = doc_->pipeline();
  const std::string keep = selected_ >= 0 && selected_ < static_cast<int>(stages.size()) ? stages[static_cast<std::size_t>(selected_)].id
                                                                                          : std::string();
  browser_->clear();
  auto* mesh = new QTreeWidgetItem(browser_, {doc_->hasMesh() ? doc_->meshName() : tr("(no mesh)"), QString(),
                                              tr("%1 triangles").arg(doc_->sourceMesh().faceCount())});
  mesh->setData(0, kStageRole, -1);
  mesh->setToolTip(0, doc_->meshPath());
  std::map<std::string, QTreeWidgetItem*> items{{"mesh", mesh}};
  const int result = doc_->resultStage();
  std::vector<QTreeWidgetItem*> made;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const PipelineStage& st = stages[i];
    auto* item = new QTreeWidgetItem({q(st.provider->displayName()), QString(), QString()});
    item->setData(0, kStageRole, static_cast<int>(i));
    QString tip = q(st.id + " (" + st.type + ")");
    for (std::size_t p = 0; p < st.inputs.size(); ++p)
      for (const auto& l : st.inputs[p]) tip += tr("\ninput %1: %2").arg(p + 1).arg(q(sb::linkText(l)));
    if (static_cast<int>(i) == result) {
      QFont f = item->font(0);
      f.setBold(true);
      item->setFont(0, f);
      tip += tr("\nthe modelling mesh: the workflows and File > Export use this output");
    }
    item->setToolTip(0, tip);
    if (st.bypassable()) item->setCheckState(kEnabledColumn, st.enabled ? Qt::Checked : Qt::Unchecked);
    item->setCheckState(kShownColumn, st.visible ? Qt::Checked : Qt::Unchecked);
    if (st.enabled) {
      vtkDataObject* out = doc_->stageOutput(static_cast<int>(i));
      item->setText(kOutputColumn, st.problem.empty() ? outputText(out) : tr("not run: %1").arg(q(st.problem)));
      if (!st.problem.empty()) item->setToolTip(kOutputColumn, q(st.problem));
    } else {
      item->setText(kOutputColumn, tr("bypassed"));
    }
    items[st.id] = item;
    made.push_back(item);
  }
  // Each stage sits under the node its first input reads; sources are top level.
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const PipelineStage& st = stages[i];
    QTreeWidgetItem* parent = nullptr;
    if (!st.inputs.empty() && !st.inputs[0].empty())
      if (auto it = items.find(st.inputs[0][0].node); it != items.end() && it->second != made[i]) parent = it->second;
    if (parent) parent->addChild(made[i]);
    else browser_->addTopLevelItem(made[i]);
  }
  browser_->expandAll();
  selected_ = -1;
  if (!keep.empty()) {
    const int k = doc_->stageIndex(keep);
    for (std::size_t i = 0; i < made.size(); ++i)
      if (static_cast<int>(i) == k) {
        browser_->setCurrentItem(made[i]);
        selected_ = k;
      }
  }
  if (selected_ < 0) properties_->setTable(nullptr, {});
}

void PipelineController::refreshActors() {
  for (auto& [id, actor] : actors_) renderer_->RemoveActor(actor);
  actors_.clear();
  const int result = doc_->resultStage();
  int colour = 0;
  for (std::size_t i = 0; i < doc_->pipeline().size(); ++i) {
    const PipelineStage& st = doc_->pipeline()[i];
    if (!st.visible || !st.enabled || static_cast<int>(i) == result) continue;
    if (st.outPorts.empty() || st.outPorts[0].dataType != "vtkPolyData") continue;
    auto* pd = vtkPolyData::SafeDownCast(doc_->stageOutput(static_cast<int>(i)));
    if (!pd || pd->GetNumberOfPoints() == 0) continue;
    auto actor = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    mapper->ScalarVisibilityOff();
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    actor->SetMapper(mapper);
    const double* c = kPalette[colour++ % 5];
    actor->GetProperty()->SetColor(c[0], c[1], c[2]);
    if (pd->GetNumberOfPolys() == 0) {
      actor->GetProperty()->SetLineWidth(2);
      actor->GetProperty()->SetLighting(false);
    }
    renderer_->AddActor(actor);
    actors_[st.id] = actor;
  }
}

} // namespace sb::app
