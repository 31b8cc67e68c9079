#pragma once
// The project's text tables: TSV with '#' lines on top — provenance, "# key = value" metadata, and a
// column header "#name[unit]\tname[unit]...". Read from a file or "-" (stdin), plain, .gz or .zst.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/provenance.hpp"
#include "io/byte_source.hpp"
#include "io/header.hpp"

namespace ngf::io {

struct Column {
  std::string name, unit;
};

class Table {
 public:
  std::string source;                                      // file name for messages ("<stdin>" for -)
  std::vector<std::string> comments;                       // '#' lines that are neither metadata nor header
  Header meta;                                             // "# key = value" lines, in file order
  std::vector<Column> columns;
  std::vector<std::vector<double>> data;                   // column-major
  std::vector<std::int64_t> row_line;                      // input line of each row

  std::size_t rows() const { return row_line.size(); }
  int find_column(const std::string& name) const;          // -1 if absent
  // Throws InputError "file: no column 'name' (…)".
  const std::vector<double>& column(const std::string& name) const;
  std::string where(std::size_t row) const;                    // "file:line"
};

// Parses a table ("-": stdin). Throws InputError naming file and line on malformed rows.
Table read_table(const std::string& path);
Table read_table(ByteSource& src);

// Writes a table: provenance, comments, metadata, the column header, rows (shortest round-trip
// numbers). path "-": stdout; a file appears only when complete (temporary file + rename).
void write_table(const std::string& path, const Table& t, const core::Provenance& provenance);

// A format's owner checks that t is its format: the metadata line key must read tag. Throws InputError
// "file: not KIND (no KEY line)" or "file: KEY 'x', expected 'TAG'".
void require_format(const Table& t, const char* key, const char* tag, const std::string& kind);

// A line's tab-separated fields, empty ones kept ("a\t\tb" -> a, "", b): the small text formats that are
// not numeric tables (a study's plan, a chain's ledger, stopping tests) split their lines here.
std::vector<std::string> tab_fields(const std::string& line);
// The data lines of such a file ('#' lines and empty ones left out), each with its line number.
struct TextRow {
  std::size_t line = 0;
  std::vector<std::string> fields;
};
std::vector<TextRow> read_text_rows(ByteSource& src, const std::string& what);
// The rows of a file whose format a "# KEY = VERSION" line names before its first row (the studies' plans).
// Throws InputError naming the file and line of a row before that line, of another version, or for a file
// without it (what: "a study plan").
std::vector<TextRow> read_tagged_rows(ByteSource& src, const char* key, const char* version, const std::string& what);

// "name[unit]" -> {name, unit}; no brackets: unit "".
Column parse_column_label(const std::string& label);

}  // namespace ngf::io
