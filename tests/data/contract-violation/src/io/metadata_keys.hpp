// the owner of the metadata keys (a stand-in for src/io/metadata_keys.hpp)
inline constexpr const char* d_m = "d_m";
