#include "evaluation/results_table.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"

namespace sb {

ResultsTable& ResultsTable::addColumn(const std::string& n, const std::string& unit) {
  for (const auto& c : columns)
    if (c.name == n) throw Error(ErrorCode::Internal, "table " + name + ": column " + n + " added twice");
  columns.push_back({n, unit});
  for (auto& r : rows) r.emplace_back();
  return *this;
}

int ResultsTable::columnIndex(const std::string& n) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == n) return static_cast<int>(i);
  throw Error(ErrorCode::InvalidArgument, "table " + name + " has no column '" + n + "'");
}

void ResultsTable::addRow(const std::map<std::string, Cell>& cells) {
  std::vector<Cell> row(columns.size());
  for (const auto& [n, v] : cells) row[static_cast<std::size_t>(columnIndex(n))] = v;
  rows.push_back(std::move(row));
}

const Cell& ResultsTable::at(std::size_t row, const std::string& column) const {
  if (row >= rows.size()) throw Error(ErrorCode::InvalidArgument, "table " + name + " has no row " + std::to_string(row));
  return rows[row][static_cast<std::size_t>(columnIndex(column))];
}

double ResultsTable::number(std::size_t row, const std::string& column) const {
  const Cell& c = at(row, column);
  if (const auto* d = std::get_if<double>(&c)) return *d;
  if (const auto* i = std::get_if<long long>(&c)) return static_cast<double>(*i);
  throw Error(ErrorCode::InvalidArgument, "table " + name + ": " + column + " of row " + std::to_string(row) + " is not a number");
}

std::string cellToString(const Cell& c) {
  if (std::holds_alternative<std::monostate>(c)) return "";
  if (const auto* d = std::get_if<double>(&c)) {
    if (!std::isfinite(*d)) return "";
    std::ostringstream s;
    s.precision(6);
    s << *d;
    return s.str();
  }
  if (const auto* i = std::get_if<long long>(&c)) return std::to_string(*i);
  return std::get<std::string>(c);
}

namespace {
std::string csvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}
} // namespace

std::string ResultsTable::toCsv() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    std::string head = columns[i].name + (columns[i].unit.empty() ? "" : " [" + columns[i].unit + "]");
    out << (i ? "," : "") << csvEscape(head);
  }
  out << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << csvEscape(cellToString(r[i]));
    out << "\n";
  }
  return out.str();
}

std::string ResultsTable::toJsonText() const {
  nlohmann::ordered_json cols = nlohmann::ordered_json::object();
  for (const auto& c : columns) cols[c.name] = c.unit;
  nlohmann::ordered_json rs = nlohmann::ordered_json::array();
  for (const auto& r : rows) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Cell& c = r[i];
      if (const auto* d = std::get_if<double>(&c)) o[columns[i].name] = std::isfinite(*d) ? nlohmann::ordered_json(*d) : nullptr;
      else if (const auto* n = std::get_if<long long>(&c)) o[columns[i].name] = *n;
      else if (const auto* s = std::get_if<std::string>(&c)) o[columns[i].name] = *s;
      else o[columns[i].name] = nullptr;
    }
    rs.push_back(o);
  }
  nlohmann::ordered_json j = {{"title", title}, {"columns", cols}, {"rows", rs}, {"source", source}};
  return j.dump();
}

ResultsTable ResultsTable::fromJsonText(const std::string& name, const std::string& text) {
  const auto bad = [&](const std::string& why) { return Error(ErrorCode::FileFormat, "results table '" + name + "': " + why); };
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("not JSON (") + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("columns") || !j["columns"].is_object() || !j.contains("rows") || !j["rows"].is_array())
    throw bad("needs an object with \"columns\" (name: unit) and \"rows\"");
  ResultsTable t;
  t.name = name;
  t.title = j.value("title", std::string());
  t.source = j.value("source", std::string());
  for (const auto& [col, unit] : j["columns"].items()) {
    if (!unit.is_string()) throw bad("the unit of column '" + col + "' is not a string");
    t.addColumn(col, unit.get<std::string>());
  }
  for (const auto& r : j["rows"]) {
    if (!r.is_object()) throw bad("a row is not an object");
    std::vector<Cell> row(t.columns.size());
    for (const auto& [col, v] : r.items()) {
      std::size_t i = t.columns.size();
      for (std::size_t c = 0; c < t.columns.size(); ++c)
        if (t.columns[c].name == col) i = c;
      if (i == t.columns.size()) throw bad("a row names the undeclared column '" + col + "'");
      if (v.is_number_integer()) row[i] = v.get<long long>();
      else if (v.is_number()) row[i] = v.get<double>();
      else if (v.is_string()) row[i] = v.get<std::string>();
      else if (v.is_boolean()) row[i] = std::string(v.get<bool>() ? "yes" : "no");
      else if (!v.is_null()) throw bad("cell '" + col + "' is neither a number nor a string");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

} // namespace sb
