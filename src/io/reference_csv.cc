#include "src/io/reference_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

#include "src/core/input_error.h"
#include "src/io/text_file.h"

namespace ninatune::io {
namespace {

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    cells.push_back(
        Trim(line.substr(begin, comma == std::string_view::npos ? comma : comma - begin)));
    if (comma == std::string_view::npos) return cells;
    begin = comma + 1;
  }
}

std::optional<double> ParseCell(std::string_view cell) {
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

}  // namespace

std::string_view StripUtf8Bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  return text;
}

int NumericCsv::ColumnIndex(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

const std::vector<double>& NumericCsv::Column(const std::string& name) const {
  const int index = ColumnIndex(name);
  if (index < 0) {
    std::string have;
    for (const std::string& c : columns) have += (have.empty() ? "" : ", ") + c;
    throw core::InputError(source, 1, name,
                           fmt::format("missing column '{}'; the file has: {}", name, have));
  }
  const std::vector<double>& column = data[static_cast<std::size_t>(index)];
  // A column the parse was told not to keep (ParseNumericCsv's `keep`) has no data: reading it
  // is the caller's error, not an empty column.
  if (column.size() != num_rows()) {
    throw std::logic_error(fmt::format("{}: column '{}' was not kept when the file was read "
                                       "({} rows, {} stored)",
                                       source, name, num_rows(), column.size()));
  }
  return column;
}

NumericCsv ParseNumericCsv(const std::string& text, const std::string& source_name,
                           bool allow_non_finite,
                           const std::optional<std::vector<std::string>>& keep) {
  NumericCsv table;
  table.source = source_name;
  // CR-only line endings (classic Mac OS) are refused by name rather than read: every line
  // would be one, and a file whose first line is a comment read as empty.
  if (const std::size_t end = text.find_first_of("\r\n");
      end != std::string::npos && text[end] == '\r' &&
      (end + 1 == text.size() || text[end + 1] != '\n')) {
    throw core::InputError(source_name, 1, "",
                           "the file uses CR-only line endings (classic Mac OS); expected LF "
                           "or CRLF (convert it, e.g. tr '\\r' '\\n' < in.csv > out.csv)");
  }
  // A UTF-8 byte-order mark (spreadsheet exports write one) is not part of the first line.
  // The lines are views into the text: no copy of a file that may be large.
  const std::string_view body = StripUtf8Bom(text);
  std::vector<char> stored;  // per column: kept in `data`
  int line_number = 0;
  bool have_header = false;
  for (std::size_t begin = 0; begin < body.size();) {
    std::size_t end = body.find('\n', begin);
    if (end == std::string_view::npos) end = body.size();
    const std::string_view line = Trim(body.substr(begin, end - begin));
    begin = end + 1;
    ++line_number;
    if (!have_header) {
      if (line.empty() || line.front() == '#') continue;
      // A header without commas but with semicolons or tabs is another delimiter, not one
      // column named "t;q_load;...": say so instead of failing on the first row.
      if (line.find(',') == std::string_view::npos) {
        for (const auto& [delimiter, name] : {std::pair<char, const char*>{';', "semicolons"},
                                              std::pair<char, const char*>{'\t', "tabs"}}) {
          if (line.find(delimiter) != std::string_view::npos) {
            throw core::InputError(
                source_name, line_number, "",
                fmt::format("the header '{}' is separated by {}; expected comma-separated "
                            "columns (export the file as CSV with ',' and '.' for decimals)",
                            line, name));
          }
        }
      }
      std::set<std::string> seen;
      for (const std::string_view cell : SplitCells(line)) {
        const std::string name(cell);
        if (name.empty()) {
          throw core::InputError(
              source_name, line_number, "",
              fmt::format("empty column name in the header (column {})", table.columns.size() + 1));
        }
        if (!seen.insert(name).second) {
          throw core::InputError(source_name, line_number, name, "duplicate column name");
        }
        table.columns.push_back(name);
      }
      table.data.resize(table.columns.size());
      for (const std::string& name : table.columns) {
        stored.push_back(!keep || std::find(keep->begin(), keep->end(), name) != keep->end());
      }
      have_header = true;
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string_view> cells = SplitCells(line);
    if (cells.size() != table.columns.size()) {
      throw core::InputError(source_name, line_number, "",
                             fmt::format("expected {} comma-separated values (one per column), "
                                         "found {}",
                                         table.columns.size(), cells.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::optional<double> value = ParseCell(cells[c]);
      if (!value || (!allow_non_finite && !std::isfinite(*value))) {
        throw core::InputError(source_name, line_number, table.columns[c],
                               fmt::format("expected a {}number, found '{}'",
                                           allow_non_finite ? "" : "finite ", cells[c]));
      }
      if (stored[c]) table.data[c].push_back(*value);
    }
    table.row_lines.push_back(line_number);
  }
  if (!have_header) {
    throw core::InputError(source_name, 0, "", "the file is empty (expected a CSV header row)");
  }
  return table;
}

NumericCsv ReadNumericCsv(const std::string& path, bool allow_non_finite) {
  return ParseNumericCsv(ReadTextFile(path), path, allow_non_finite);
}

controllers::TableReference ReadReferenceCsv(const std::string& path, const std::string& column) {
  const NumericCsv table = ReadNumericCsv(path);
  controllers::TableReference reference;
  reference.source = path;
  reference.time = table.Column("t");
  reference.value = table.Column(column);
  if (reference.time.size() < 2) {
    throw core::InputError(
        path, 0, "t",
        fmt::format("a reference table needs at least two rows, found {}", reference.time.size()));
  }
  for (std::size_t k = 1; k < reference.time.size(); ++k) {
    if (!(reference.time[k] > reference.time[k - 1])) {
      throw core::InputError(path, table.row_lines[k], "t",
                             fmt::format("time must be strictly increasing: {} follows {}",
                                         reference.time[k], reference.time[k - 1]));
    }
  }
  return reference;
}

}  // namespace ninatune::io
