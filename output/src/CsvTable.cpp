#include "sph/output/CsvTable.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "sph/output/AtomicFile.hpp"

namespace sph::output {

CsvTable::CsvTable(std::filesystem::path path, std::vector<std::string> columns)
    : m_path(std::move(path)), m_columns(std::move(columns)) {}

void CsvTable::addRow(std::vector<double> row) {
  if (row.size() != m_columns.size()) throw std::invalid_argument("CsvTable: row size differs from the header");
  m_rows.push_back(std::move(row));
}

void CsvTable::restore(std::vector<std::vector<double>> rows) {
  for (const auto& row : rows)
    if (row.size() != m_columns.size()) throw std::invalid_argument("CsvTable: row size differs from the header");
  m_rows = std::move(rows);
}

void CsvTable::flush() const {
  std::string text;
  for (std::size_t c = 0; c < m_columns.size(); ++c) text += (c ? "," : "") + m_columns[c];
  text += "\n";
  char number[40];
  for (const auto& row : m_rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::snprintf(number, sizeof(number), "%s%.9g", c ? "," : "", row[c]);
      text += number;
    }
    text += "\n";
  }
  writeFileAtomically(m_path, text);
}

}  // namespace sph::output
