#include "rheology/laws.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "io/parameters.hpp"

namespace ngf::rheology {

Model mu_i_model() {
  Model m;
  m.name = "mu(I)";
  m.parameters = {"mu_s", "delta_mu", "I0"};
  m.f = [](double I, const std::vector<double>& p, double* g) {
    const double den = p[2] + I;
    if (g) {
      g[0] = 1;
      g[1] = I / den;
      g[2] = -p[1] * I / (den * den);
    }
    return p[0] + p[1] * I / den;
  };
  m.dfdx = [](double I, const std::vector<double>& p) {
    const double den = p[2] + I;
    return p[1] * p[2] / (den * den);
  };
  return m;
}

Model hyperbola_model(int branch) {
  Model m;
  m.name = branch < 0 ? "F(Phi), -sqrt branch" : "F(Phi), +sqrt branch";
  m.parameters = {"F0", "phi_star", "w", "c"};
  const double s = branch < 0 ? -1.0 : 1.0;
  m.f = [s](double phi, const std::vector<double>& p, double* g) {
    const double u = phi - p[1], q = std::sqrt(u * u + p[2] * p[2]), c = p[3];
    if (g) {
      g[0] = 1;
      g[1] = (1 - s * u / q) / c;
      g[2] = s * p[2] / (q * c);
      g[3] = -(-u + s * q) / (c * c);
    }
    return p[0] + (-u + s * q) / c;
  };
  m.dfdx = [s](double phi, const std::vector<double>& p) {
    const double u = phi - p[1], q = std::sqrt(u * u + p[2] * p[2]);
    return (-1 + s * u / q) / p[3];
  };
  return m;
}

double Hyperbola::operator()(double phi) const {
  const double u = phi - phi_star;
  return F0 + (-u + branch * std::sqrt(u * u + w * w)) / c;
}

double Hyperbola::zero() const {
  // F = 0  <=>  branch q = u - c F0, q = sqrt(u^2 + w^2)  =>  u = (c^2 F0^2 - w^2) / (2 c F0)
  if (F0 == 0 || c == 0) return std::numeric_limits<double>::quiet_NaN();
  const double u = (c * c * F0 * F0 - w * w) / (2 * c * F0);
  if (branch * (u - c * F0) < 0) return std::numeric_limits<double>::quiet_NaN();
  return phi_star + u;
}

namespace {
void require(const io::ParameterFile& pf, std::initializer_list<const char*> keys, const char* fit) {
  for (const char* k : keys)
    if (!pf.find(k)) throw core::InputError(pf.source + ": no parameter '" + k + "' (run ngf-fit with the " + fit + " fit)");
}
}  // namespace

MuI mu_i_from(const io::ParameterFile& pf) {
  require(pf, {"mu_s", "delta_mu", "I0"}, "mu(I)");
  return {pf.value("mu_s"), pf.value("delta_mu"), pf.value("I0")};
}

Hyperbola hyperbola_from(const io::ParameterFile& pf) {
  require(pf, {"F0", "F_phi_star", "F_w", "F_c", "F_branch"}, "F(Phi)");
  return {pf.value("F0"), pf.value("F_phi_star"), pf.value("F_w"), pf.value("F_c"), pf.value("F_branch") < 0 ? -1 : 1};
}

HyperbolaBranches fit_hyperbola_branches(const Dataset& F, const std::vector<double>& start, bool minus, bool plus) {
  HyperbolaBranches out;
  for (int sign : {-1, +1}) {
    if ((sign < 0 && !minus) || (sign > 0 && !plus)) continue;
    HyperbolaBranches::Branch b{sign, false, {}, ""};
    try {
      b.fit = fit_with_scatter(hyperbola_model(sign), F, start);
      b.ok = true;
    } catch (const FitError& e) {
      b.error = e.what();
    }
    out.branches.push_back(std::move(b));
  }
  return out;
}

const HyperbolaBranches::Branch* HyperbolaBranches::best() const {
  const Branch* best = nullptr;
  for (const auto& b : branches)
    if (b.ok && (!best || b.fit.eps < best->fit.eps || (b.fit.eps == best->fit.eps && b.fit.r.chi2 < best->fit.r.chi2)))
      best = &b;
  if (!best) {
    std::string why;
    for (const auto& b : branches) why += (why.empty() ? "" : "; ") + b.error;
    throw FitError("F(Phi): no branch could be fitted: " + why);
  }
  return best;
}

}  // namespace ngf::rheology
