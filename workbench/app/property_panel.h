#pragma once
// A property panel generated from a filter's PropertyTable: one editor per
// property by type (check box, spin box, combo box, line edit), with its
// range, default and doc as tooltip. Edits are emitted, not applied, so the
// main window can make them undoable.
#include <QWidget>

#include "workbench/filters/property_table.h"

class QFormLayout;

namespace sb::app {

class PropertyPanel : public QWidget {
  Q_OBJECT
public:
  explicit PropertyPanel(QWidget* parent = nullptr);
  // Rebuilds the editors for `table` (nullptr: empty panel with a hint).
  void setTable(sb::PropertyTable* table, const QString& title);
  // Re-reads the values (after undo/redo) without emitting edits.
  void refresh();
  int editorCount() const;

signals:
  void edited(const std::string& name, const sb::PropertyValue& value);

private:
  sb::PropertyTable* table_ = nullptr;
  QFormLayout* form_ = nullptr;
  bool refreshing_ = false;
  std::vector<std::pair<std::string, QWidget*>> editors_;
};

} // namespace sb::app
