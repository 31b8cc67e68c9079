# libFuzzer targets (clang only): cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DNGF_FUZZ=ON
foreach(target fuzz_dump_reader fuzz_table_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ngf)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
