#pragma once
// Flow metadata files written by lammps-inputs/in.flow: "key = value" lines, '#' comments.
#include <map>
#include <string>
#include <vector>

namespace ngf::io {

class Metadata {
 public:
  static Metadata read(const std::string& path);
  bool has(const std::string& key) const { return entries_.count(key) != 0; }
  const std::string& text(const std::string& key) const;  // throws InputError naming the file
  double number(const std::string& key) const;
  std::vector<int> integers(const std::string& key) const;  // "2 3" or "2,3"
  const std::map<std::string, std::string>& entries() const { return entries_; }

 private:
  std::string path_;
  std::map<std::string, std::string> entries_;
};

// "2,3" or "2 3" -> {2, 3}; what names the option or key in the error.
std::vector<int> parse_int_list(const std::string& s, const std::string& what);
// "id type z" or "id,type,z" -> words.
std::vector<std::string> parse_word_list(const std::string& s);

}  // namespace ngf::io
