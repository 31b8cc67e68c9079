#pragma once
// Parameter files (ngf-fit's output, read by ngf-pde-solve and ngf-compare): provenance, "# key = value"
// metadata, a "#parameter\tvalue\tstandard_error\tunit" header, one row per parameter.
#include <string>
#include <utility>
#include <vector>

#include "core/provenance.hpp"
#include "io/byte_source.hpp"
#include "io/header.hpp"

namespace ngf::io {

struct Parameter {
  std::string name;
  double value = 0, standard_error = 0;
  std::string unit = "1";
};

struct ParameterFile {
  std::string source;
  Header meta;
  std::vector<Parameter> parameters;

  const Parameter* find(const std::string& name) const;
  // Throws InputError "file: no parameter 'name'".
  double value(const std::string& name) const;
};

ParameterFile read_parameters(const std::string& path);  // "-" for stdin
ParameterFile read_parameters(ByteSource& src);
void write_parameters(const std::string& path, const ParameterFile& f, const core::Provenance& prov);

}  // namespace ngf::io
