#include "core/given.hpp"

#include <cmath>

#include "core/format.hpp"

namespace ngf::core {

namespace {
std::string num(double x) { return format("%.6g", x); }
}  // namespace

std::string given_label(Given given, const GivenCheck& check) { return given == Given::option ? check.option_label : "the metadata's"; }

CheckedValue check_given(double value, Given given, std::optional<double> data, bool trusted, const GivenCheck& check) {
  const std::string label = given_label(given, check);
  if (!data) return {value, label + " (" + num(value) + "; the data do not carry it)"};
  if (std::abs(value - *data) <= check.tolerance * std::abs(*data))  // a zero agrees only with a zero
    return {value, label + " (" + num(value) + "; agrees with " + check.data_what + ", " + num(*data) + ")"};
  if (trusted) return {value, label + " (" + num(value) + "; trusted over " + check.data_what + ", " + num(*data) + ")"};
  const std::string msg = check.where + ": " + check.what + (given == Given::metadata ? " in " + check.meta_file : std::string(" given")) + ", " +
                          num(value) + ", contradicts " + check.data_what + ", " + num(*data);
  if (given == Given::option) throw UsageError(msg, check.remedy);
  throw InputError(msg, Remedy::check_metadata);
}

}  // namespace ngf::core
