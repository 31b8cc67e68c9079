#pragma once
// What every tool's main shares: --version, provenance, "ngf-<tool>: message" errors and progress.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>

#include "analysis/frame_loop.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"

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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", tool, e.what());
    return 1;
  }
}

inline std::function<void(const analysis::Progress&)> progress_printer(const char* tool, bool quiet) {
  if (quiet || !::isatty(2)) return {};
  return [tool](const analysis::Progress& p) {
    if (p.frames % 10 == 0) std::fprintf(stderr, "\r%s: %lld frames", tool, static_cast<long long>(p.frames));
  };
}
inline void progress_done(bool quiet) {
  if (!quiet && ::isatty(2)) std::fprintf(stderr, "\n");
}

}  // namespace ngf::apps
