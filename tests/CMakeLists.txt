find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ngf_unit_tests
  unit/test_geometry.cpp
  unit/test_binning.cpp
  unit/test_reader.cpp
  unit/test_averaging.cpp
  unit/test_rheology.cpp
  unit/test_pde.cpp
)
target_link_libraries(ngf_unit_tests PRIVATE ngf GTest::gtest_main ZLIB::ZLIB zstd::libzstd_shared)
target_compile_definitions(ngf_unit_tests PRIVATE NGF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
gtest_discover_tests(ngf_unit_tests DISCOVERY_TIMEOUT 30)

add_executable(ngf_cli_tests cli/test_cli.cpp)
target_link_libraries(ngf_cli_tests PRIVATE GTest::gtest_main ${HDF5_C_LIBRARIES})
target_include_directories(ngf_cli_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(ngf_cli_tests PRIVATE
  NGF_BIN="$<TARGET_FILE:ngf-bin>"
  NGF_SAMPLES="${PROJECT_SOURCE_DIR}/data-samples"
  NGF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  NGF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(ngf_cli_tests ngf-bin)
gtest_discover_tests(ngf_cli_tests DISCOVERY_TIMEOUT 30)

add_executable(ngf_cli_average_tests cli/test_cli_average.cpp)
target_link_libraries(ngf_cli_average_tests PRIVATE GTest::gtest_main)
target_compile_definitions(ngf_cli_average_tests PRIVATE
  NGF_BIN="$<TARGET_FILE:ngf-bin>"
  NGF_AVERAGE="$<TARGET_FILE:ngf-average>"
  NGF_SAMPLES="${PROJECT_SOURCE_DIR}/data-samples"
  NGF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(ngf_cli_average_tests ngf-bin ngf-average)
gtest_discover_tests(ngf_cli_average_tests DISCOVERY_TIMEOUT 30)

add_executable(ngf_cli_chain_tests cli/test_cli_chain.cpp)
target_link_libraries(ngf_cli_chain_tests PRIVATE GTest::gtest_main)
target_compile_definitions(ngf_cli_chain_tests PRIVATE
  NGF_FIT="$<TARGET_FILE:ngf-fit>"
  NGF_PDE="$<TARGET_FILE:ngf-pde-solve>"
  NGF_COMPARE="$<TARGET_FILE:ngf-compare>"
  NGF_SAMPLES="${PROJECT_SOURCE_DIR}/data-samples"
  NGF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(ngf_cli_chain_tests ngf-fit ngf-pde-solve ngf-compare)
gtest_discover_tests(ngf_cli_chain_tests DISCOVERY_TIMEOUT 30)

find_program(LMP lmp)
if(LMP)
  add_test(NAME lammps.restitution
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/restitution.sh ${PROJECT_SOURCE_DIR}/lammps-inputs)
  # one ci flow per family: starts, wall pressure within 5 % of P_wall, complete metadata
  foreach(flow planar-V1 gravity-P1-V1 chute-fv-90)
    add_test(NAME lammps.ci-flow.${flow}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/ci-flow.sh ${PROJECT_SOURCE_DIR}/lammps-inputs ${flow}
                     ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps)
  endforeach()
endif()

if(NGF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
