#include "io/table.hpp"
#include "io/metadata_keys.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.hpp"
#include "core/units.hpp"
#include "core/number.hpp"
#include "io/atomic_file.hpp"
#include "io/byte_source.hpp"

namespace ngf::io {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return s.substr(a, b - a);
}

// Line reader over a ByteSource.
class Lines {
 public:
  explicit Lines(ByteSource& src) : src_(src) {}
  bool next(std::string& line) {
    line.clear();
    for (;;) {
      if (pos_ == len_) {
        len_ = src_.read(buf_, sizeof buf_);
        pos_ = 0;
        if (len_ == 0) return !line.empty();
      }
      const char* start = buf_ + pos_;
      const void* nl = std::memchr(start, '\n', len_ - pos_);
      if (nl) {
        const std::size_t n = static_cast<const char*>(nl) - start;
        line.append(start, n);
        pos_ += n + 1;
        return true;
      }
      line.append(start, len_ - pos_);
      pos_ = len_;
      if (line.size() > (std::size_t(64) << 20))
        throw core::InputError(src_.name() + ": a line longer than 64 MiB: not a table");
    }
  }

 private:
  ByteSource& src_;
  char buf_[1 << 16];
  std::size_t pos_ = 0, len_ = 0;
};

}  // namespace

void require_format(const Table& t, const char* key, const char* tag, const std::string& kind) {
  const std::string* fmt = t.meta.find(key);
  if (!fmt) throw core::InputError(t.source + ": not " + kind + " (no " + key + " line)");
  if (*fmt != tag) throw core::InputError(t.source + ": " + key + " '" + *fmt + "', expected '" + tag + "'");
}

Column parse_column_label(const std::string& label) {
  const auto open = label.find('[');
  if (open == std::string::npos || label.back() != ']') return {label, ""};
  return {label.substr(0, open), label.substr(open + 1, label.size() - open - 2)};
}

int Table::find_column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return static_cast<int>(i);
  return -1;
}

const std::vector<double>& Table::column(const std::string& name) const {
  const int i = find_column(name);
  if (i < 0) throw core::InputError(source + ": no column '" + name + "' in the table header");
  return data[i];
}

std::string Table::where(std::size_t row) const {
  return core::at(source, row < row_line.size() ? row_line[row] : 0);
}

Table read_table(const std::string& path) {
  auto src = open_source(path);
  return read_table(*src);
}

Table read_table(ByteSource& src) {
  Table t;
  t.source = src.name();
  t.meta.source = t.source;
  Lines lines(src);
  std::string line;
  std::int64_t lineno = 0;
  bool have_header = false;
  while (lines.next(line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (have_header && !t.row_line.empty()) continue;  // trailing comments
      const std::string body = line.substr(1);
      if (body.find('\t') != std::string::npos && !body.empty() && body[0] != ' ') {
        // the column header: the last tab-separated '#' line before the data
        t.columns.clear();
        std::size_t a = 0;
        for (;;) {
          const auto b = body.find('\t', a);
          t.columns.push_back(parse_column_label(trim(body.substr(a, b == std::string::npos ? b : b - a))));
          if (b == std::string::npos) break;
          a = b + 1;
        }
        have_header = true;
        continue;
      }
      std::string key, value;
      if (parse_header_entry(body, key, value))
        t.meta.set(key, std::move(value));
      else
        t.comments.push_back(line);
      continue;
    }
    if (!have_header)
      throw core::InputError(core::at(t.source, lineno) +
                             ": data before the column header (expected a '#name[unit]<TAB>…' line)");
    if (t.data.empty()) t.data.assign(t.columns.size(), {});
    const char* p = line.data();
    const char* end = p + line.size();
    std::size_t c = 0;
    for (;;) {
      const char* tab = static_cast<const char*>(std::memchr(p, '\t', end - p));
      const char* fe = tab ? tab : end;
      if (c >= t.columns.size())
        throw core::InputError(core::at(t.source, lineno) + ": more than the header's " +
                               std::to_string(t.columns.size()) + " columns");
      double x = 0;
      if (core::scan_number(p, fe, x) != fe || p == fe)
        throw core::InputError(core::at(t.source, lineno) + ": column " + std::to_string(c + 1) + " (" +
                               t.columns[c].name + "): '" + std::string(p, fe) + "' is not a number");
      t.data[c].push_back(x);
      ++c;
      if (!tab) break;
      p = tab + 1;
    }
    if (c != t.columns.size())
      throw core::InputError(core::at(t.source, lineno) + ": " + std::to_string(c) + " columns, the header has " +
                             std::to_string(t.columns.size()));
    t.row_line.push_back(lineno);
  }
  if (!have_header) throw core::InputError(t.source + ": empty or not a table (no '#name[unit]<TAB>…' header line)");
  if (t.data.empty()) t.data.assign(t.columns.size(), {});
  return t;
}

