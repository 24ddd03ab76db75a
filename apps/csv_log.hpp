// The per-frame CSV log (log.csv): one header line of unit-suffixed column names, then one
// row a frame. Rows are formatted into a buffer and written whole with write(2), so a run
// that is stopped (SIGINT, SIGTERM, a fault) leaves a file whose every line is complete.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace aw::apps {

class CsvLog {
 public:
  // Creates (truncates) the file; throws std::runtime_error naming the path on failure.
  CsvLog(const std::filesystem::path& path, std::vector<std::string> columns);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  // Appends one row; values.size() must equal the number of columns. Non-finite values
  // are written as "nan" so a fault stays visible in the log.
  void row(std::span<const double> values);
  // Appends one row given as its text, without the newline, for rows that hold words as
  // well as numbers (the monitor's record); the caller keeps to the columns.
  void text_row(std::string_view cells);
  // Writes what is buffered; throws std::runtime_error naming the path when the write
  // fails, after which the buffered rows are dropped and the file is cut back to its last
  // whole row.
  void flush();

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }

 private:
  int fd_ = -1;
  off_t end_ = 0;  // bytes written: the file ends on a whole row there
  std::string path_;
  std::vector<std::string> columns_;
  std::string buffer_;
  std::size_t rows_ = 0;
};

// Reads a CSV file written by CsvLog back into columns (for tests and `expect` checks).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Index of a column; throws std::out_of_range naming the column when absent.
  std::size_t index(const std::string& column) const;
  std::vector<double> column(const std::string& name) const;
};
CsvTable read_csv(const std::filesystem::path& path);

}  // namespace aw::apps
