#pragma once
// Flow metadata files written by lammps-inputs/in.flow: "key = value" lines, '#' comments.
#include <array>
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
// "gx gy gz" or "gx,gy,gz" -> three numbers; what names the option or key in the error.
std::array<double, 3> parse_vector3(const std::string& s, const std::string& what);

// The flow families of flows.tsv, as small codes for tables and plots: 0 planar, 1 gravity, 2 chute,
// 3 anything else.
enum FlowFamily : int { family_planar, family_gravity, family_chute, family_other };
FlowFamily parse_family(const std::string& name);
const char* family_name(int code);

// "id type z" or "id,type,z" -> words.
std::vector<std::string> parse_word_list(const std::string& s);

}  // namespace ngf::io
