#pragma once
// Running another program without a shell: an argument vector (no quoting), a working directory, its
// stdout and stderr appended to a log file.
#include <string>
#include <vector>

namespace ngf::core {

// Runs argv[0] (looked up in PATH) with argv in directory cwd, stdout and stderr to log_path (relative to the caller's directory); returns
// its exit status (127 when it could not be started, 128 + N when killed by signal N).
int run_program(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path);

// What a study ran on, for its report: 'N cores of "CPU MODEL" with M GiB' (from /proc; "unknown" parts
// where it cannot be read).
std::string machine_description();
// Today's date in UTC, YYYY-MM-DD.
std::string utc_date();

}  // namespace ngf::core
