#include "workbench/app/property_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sb::app {

PropertyPanel::PropertyPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  auto* box = new QWidget(this);
  form_ = new QFormLayout(box);
  outer->addWidget(box);
  outer->addStretch(1);
  setTable(nullptr, {});
}

int PropertyPanel::editorCount() const { return static_cast<int>(editors_.size()); }

void PropertyPanel::setTable(sb::PropertyTable* table, const QString& title) {
  table_ = table;
  editors_.clear();
  while (form_->rowCount() > 0) form_->removeRow(0);
  if (!table) {
    form_->addRow(new QLabel(tr("Select a filter in the pipeline browser to edit its properties.")));
    return;
  }
  auto* heading = new QLabel("<b>" + title.toHtmlEscaped() + "</b>");
  form_->addRow(heading);
  for (const auto& spec : table->specs()) {
    const std::string name = spec.name;
    QString tip = QString::fromStdString(spec.doc);
    if (!spec.unit.empty()) tip += tr(" [%1]").arg(QString::fromStdString(spec.unit));
    tip += tr("\ndefault: %1").arg(QString::fromStdString(sb::toString(spec.defaultValue)));
    QWidget* editor = nullptr;
    switch (spec.type) {
    case sb::PropertyType::Bool: {
      auto* cb = new QCheckBox;
      connect(cb, &QCheckBox::toggled, this, [this, name](bool v) {
        if (!refreshing_) emit edited(name, v);
      });
      editor = cb;
      break;
    }
    case sb::PropertyType::Int: {
      auto* sp = new QSpinBox;
      sp->setRange(static_cast<int>(std::max<double>(spec.min, std::numeric_limits<int>::min())),
                   static_cast<int>(std::min<double>(spec.max, std::numeric_limits<int>::max())));
      connect(sp, qOverload<int>(&QSpinBox::valueChanged), this, [this, name](int v) {
        if (!refreshing_) emit edited(name, static_cast<long long>(v));
      });
      editor = sp;
      break;
    }
    case sb::PropertyType::Double: {
      auto* sp = new QDoubleSpinBox;
      // Enough decimals for the smallest positive value the range or the default holds (a step of 1e-6 shows).
      double smallest = 1e-4;
      for (double v : {spec.min, std::get<double>(spec.defaultValue)})
        if (v > 0) smallest = std::min(smallest, v);
      sp->setDecimals(std::clamp(static_cast<int>(std::ceil(-std::log10(smallest))) + 2, 6, 16));
      sp->setRange(spec.min, spec.max);
      sp->setSingleStep((spec.max - spec.min) / 100.0);
      connect(sp, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, name](double v) {
        if (!refreshing_) emit edited(name, v);
      });
      editor = sp;
      break;
    }
    case sb::PropertyType::Enum: {
      auto* co = new QComboBox;
      for (const auto& c : spec.choices) co->addItem(QString::fromStdString(c));
      connect(co, &QComboBox::currentTextChanged, this, [this, name](const QString& v) {
        if (!refreshing_) emit edited(name, v.toStdString());
      });
      editor = co;
      break;
    }
    case sb::PropertyType::String: {
      auto* le = new QLineEdit;
      connect(le, &QLineEdit::editingFinished, this, [this, name, le] {
        if (!refreshing_) emit edited(name, le->text().toStdString());
      });
      editor = le;
      break;
    }
    }
    editor->setToolTip(tip);
    editor->setObjectName(QString::fromStdString("property_" + name));
    auto* label = new QLabel(QString::fromStdString(spec.label));
    label->setToolTip(tip);
    form_->addRow(label, editor);
    editors_.emplace_back(name, editor);
  }
  refresh();
}

void PropertyPanel::refresh() {
  if (!table_) return;
  refreshing_ = true;
  for (auto& [name, editor] : editors_) {
    const sb::PropertyValue v = table_->get(name);
    if (auto* cb = qobject_cast<QCheckBox*>(editor)) cb->setChecked(std::get<bool>(v));
    else if (auto* sp = qobject_cast<QSpinBox*>(editor)) sp->setValue(static_cast<int>(std::get<long long>(v)));
    else if (auto* dp = qobject_cast<QDoubleSpinBox*>(editor)) dp->setValue(std::get<double>(v));
    else if (auto* co = qobject_cast<QComboBox*>(editor)) co->setCurrentText(QString::fromStdString(std::get<std::string>(v)));
    else if (auto* le = qobject_cast<QLineEdit*>(editor)) le->setText(QString::fromStdString(std::get<std::string>(v)));
  }
  refreshing_ = false;
}

} // namespace sb::app
