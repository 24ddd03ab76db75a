#include "apps/csv_log.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aw::apps {
namespace {

constexpr std::size_t flush_threshold = 64 * 1024;

// Writes all of `data`, which ends on a whole row, at `offset`, the file's end. A write
// that fails (a full disk, the file size limit) cuts the file back to its last whole row,
// so that it never ends part-way through one; returns the new end.
off_t write_rows(int fd, off_t offset, const std::string& data, const std::string& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      const std::size_t newline = done == 0 ? std::string::npos : data.rfind('\n', done - 1);
      const std::size_t whole = newline == std::string::npos ? 0 : newline + 1;
      if (::ftruncate(fd, offset + static_cast<off_t>(whole)) != 0) {
        // The file keeps its partial row; the write's error is still the one to report.
      }
      throw std::runtime_error(path + ": write failed: " + std::strerror(error));
    }
    done += static_cast<std::size_t>(n);
  }
  return offset + static_cast<off_t>(done);
}

}  // namespace

CsvLog::CsvLog(const std::filesystem::path& path, std::vector<std::string> columns)
    : path_(path.string()), columns_(std::move(columns)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path_ + ": cannot create: " + std::strerror(errno));
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    buffer_ += columns_[i];
    buffer_ += (i + 1 < columns_.size()) ? ',' : '\n';
  }
}

CsvLog::~CsvLog() {
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; the last buffered rows are lost and the file ends on
    // the last complete row written.
  }
  if (fd_ >= 0) ::close(fd_);
}

void CsvLog::row(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw std::logic_error(
        fmt::format("{}: row of {} values for {} columns", path_, values.size(), columns_.size()));
  }
  auto out = std::back_inserter(buffer_);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::isfinite(v)) {
      fmt::format_to(out, "{:.10g}", v);
    } else {
      buffer_ += "nan";
    }
    buffer_ += (i + 1 < values.size()) ? ',' : '\n';
  }
  ++rows_;
  if (buffer_.size() > flush_threshold) flush();
}

void CsvLog::text_row(std::string_view cells) {
  buffer_ += cells;
  buffer_ += '\n';
  ++rows_;
  if (buffer_.size() > flush_threshold) flush();
}

void CsvLog::flush() {
  if (buffer_.empty() || fd_ < 0) return;
  // A failed write leaves the file at whatever part of the buffer went out; writing the
  // buffer again (the destructor flushes) would repeat that part, so it is let go.
  std::string pending;
  pending.swap(buffer_);
  end_ = write_rows(fd_, end_, pending, path_);
  pending.clear();
  buffer_.swap(pending);  // keeps the buffer's capacity: no allocation per flush
}

std::size_t CsvTable::index(const std::string& column) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == column) return i;
  }
  throw std::out_of_range("no column '" + column + "' in the log");
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const std::size_t i = index(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[i]);
  return out;
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path.string() + ": empty file");
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    std::vector<double> r;
    r.reserve(t.columns.size());
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) r.push_back(std::strtod(c.c_str(), nullptr));
    if (r.size() != t.columns.size()) {
      throw std::runtime_error(fmt::format("{}:{}: {} values for {} columns", path.string(),
                                           line_no, r.size(), t.columns.size()));
    }
    t.rows.push_back(std::move(r));
  }
  return t;
}

}  // namespace aw::apps
