// the owner of the parameter names (a stand-in for src/io/parameters.hpp)
namespace param {
inline constexpr const char* mu_s = "mu_s";
}
