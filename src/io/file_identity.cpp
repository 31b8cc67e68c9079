#include "io/file_identity.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <optional>
#include <tuple>

#include "core/error.hpp"

namespace ngf::io {
namespace {

// What a path names: an existing file by (device, inode); one that does not exist yet by its resolved
// directory and name (a dangling symbolic link by where it points).
struct Identity {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string entry;  // resolved directory + "/" + name, when !exists
  bool operator==(const Identity& o) const {
    return exists == o.exists && (exists ? std::tie(dev, ino) == std::tie(o.dev, o.ino) : entry == o.entry);
  }
};

std::string dir_of(const std::string& p) {
  const auto s = p.find_last_of('/');
  if (s == std::string::npos) return ".";
  return s == 0 ? "/" : p.substr(0, s);
}
std::string name_of(const std::string& p) {
  const auto s = p.find_last_of('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}
std::optional<std::string> real(const std::string& p) {
  char buf[PATH_MAX];
  if (!::realpath(p.c_str(), buf)) return std::nullopt;
  return std::string(buf);
}

Identity identify(std::string path) {
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return id;
  }
  // not there (yet): follow a dangling link's chain to the entry a write would create
  for (int hops = 0; hops < 40 && ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode); ++hops) {
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(path.c_str(), buf, sizeof buf - 1);
    if (n <= 0) break;
    const std::string target(buf, static_cast<std::size_t>(n));
    path = target.front() == '/' ? target : dir_of(path) + "/" + target;
  }
  const auto dir = real(dir_of(path));
  id.entry = (dir ? *dir : dir_of(path)) + "/" + name_of(path);
  return id;
}

bool is_stream(const std::string& p) { return p == "-"; }
std::string quoted(const std::string& p) {
  return p == "standard output" || p == "standard input" ? p : "'" + p + "'";
}

}  // namespace

void refuse_outputs_onto_inputs(const RunFiles& files) {
  struct Named {
    std::string path;
    Identity id;
  };
  std::vector<Named> inputs, outputs;
  bool stdin_read = false;
  for (const auto& p : files.inputs) {
    if (!is_stream(p)) inputs.push_back({p, identify(p)});
    stdin_read = stdin_read || is_stream(p);
  }
  for (const auto& p : files.outputs)
    if (!p.empty() && !is_stream(p)) outputs.push_back({p, identify(p)});
  // an input, or another output, in such a directory with a name the run may write there
  for (const auto& d : files.output_dirs) {
    const auto dir = real(d.path);
    if (!dir) continue;  // not there yet: nothing in it to write over
    auto check = [&](const std::string& path, const char* what) {
      const auto r = real(path);
      const std::string where = r ? *r : (real(dir_of(path)).value_or(dir_of(path)) + "/" + name_of(path));
      if (dir_of(where) != *dir) return;
      const std::string n = name_of(where);
      for (const auto& e : d.endings)
        if (n.size() >= e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0)
          throw core::UsageError(std::string("the ") + what + " '" + path + "' is in the output directory '" + d.path +
                                 "', where files ending in " + e + " are written: refusing to write over it");
    };
    for (const auto& i : inputs) check(i.path, "input");
    for (const auto& o : outputs) check(o.path, "output");
  }
  // standard output, when it is a regular file (a shell redirection): a write there goes into that file
  bool stdout_written = false;
  for (const auto& p : files.outputs) stdout_written = stdout_written || is_stream(p);
  const auto stream = [](int fd) -> std::optional<Identity> {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    Identity id;
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return id;
  };
  if (const auto id = stdout_written ? stream(1) : std::nullopt) outputs.push_back({"standard output", *id});
  if (const auto id = stdin_read ? stream(0) : std::nullopt) inputs.push_back({"standard input", *id});
  for (const auto& o : outputs)
    for (const auto& i : inputs)
      if (o.id == i.id)
        throw core::UsageError("the output " + quoted(o.path) + " is the input " + quoted(i.path) +
                               ": refusing to write over an input");
  for (std::size_t a = 0; a < outputs.size(); ++a)
    for (std::size_t b = a + 1; b < outputs.size(); ++b)
      if (outputs[a].id == outputs[b].id)
        throw core::UsageError("the outputs " + quoted(outputs[a].path) + " and " + quoted(outputs[b].path) +
                               " are the same file: give each its own name");
}

}  // namespace ngf::io
