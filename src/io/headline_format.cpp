#include "io/headline_format.hpp"

#include "core/error.hpp"

namespace ngf::io {

std::string headline_A(const std::string& family) { return "A_" + family; }
std::string headline_pde_rms(const std::string& family) { return "pde_rms_" + family; }
std::string headline_micro_rms(const std::string& family) { return "micro_rms_" + family; }

std::string HeadlineFile::label() const {
  if (table.meta.has(headline_label_key)) return table.meta.text(headline_label_key);
  std::string n = table.source.substr(table.source.find_last_of('/') + 1);
  return n.substr(0, n.find('.'));
}

HeadlineFile read_headline(const std::string& path) {
  HeadlineFile h{read_parameters(path)};
  if (!h.table.meta.has(headline_format_key) || h.table.meta.text(headline_format_key) != headline_format_version)
    throw core::InputError(h.table.source + ": not a headline file (no '" + std::string(headline_format_key) + " = " +
                           headline_format_version + "'; ngf-compare writes one)");
  return h;
}

void write_headline(const std::string& path, ParameterFile table, const std::string& label, const core::Provenance& prov) {
  table.meta.set(headline_format_key, headline_format_version);
  if (!label.empty()) table.meta.set(headline_label_key, label);
  write_parameters(path, table, prov);
}

Parameter headline_A_of(const HeadlineFile& h, const std::string& family) {
  const std::string name = headline_A(family);
  for (const auto& p : h.table.parameters)
    if (p.name == name) return p;
  throw core::InputError(h.table.source + ": no " + name + " (the families with an A: planar, gravity, chute, all)");
}

}  // namespace ngf::io
