#pragma once
// What every tool's main shares: --version, provenance, "ngf-<tool>: message" errors and progress.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <algorithm>
#include <map>
#include <vector>
#include <optional>
#include <array>
#include <string>

#include "core/error.hpp"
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
    case core::Remedy::give_solid_density: return "; give --rho-s";
    case core::Remedy::give_time_step: return "; give --dt or --meta";
    case core::Remedy::give_wall_types:
      return "; set the wall types with --wall-types, --bottom-wall-types/--top-wall-types or --meta, or use --origin box";
    case core::Remedy::give_stress_columns: return "; name them with --stress-columns, or use --no-stress";
    case core::Remedy::give_binary_columns: return "; give them with --binary-columns";
    case core::Remedy::fewer_block_frames: return "; give a smaller --block-frames";
    case core::Remedy::other_solver: return "; try --method transient or a finer grid (--refine)";
    case core::Remedy::rebin_with_velocity_square: return "; rerun ngf-bin, or use --mean-velocity interpolated";
  }
  return "";
}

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
// --grain-size, declared once for the tools that take it: the d in I and g d/dv (io::GrainSize).
inline const std::map<std::string, io::GrainSize> grain_size_names{{"flow", io::GrainSize::flow}, {"layer", io::GrainSize::layer}};
template <class T>
CLI::Option* add_grain_size(CLI::App& app, T& target, const std::string& what) {
  return app.add_option("--grain-size", target, what)->transform(CLI::CheckedTransformer(grain_size_names, CLI::ignore_case));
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

// "a,b,c" -> N finite numbers (CLI11 would take a vector option's next argument, a file, as well).
template <std::size_t N>
CLI::Option* add_numbers(CLI::App& app, const std::string& name, std::optional<std::array<double, N>>& target,
                         const std::string& what) {
  auto parse = [](const std::string& text, std::array<double, N>& v) {
    const auto words = io::parse_word_list(text);
    if (words.size() != N) return false;
    for (std::size_t i = 0; i < N; ++i) {
      const auto x = core::to_number(words[i]);
      if (!x) return false;
      v[i] = *x;
    }
    return true;
  };
  return app
      .add_option_function<std::string>(
          name,
          [&target, parse](const std::string& text) {
            std::array<double, N> v{};
            parse(text, v);
            target = v;
          },
          what)
      ->check(CLI::Validator(
          [parse](std::string& text) {
            std::array<double, N> v{};
            return parse(text, v) ? std::string() : "expected " + std::to_string(N) + " numbers a,b,...";
          },
          "N1,N2,..."));
}

// One of a few named values, parsed into its enum here (a usage error names the choices).
template <class E>
CLI::Option* add_choice(CLI::App& app, const std::string& name, E& target,
                        const std::vector<std::pair<std::string, E>>& names, const std::string& what) {
  std::vector<std::string> keys;
  std::string dflt;
  for (const auto& [k, v] : names) {
    keys.push_back(k);
    if (v == target && dflt.empty()) dflt = k;
  }
  return app
      .add_option_function<std::string>(
          name,
          [&target, names](const std::string& t) {
            for (const auto& [k, v] : names)
              if (k == t) target = v;
          },
          what)
      ->check(CLI::IsMember(keys))
      ->default_str(dflt);
}

// "a,b" -> words, each one of allowed; one argument (a vector option would take the next file too).
inline CLI::Option* add_word_list(CLI::App& app, const std::string& name, std::vector<std::string>& target,
                                  const std::vector<std::string>& allowed, const std::string& what) {
  return app
      .add_option_function<std::string>(
          name, [&target](const std::string& text) { target = io::parse_word_list(text); }, what)
      ->check(CLI::Validator(
          [allowed](std::string& text) {
            const auto words = io::parse_word_list(text);
            if (words.empty()) return std::string("expected a comma-separated list");
            for (const auto& w : words)
              if (std::find(allowed.begin(), allowed.end(), w) == allowed.end()) {
                std::string list;
                for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
                return "'" + w + "' is not one of " + list;
              }
            return std::string();
          },
          "LIST"));
}

// A list of integers, "2,3" or "2 3", checked when the options are parsed (a usage error: exit 2).
inline CLI::Validator integer_list() {
  return CLI::Validator(
      [](std::string& s) {
        try {
          io::parse_int_list(s, "");
          return std::string();
        } catch (const core::InputError&) {
          return "expected a list of integers, found '" + s + "'";
        }
      },
      "LIST");
}

// Clears the progress line, if the printer wrote one (its first comes after a second).
inline void progress_done(bool quiet) {
  if (!quiet && ::isatty(2)) std::fprintf(stderr, "\r\033[K");
}

}  // namespace ngf::apps
