#pragma once
/// A table of numbers kept in memory and written as CSV (one header line),
/// atomically: the file on disk is always a complete table of the rows
/// flushed so far.

#include <filesystem>
#include <string>
#include <vector>

namespace sph::output {

class CsvTable {
 public:
  CsvTable(std::filesystem::path path, std::vector<std::string> columns);

  /// Appends a row; throws std::invalid_argument if its size differs from
  /// the number of columns.
  void addRow(std::vector<double> row);
  /// Rewrites the file with every row so far.
  void flush() const;

  const std::vector<std::string>& columns() const { return m_columns; }
  const std::vector<std::vector<double>>& rows() const { return m_rows; }
  /// Replaces the rows (resuming a run); throws std::invalid_argument if a
  /// row's size differs from the number of columns. Written by the next flush().
  void restore(std::vector<std::vector<double>> rows);

 private:
  std::filesystem::path m_path;
  std::vector<std::string> m_columns;
  std::vector<std::vector<double>> m_rows;
};

}  // namespace sph::output
