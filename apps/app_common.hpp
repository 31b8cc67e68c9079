#pragma once
// What every tool's main shares: --version, provenance, "ngf-<tool>: message" errors and progress.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <string>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/header.hpp"
#include "io/profile_format.hpp"

namespace ngf::apps {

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
    // a bad option value the library found (a CLI11 check would have caught it here): exit 2 as well
    std::fprintf(stderr, "%s%s: %s (see %s --help)\n", ::isatty(2) ? "\r\033[K" : "", tool, e.what(), tool);
    return 2;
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
