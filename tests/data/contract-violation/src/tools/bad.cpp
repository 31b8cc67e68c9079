// breaks each contract once: must be refused
#include <charconv>
#include <cstdlib>
double f(const char* s, const ProfileTable& t) {
  double x;
  std::from_chars(s, s + 3, x);
  x += std::stod(s) + CLI::detail::lexical_cast(std::string(s), x);
  std::system("gnuplot x.gp");
  return x + t.column("normalized_fluidity_se")[0];  // -- a comment may say --anything
}
void g(const Header& h) {
  throw UsageError("give --d");
  return h.number("d_m");
}
double k(const ParameterFile& pf) { return pf.value("mu_s"); }
