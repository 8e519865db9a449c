#pragma once
// Results tables: rows of named values with units and provenance. Every
// experiment returns them; the GUI panels, the CLI and the report present
// them (written to results.json and CSV). Nothing is computed twice.
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace sb {

using Cell = std::variant<std::monostate, double, long long, std::string>;

struct Column {
  std::string name;
  std::string unit; // "" for labels and counts without unit
};

struct ResultsTable {
  std::string name;   // identifier inside its section, e.g. "throughput"
  std::string title;  // one line for people
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;
  std::string source; // the command that produced it, e.g. "sketchbench bench io"

  ResultsTable& addColumn(const std::string& name, const std::string& unit = "");
  int columnIndex(const std::string& name) const; // throws sb::Error for unknown columns
  // Cells by column name; missing columns stay empty (null), unknown ones throw.
  void addRow(const std::map<std::string, Cell>& cells);
  const Cell& at(std::size_t row, const std::string& column) const;
  double number(std::size_t row, const std::string& column) const; // throws when not numeric

  std::string toCsv() const;
  // {"title", "columns": {name: unit} (in column order), "rows": [{...}], "source"}
  std::string toJsonText() const;
  // The inverse of toJsonText (named `name`); throws sb::Error (FileFormat)
  // naming what is missing or of the wrong type.
  static ResultsTable fromJsonText(const std::string& name, const std::string& text);
};

std::string cellToString(const Cell& cell);

} // namespace sb
