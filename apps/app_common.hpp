#pragma once
// What every tool's main shares: --version, provenance, "ngf-<tool>: message" errors and progress.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <limits>
#include <type_traits>
#include <algorithm>
#include <vector>
#include <optional>
#include <array>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"
#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/header.hpp"
#include "io/profile_format.hpp"

namespace ngf::apps {

// What the user can do, in this project's options (the library names the remedy, not the flag).
inline std::string remedy_hint(core::Remedy r) {
  switch (r) {
    case core::Remedy::none: return "";
    case core::Remedy::give_grain_diameter: return "; give --d";
    case core::Remedy::give_f_start: return "; give --f-start F0,PHI_STAR,W,C";
    case core::Remedy::give_dimension: return "; give --dimension 2 or 3";
    case core::Remedy::give_solid_density: return "; give --rho-s";
    case core::Remedy::give_time_step: return "; give --dt or --meta";
    case core::Remedy::give_wall_types:
      return "; set the wall types with --wall-types, --bottom-wall-types/--top-wall-types or --meta, or use --origin box";
    case core::Remedy::give_cylinder_walls:
      return "; give the inner cylinder's types with --bottom-wall-types and the outer's with --top-wall-types, or check --cylinder";
    case core::Remedy::give_stress_columns: return "; name them with --stress-columns, or use --no-stress";
    case core::Remedy::give_binary_columns: return "; give them with --binary-columns";
    case core::Remedy::fewer_block_frames: return "; give a smaller --block-frames";
    case core::Remedy::other_solver: return "; try --method transient or a finer grid (--refine)";
    case core::Remedy::newton_solver: return "; use --method newton";
    case core::Remedy::allow_gaps: return "; give the missing part, or --allow-gaps to average across the gap";
    case core::Remedy::rebin_with_velocity_square: return "; rerun ngf-bin, or use --mean-velocity interpolated";
    case core::Remedy::drop_or_trust_density:
      return "; drop --rho-s (the masses give it), or give --trust rho-s if the dump's masses are not the grains' own";
    case core::Remedy::drop_or_trust_diameter:
      return "; drop --d (the diameters give it), or give --trust d if the dump's diameters are not the grains' own";
    case core::Remedy::drop_or_trust_time_step:
      return "; drop --dt (ITEM: TIME gives the times), or give --trust dt if the dump's times are not the run's";
    case core::Remedy::check_metadata: return "; is --meta the metadata of this run? (--trust rho-s, d or dt keeps its value)";
    case core::Remedy::give_units: return "; give --units lj, or --units si if the numbers are SI";
    case core::Remedy::drop_or_trust_given_d: return "; drop --d (the input carries it), or give --trust d to analyse with yours";
    case core::Remedy::drop_or_trust_given_rho_s: return "; drop --rho-s (the input carries it), or give --trust rho-s to analyse with yours";
    case core::Remedy::drop_or_trust_given_gravity:
      return "; drop --gravity (the input carries it), or give --trust gravity to check the balance with yours";
    case core::Remedy::drop_or_trust_given_wall_pressure:
      return "; drop --wall-pressure (the input carries it), or give --trust wall-pressure to check the balance with yours";
  }
  return "";
}

// T, or the T of a std::optional<T>: what an option's value is (an optional target is "unset" by default).
template <class T>
struct ValueOf {
  using type = T;
};
template <class T>
struct ValueOf<std::optional<T>> {
  using type = T;
};
template <class T>
using value_of_t = typename ValueOf<T>::type;

// Parses the options declared on app, then runs action(provenance); every error ends here as one
// line "tool: message" and a non-zero exit (2 for bad options, 1 for everything else).
template <class Action>
int run_tool(CLI::App& app, const char* tool, int argc, char** argv, Action&& action) {
  app.name(tool);
  app.set_version_flag("-V,--version", std::string(tool) + " " + core::version);
  const core::Provenance prov = core::make_provenance(tool, argc, argv);
  io::install_cleanup_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", tool, e.what(), tool);
    return 2;
  }
  try {
    action(prov);
    return 0;
  } catch (const core::UsageError& e) {
    // options that contradict each other or the data (CLI11 checks each alone): exit 2 as well
    std::fprintf(stderr, "%s%s: %s%s (see %s --help)\n", ::isatty(2) ? "\r\033[K" : "", tool, e.what(),
                 remedy_hint(e.remedy()).c_str(), tool);
    return 2;
  } catch (const core::Error& e) {
    std::fprintf(stderr, "%s%s: %s%s\n", ::isatty(2) ? "\r\033[K" : "", tool, e.what(), remedy_hint(e.remedy()).c_str());
    return 1;
  } catch (const std::exception& e) {
    // on a terminal, the error replaces a progress line instead of running on after it
    std::fprintf(stderr, "%s%s: %s\n", ::isatty(2) ? "\r\033[K" : "", tool, e.what());
    return 1;
  }
}

