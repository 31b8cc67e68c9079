#include "core/provenance.hpp"

#include "core/version.hpp"

namespace ngf::core {

std::string shell_quote(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+@%") ==
                          std::string::npos)
    return arg;
  std::string out = "'";
  for (char c : arg) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

Provenance make_provenance(const std::string& tool, int argc, const char* const* argv) {
  Provenance p{tool, {}};
  for (int i = 0; i < argc; ++i) {
    if (i) p.command_line += ' ';
    p.command_line += shell_quote(argv[i]);
  }
  return p;
}

std::string Provenance::header() const {
  return "# " + tool + " " + version + "\n# command: " + command_line + "\n";
}

}  // namespace ngf::core
