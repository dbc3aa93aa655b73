#include "io/trace.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/output_error.hpp"
#include "io/input_error.hpp"

namespace tss::io {

Trace::Trace(std::vector<std::string> columns) : columns_(std::move(columns)) {}

long Trace::find_column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return static_cast<long>(i);
  }
  return -1;
}

std::size_t Trace::column_index(const std::string& name) const {
  const long index = find_column(name);
  if (index < 0) throw std::out_of_range("trace has no column '" + name + "'");
  return static_cast<std::size_t>(index);
}

void Trace::reserve_rows(std::size_t rows) {
  values_.reserve(std::min(rows, kMaxReservedRows) * columns_.size());
}

void Trace::add_row(std::span<const double> row, long source_line) {
  if (lines_.size() != row_count()) throw std::logic_error("trace rows mix read and computed rows");
  add_row(row);
  lines_.push_back(source_line);
}

void Trace::add_row(std::span<const double> row) {
  if (row.size() != columns_.size()) {
    throw std::logic_error("trace row has " + std::to_string(row.size()) + " values, expected " +
                           std::to_string(columns_.size()));
  }
  values_.insert(values_.end(), row.begin(), row.end());
}

std::vector<double> Trace::column(std::size_t index) const {
  std::vector<double> out(row_count());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = at(r, index);
  return out;
}

void write_trace_csv(const Trace& trace, const std::filesystem::path& path, int significant_digits) {
  AtomicFile file(path);
  std::FILE* out = file.handle();
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    std::fputs(trace.columns()[c].c_str(), out);
    std::fputc(c + 1 < trace.column_count() ? ',' : '\n', out);
  }
  std::vector<char> line(trace.column_count() * (kMaxNumberChars + 1) + 1);
  for (std::size_t r = 0; r < trace.row_count(); ++r) {
    char* end = line.data();
    for (std::size_t c = 0; c < trace.column_count(); ++c) {
      end = format_csv_number(end, trace.at(r, c), significant_digits);
      *end++ = c + 1 < trace.column_count() ? ',' : '\n';
    }
    std::fwrite(line.data(), 1, static_cast<std::size_t>(end - line.data()), out);
  }
  if (std::ferror(out)) throw output_error("write failed on", path, errno);
  file.commit();
}

namespace {

// Splits a CSV line at commas outside double quotes; a field in quotes loses them ("" inside
// is one quote); spaces around fields are dropped.
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  for (auto& field : fields) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    field = first == std::string::npos ? std::string() : field.substr(first, last - first + 1);
  }
  return fields;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

// Reads lines of at most limits.max_line_bytes without ever holding more than that.
class LineReader {
 public:
  LineReader(const std::filesystem::path& path, const CsvLimits& limits)
      : path_(path), in_(path, std::ios::binary), buffer_(limits.max_line_bytes + 2), limit_(limits.max_line_bytes) {}
  bool is_open() const { return static_cast<bool>(in_); }
  int line_number() const { return line_; }

  // The next line without its end of line; false at the end of the file.
  bool next(std::string& line) {
    in_.getline(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    const auto count = static_cast<std::size_t>(in_.gcount());
    if (in_.bad()) throw InputError({path_.string(), line_ + 1, 0}, "", "cannot read CSV file");
    if (in_.fail()) {
      if (count == 0 && in_.eof()) return false;
      ++line_;
      throw InputError({path_.string(), line_, 0}, "",
                       "line longer than the " + std::to_string(limit_ / 1024) + " KB limit for CSV lines");
    }
    ++line_;
    const std::size_t length = in_.eof() ? count : count - 1;  // without the '\n' read
    line.assign(buffer_.data(), length);
    if (line.find('\0') != std::string::npos) {
      throw InputError({path_.string(), line_, static_cast<int>(line.find('\0') + 1)}, "",
                       "NUL byte in a CSV line (not a text file?)");
    }
    return true;
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::vector<char> buffer_;
  std::size_t limit_;
  int line_ = 0;
};

}  // namespace

Trace read_trace_csv(const std::filesystem::path& path, const CsvLimits& limits) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError({path.string(), 0, 0}, "", "is a directory, expected a CSV file");
  }
  LineReader in(path, limits);
  if (!in.is_open()) throw InputError({path.string(), 0, 0}, "", "cannot open CSV file");
  std::string line;
  bool found = false;
  while (in.next(line)) {
    if (in.line_number() == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    if (!blank(line)) {
      found = true;
      break;
    }
  }
  if (!found) throw InputError({path.string(), in.line_number(), 0}, "", "CSV file has no header row");
  const int header_line = in.line_number();
  Trace trace(split_fields(line));
  for (std::size_t c = 0; c < trace.column_count(); ++c) {
    const std::string& name = trace.columns()[c];
    if (name.empty()) {
      throw InputError({path.string(), header_line, 0}, "",
                       "empty column name in header (column " + std::to_string(c + 1) + ")");
    }
    const auto first = static_cast<std::size_t>(trace.find_column(name));
    if (first != c) {
      throw InputError({path.string(), header_line, 0}, name,
                       "column name appears twice in the header (columns " + std::to_string(first + 1) +
                           " and " + std::to_string(c + 1) + ")");
    }
  }
  std::vector<double> row(trace.column_count());
  while (in.next(line)) {
    const int line_number = in.line_number();
    if (blank(line)) continue;
    if (trace.row_count() >= limits.max_rows) {
      throw InputError({path.string(), line_number, 0}, "",
                       "more than the limit of " + std::to_string(limits.max_rows) + " data rows");
    }
    const auto fields = split_fields(line);
    if (fields.size() != trace.column_count()) {
      throw InputError({path.string(), line_number, 0}, "",
                       "expected " + std::to_string(trace.column_count()) + " fields, found " +
                           std::to_string(fields.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const char* begin = fields[c].c_str();
      char* end = nullptr;
      errno = 0;
      row[c] = std::strtod(begin, &end);
      if (fields[c].empty() || end == begin || *end != '\0' ||
          (errno == ERANGE && std::isinf(row[c]))) {  // underflow to a subnormal is fine
        throw InputError({path.string(), line_number, static_cast<int>(c + 1)}, trace.columns()[c],
                         "expected a number, found '" + fields[c] + "'");
      }
    }
    trace.add_row(row, line_number);
  }
  return trace;
}

}  // namespace tss::io
