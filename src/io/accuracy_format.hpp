#pragma once
// ngf-accuracy's table: a row per quantity (a profile column, or a law: mu_law, F_law) with its noise and,
// against a reference run, its difference from it. The format's one owner: ngf-accuracy writes its rows
// here and the accuracy study reads them back by quantity, never by column name or number.
#include <cstddef>
#include <string>
#include <vector>

namespace ngf::io {

inline constexpr const char* accuracy_mu_law = "mu_law";  // ln(mu/mu(I)) over the unflagged layers
inline constexpr const char* accuracy_F_law = "F_law";    // ln((g d/dv)/F(Phi))

struct AccuracyRow {
  std::string quantity;  // a column name, or mu_law / F_law
  std::size_t layers = 0;
  double relative_se_median = 0;   // median over layers of se/|x| (law rows: se of the log residual)
  double value = 0, value_se = 0;  // law rows: mean log residual, and its error (fully correlated layers)
  // against the reference (NaN without one): field rows relative to |ref|, law rows the shift in the mean log residual
  double bias = 0, bias_se = 0, rms_difference = 0, max_difference = 0, rms_z = 0;
};

// The column header line and a row each ("NA" for a figure that is not a number).
std::string accuracy_columns_line();
std::string accuracy_row_line(const AccuracyRow& r);

struct AccuracyTable {
  std::string source;
  std::vector<AccuracyRow> rows;
  const AccuracyRow* find(const std::string& quantity) const;  // nullptr when absent
  const AccuracyRow& at(const std::string& quantity) const;    // InputError naming the file when absent
};
// Throws InputError naming the file and line of a row that is not one of the above.
AccuracyTable read_accuracy_table(const std::string& path);

}  // namespace ngf::io
