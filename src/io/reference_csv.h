// Numeric CSV tables: the samples of a from-file reference (scenario `type: csv`) and, through
// io/trace_csv.h, traces read back by tests and tools.
//
// Format: optional comment lines starting with '#' (and blank lines) before the header; one
// header row of unique, non-empty column names; then rows of exactly as many comma-separated
// numbers. Whitespace around cells is ignored; '\r\n' line ends and a leading UTF-8 byte-order
// mark are accepted; a header separated by ';' or tabs is rejected as such.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "src/controllers/reference.h"

namespace ninatune::io {

struct NumericCsv {
  std::string source;                     // file name, for messages
  std::vector<std::string> columns;       // header, in file order
  std::vector<std::vector<double>> data;  // data[column][row]
  std::vector<int> row_lines;             // 1-based file line of each row

  // Index of `name` in `columns`, or -1.
  int ColumnIndex(const std::string& name) const;
  // The column `name`; a missing column is a core::InputError naming the file and the column,
  // one that exists but was not kept (ParseNumericCsv's `keep`) a std::logic_error.
  const std::vector<double>& Column(const std::string& name) const;
  std::size_t num_rows() const { return row_lines.size(); }
};

// Reads a numeric CSV file. Throws core::InputError naming the file, the line and the column.
// Cells must be finite unless `allow_non_finite` (then nan, inf, -inf are read as such).
NumericCsv ReadNumericCsv(const std::string& path, bool allow_non_finite = false);
// Same, from text; `source_name` stands for the file name in messages. With `keep`, only the
// columns it names are stored in `data` (the others' entries stay empty; their cells are
// still checked to be numbers), so the memory follows the columns used, not the width of the
// file (an experiment log of 20,000 columns of which the model reads five).
NumericCsv ParseNumericCsv(const std::string& text, const std::string& source_name,
                           bool allow_non_finite = false,
                           const std::optional<std::vector<std::string>>& keep = std::nullopt);

// `text` without a leading UTF-8 byte-order mark (EF BB BF), if it has one.
std::string_view StripUtf8Bom(std::string_view text);

// A reference table from the columns `t` (s, strictly increasing, at least two rows) and
// `column` (rad) of the CSV file `path`; other columns are ignored.
controllers::TableReference ReadReferenceCsv(const std::string& path, const std::string& column);

}  // namespace ninatune::io