// A progress line on stderr when it is a terminal (not with --quiet): fraction of the input read, rate,
// time left; rewritten in place about four times a second, from one second on (a job that ends sooner
// prints none).
inline std::function<void(const core::Progress&)> progress_printer(const char* tool, bool quiet) {
  if (quiet || !::isatty(2)) return {};
  const auto start = std::chrono::steady_clock::now();
  auto last = start + std::chrono::milliseconds(750);
  return [tool, start, last](const core::Progress& p) mutable {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(250)) return;
    last = now;
    const std::string line = core::progress_line(p, std::chrono::duration<double>(now - start).count());
    std::fprintf(stderr, "\r%s: %s\033[K", tool, line.c_str());
  };
}
// The options every tool shares, declared once (GROMACS runnercommon, samtools' global options):
// -o/--output (what: the output's kind, e.g. "profile TSV"), -q/--quiet (what it silences) and
// --params (ngf-fit's parameter file).
inline CLI::Option* add_output(CLI::App& app, std::string& target, const std::string& what) {
  return app.add_option("-o,--output", target, what + " (- for stdout)")->capture_default_str();
}
inline CLI::Option* add_quiet(CLI::App& app, bool& target, const std::string& what) {
  return app.add_flag("-q,--quiet", target, what);
}
inline CLI::Option* add_params(CLI::App& app, std::string& target, const std::string& what) {
  return app.add_option("--params", target, "ngf-fit's parameter file" + (what.empty() ? "" : ": " + what));
}

// An option whose argument parse turns into a value, once, when the options are read (no check that
// parses and a second parse that stores): parse(text, why) returns the value, or std::nullopt with why
// (preset to expected) saying what was wrong; store(value) keeps it. A refusal is a usage error (exit
// 2): "NAME: why". form is the argument's shape in --help.
template <class Parse, class Store>
CLI::Option* add_parsed(CLI::App& app, const std::string& name, const std::string& form, const std::string& expected,
                        Parse parse, Store store, const std::string& what) {
  const std::string shown = name.substr(name.rfind(',') + 1);  // "-j,--threads" -> "--threads"
  return app
      .add_option_function<std::string>(
          name,
          [shown, expected, parse, store](const std::string& text) {
            std::string why = expected;
            auto v = parse(text, why);
            if (!v) throw CLI::ValidationError(shown, why);
            store(std::move(*v));
          },
          what)
      ->type_name(form);
}

// The sign a number option must have.
enum class Sign { any, positive, nonnegative };
// A number option read by the one number rule (core::to_number / to_integer: the whole argument,
// finite, decimal), of the given sign; CLI11's own conversion would take nan, inf and hex (0x10). T is a
// floating or integer type or std::optional of one. The default is shown in --help when it is a value the
// option could be given (a sentinel such as 0 for "from the metadata" is not).
template <class T>
CLI::Option* add_number(CLI::App& app, const std::string& name, T& target, const std::string& what, Sign sign = Sign::any) {
  using V = value_of_t<T>;
  static_assert(std::is_arithmetic_v<V>, "add_number: a number, or an optional number");
  constexpr bool integral = std::is_integral_v<V>;
  const char* sign_word = sign == Sign::positive ? "positive " : sign == Sign::nonnegative ? "non-negative " : "";
  const std::string kind = std::string(sign_word) + (integral ? "integer" : "number");
  auto parse = [sign, kind](const std::string& text, std::string& why) -> std::optional<V> {
    std::optional<V> v;
    if constexpr (integral) {
      const auto x = core::to_integer<long long>(text);
      if (x && *x >= static_cast<long long>(std::numeric_limits<V>::min()) &&
          static_cast<unsigned long long>(*x) <= static_cast<unsigned long long>(std::numeric_limits<V>::max()) &&
          !(std::is_unsigned_v<V> && *x < 0))
        v = static_cast<V>(*x);
    } else if (const auto x = core::to_number(text)) {
      v = static_cast<V>(*x);
    }
    if (v && ((sign == Sign::positive && !(*v > 0)) || (sign == Sign::nonnegative && *v < 0))) v.reset();
    if (!v) why = "expected a " + kind + ", found '" + text + "'";
    return v;
  };
  const std::string form = std::string(integral ? "INT" : "FLOAT") +
                           (sign == Sign::positive ? ":POSITIVE" : sign == Sign::nonnegative ? ":NONNEGATIVE" : "");
  auto* opt = add_parsed(app, name, form, "", parse, [&target](V v) { target = v; }, what);
  if constexpr (!std::is_same_v<T, std::optional<V>>) {
    std::string why;
    const std::string dflt = integral ? std::to_string(target) : core::shortest(static_cast<double>(target));
    if (parse(dflt, why)) opt->default_str(dflt);
  }
  return opt;
}