void write_table(const std::string& path, const Table& t, const core::Provenance& provenance) {
  for (std::size_t c = 0; c < t.data.size(); ++c)
    for (std::size_t r = 0; r < t.data[c].size(); ++r)
      if (!std::isfinite(t.data[c][r]))  // a bug upstream: never write a silent NaN
        throw core::Error("internal: non-finite value in output column " + t.columns[c].name + ", row " +
                          std::to_string(r));
  std::string s = provenance.header();
  for (const auto& c : t.comments) s += (c.rfind("#", 0) == 0 ? c : "# " + c) + "\n";
  s += t.meta.lines();
  s += "#";
  const core::UnitSystem u = t.meta.unit_system();  // an lj or a 2-D run's columns are labelled in its units
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    s += (c ? "\t" : "") + t.columns[c].name;
    if (!t.columns[c].unit.empty()) s += "[" + core::unit_label(t.columns[c].unit, u) + "]";
  }
  s += "\n";
  const std::size_t rows = t.data.empty() ? 0 : t.data[0].size();
  char buf[32];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < t.data.size(); ++c) {
      auto res = std::to_chars(buf, buf + sizeof buf, t.data[c][r]);
      if (c) s += '\t';
      s.append(buf, res.ptr);
    }
    s += '\n';
  }
  write_text_output(path, s);
}

std::vector<std::string> tab_fields(const std::string& line) {
  std::vector<std::string> f;
  std::size_t a = 0;
  for (;;) {
    const auto b = line.find('\t', a);
    f.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return f;
}

namespace {
// each line of text (its '\r' dropped) with its number, from 1
template <class Fn>
void for_each_line(const std::string& text, Fn&& fn) {
  std::size_t a = 0, n = 0;
  while (a < text.size()) {
    std::size_t b = text.find('\n', a);
    if (b == std::string::npos) b = text.size();
    std::string line = text.substr(a, b - a);
    a = b + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    fn(++n, line);
  }
}
}  // namespace

std::vector<TextRow> read_tagged_rows(ByteSource& src, const char* key, const char* version, const std::string& what) {
  const std::string text = read_all(src, std::size_t{1} << 28, what);
  std::vector<TextRow> rows;
  bool tagged = false;
  std::size_t n = 0;
  auto fail = [&](const std::string& why) { throw core::InputError(src.name() + ":" + std::to_string(n) + ": " + why); };
  const std::string no_tag = "not " + what + " (no '# " + key + " = " + version + "' line first)";
  for_each_line(text, [&](std::size_t line_no, const std::string& line) {
    n = line_no;
    if (line.empty()) return;
    if (line[0] == '#') {
      std::string k, v;
      if (line.rfind("# ", 0) == 0 && parse_header_entry(std::string_view(line).substr(2), k, v) && k == key) {
        if (v != version) fail(std::string(key) + " '" + v + "', expected '" + version + "'");
        tagged = true;
      }
      return;
    }
    if (!tagged) fail(no_tag);
    rows.push_back({n, tab_fields(line)});
  });
  if (!tagged) fail(no_tag.substr(0, no_tag.find(" (")) + " (empty)");
  return rows;
}

std::vector<TextRow> read_text_rows(ByteSource& src, const std::string& what) {
  std::vector<TextRow> rows;
  for_each_line(read_all(src, std::size_t{1} << 28, what), [&](std::size_t n, const std::string& line) {
    if (!line.empty() && line[0] != '#') rows.push_back({n, tab_fields(line)});
  });
  return rows;
}

}  // namespace ngf::io
