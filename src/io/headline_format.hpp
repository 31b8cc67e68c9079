#pragma once
// Headline files (ngf-compare's --headline output, read by ngf-systematics): the numbers the project's
// results quote for one analysis of the 20 flows, a row each (quantity, value, standard error, unit),
// in the parameter file's layout with "headline_format = ngf-headline 1" in the metadata, so one reader
// and one writer serve both. A headline also carries the label of its analysis variant.
#include <array>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/parameters.hpp"

namespace ngf::io {

inline constexpr const char* headline_format_key = "headline_format";
inline constexpr const char* headline_format_version = "ngf-headline 1";
inline constexpr const char* headline_label_key = "headline_label";

// The ngf-fit parameters a headline carries (those present), in this order.
inline constexpr std::array<const char*, 18> headline_fit_parameters = {
    "mu_s",          "mu_2",          "b",                "F0",
    "F_phi_star",    "F_w",           "F_c",              "F_zero_phi",
    "F_zero_beyond_data", "F_densest_phi", "F_at_densest_phi", "F_mean_gn_dense",
    "F_offset_gravity_vs_chute", "F_offset_gravity_vs_chute_window", "F_lnI_slope", "F_lnI_slope_gravity",
    "F_lnI_slope_chute", "F_branch_by_ln_rms"};
// The comparison's own quantities: the best-fit A and the RMS |ln g_op/g_pde| per family (and overall)
std::string headline_A(const std::string& family);        // "A_<family>"
std::string headline_pde_rms(const std::string& family);  // "pde_rms_<family>"
std::string headline_micro_rms(const std::string& family);  // "micro_rms_<family>": |ln g_op/(F(Phi) dv/d)|

struct HeadlineFile {
  ParameterFile table;
  std::string label() const;  // the variant's label (the file name's stem where none was written)
};
// Throws InputError naming the file when it is not a headline file.
HeadlineFile read_headline(const std::string& path);
void write_headline(const std::string& path, ParameterFile table, const std::string& label, const core::Provenance& prov);
// A headline's best-fit A of a family (planar, gravity, chute, all) and its standard error, by its name A_<family>.
// Throws InputError naming the file when it has none.
Parameter headline_A_of(const HeadlineFile& h, const std::string& family);

}  // namespace ngf::io