// "a,b,c" -> N finite numbers, or nullopt.
template <std::size_t N>
std::optional<std::array<double, N>> numbers_of(const std::string& text) {
  const auto words = io::parse_word_list(text);
  if (words.size() != N) return std::nullopt;
  std::array<double, N> v{};
  for (std::size_t i = 0; i < N; ++i) {
    const auto x = core::to_number(words[i]);
    if (!x) return std::nullopt;
    v[i] = *x;
  }
  return v;
}
// "a,b,c" -> N finite numbers, as one argument (CLI11 would take a vector option's next argument, a
// file, as well).
template <std::size_t N>
CLI::Option* add_numbers(CLI::App& app, const std::string& name, std::optional<std::array<double, N>>& target,
                         const std::string& what) {
  return add_parsed(
      app, name, "N1,N2,...", "expected " + std::to_string(N) + " numbers a,b,...",
      [](const std::string& text, std::string&) { return numbers_of<N>(text); },
      [&target](const std::array<double, N>& v) { target = v; }, what);
}

// One of a few named values, parsed into its enum here (a usage error names the choices). target is
// E, or std::optional<E> (no default shown: unset means "as the input says").
template <class T>
CLI::Option* add_choice(CLI::App& app, const std::string& name, T& target,
                        const std::vector<std::pair<std::string, value_of_t<T>>>& names, const std::string& what) {
  using E = value_of_t<T>;
  std::string choices, dflt;
  for (const auto& [k, v] : names) {
    choices += (choices.empty() ? "" : ", ") + k;
    if constexpr (std::is_same_v<T, E>)
      if (v == target && dflt.empty()) dflt = k;
  }
  std::string form;
  for (const auto& [k, v] : names) form += (form.empty() ? "" : "|") + k;
  auto* opt = add_parsed(
      app, name, form, "expected one of " + choices,
      [names, choices](const std::string& text, std::string& why) -> std::optional<E> {
        for (const auto& [k, v] : names)
          if (k == text) return v;
        why = "'" + text + "' is not one of " + choices;
        return std::nullopt;
      },
      [&target](E v) { target = v; }, what);
  if (!dflt.empty()) opt->default_str(dflt);
  return opt;
}

// --grain-size, declared once for the tools that take it: the d in I and g d/dv (io::GrainSize).
template <class T>
CLI::Option* add_grain_size(CLI::App& app, T& target, const std::string& what) {
  return add_choice(app, "--grain-size", target,
                    {{"paper", io::GrainSize::paper}, {"flow", io::GrainSize::flow}, {"layer", io::GrainSize::layer}}, what);
}

// "a,b" -> words, each one of allowed (empty: any word); one argument (a vector option would take the
// next file too).
inline CLI::Option* add_word_list(CLI::App& app, const std::string& name, std::vector<std::string>& target,
                                  const std::vector<std::string>& allowed, const std::string& what) {
  return add_parsed(
      app, name, "LIST", "expected a comma-separated list",
      [allowed](const std::string& text, std::string& why) -> std::optional<std::vector<std::string>> {
        auto words = io::parse_word_list(text);
        if (words.empty()) return std::nullopt;
        for (const auto& w : words)
          if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), w) == allowed.end()) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            why = "'" + w + "' is not one of " + list;
            return std::nullopt;
          }
        return words;
      },
      [&target](std::vector<std::string> w) { target = std::move(w); }, what);
}

// A list of integers, "2,3" or "2 3".
inline CLI::Option* add_integer_list(CLI::App& app, const std::string& name, std::vector<int>& target,
                                     const std::string& what) {
  return add_parsed(
      app, name, "LIST", "",
      [](const std::string& text, std::string& why) -> std::optional<std::vector<int>> {
        try {
          return io::parse_int_list(text, "");
        } catch (const core::InputError&) {
          why = "expected a list of integers, found '" + text + "'";
          return std::nullopt;
        }
      },
      [&target](std::vector<int> v) { target = std::move(v); }, what);
}

// A list of numbers, "20.7,21,22" (each by the one number rule).
inline CLI::Option* add_number_list(CLI::App& app, const std::string& name, std::vector<double>& target,
                                    const std::string& what) {
  return add_parsed(
      app, name, "LIST", "",
      [](const std::string& text, std::string& why) -> std::optional<std::vector<double>> {
        std::vector<double> out;
        for (const auto& w : io::parse_word_list(text)) {
          const auto x = core::to_number(w);
          if (!x) {
            why = "expected a comma-separated list of numbers, found '" + text + "'";
            return std::nullopt;
          }
          out.push_back(*x);
        }
        if (out.empty()) why = "expected a comma-separated list of numbers, found '" + text + "'";
        return out.empty() ? std::nullopt : std::optional<std::vector<double>>(out);
      },
      [&target](std::vector<double> v) { target = std::move(v); }, what);
}

// Clears the progress line, if the printer wrote one (its first comes after a second).
inline void progress_done(bool quiet) {
  if (!quiet && ::isatty(2)) std::fprintf(stderr, "\r\033[K");
}

}  // namespace ngf::apps
