cmake_minimum_required(VERSION 3.25)
project(ngf-tools VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(NGF_BUILD_TESTS "Build the tests" ON)
option(NGF_BUILD_BENCH "Build the benchmarks in tests/bench" ON)
option(NGF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (make test-asan)" OFF)
option(NGF_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; make fuzz)" OFF)
if(NGF_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(NGF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package (scripts/install-deps); nothing is downloaded.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(zstd REQUIRED)
find_package(FastFloat REQUIRED)

configure_file(src/core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp @ONLY)

add_library(ngf
  src/core/progress.cpp
  src/core/given.cpp
  src/core/process.cpp
  src/core/provenance.cpp
  src/core/units.cpp
  src/io/byte_source.cpp
  src/dump/reader.cpp
  src/dump/series.cpp
  src/binning/layers.cpp
  src/binning/cylindrical.cpp
  src/binning/cylinder_cells.cpp
  src/tools/bin_command.cpp
  src/tools/bin_selection.cpp
  src/io/header.cpp
  src/io/flow_family.cpp
  src/io/atomic_file.cpp
  src/io/file_identity.cpp
  src/io/headline_format.cpp
  src/io/systematics_format.cpp
  src/io/figure_data.cpp
  src/io/layer_writer.cpp
  src/io/layer_reader.cpp
  src/io/layer_schema.cpp
  src/io/profile_format.cpp
  src/io/pde_format.cpp
  src/io/table.cpp
  src/io/stopping_brackets.cpp
  src/averaging/blocking.cpp
  src/averaging/profile.cpp
  src/averaging/equilibrium.cpp
  src/averaging/steadiness.cpp
  src/averaging/selection.cpp
  src/tools/average_command.cpp
  src/io/parameters.cpp
  src/rheology/nlfit.cpp
  src/rheology/points.cpp
  src/rheology/laws.cpp
  src/rheology/cross_validation.cpp
  src/rheology/collapses.cpp
  src/rheology/f_diagnostics.cpp
  src/tools/fit_command.cpp
  src/tools/fit_render.cpp
  src/tools/fit_collapse_table.cpp
  src/pde/fluidity_pde.cpp
  src/pde/a_scan.cpp
  src/pde/stopping.cpp
  src/pde/annulus.cpp
  src/tools/pde_command.cpp
  src/pde/profile_problem.cpp
  src/tools/compare_command.cpp
  src/tools/compare_render.cpp
  src/tools/compare_figures.cpp
  src/tools/accuracy.cpp
  src/tools/hstop_command.cpp
  src/tools/hstop_render.cpp
  src/tools/hstop_steady.cpp
  src/tools/annulus_command.cpp
  src/tools/annulus_render.cpp
  src/tools/systematics.cpp
  src/stats/jackknife.cpp
  src/stats/paired.cpp
  src/stats/group_mean.cpp
  src/io/comparison_summary.cpp
  src/io/study_plan.cpp
  src/io/accuracy_format.cpp
  src/io/accuracy_plan.cpp
  src/io/chain_ledger.cpp
  src/io/ave_time_format.cpp
  src/study/cell_study.cpp
  src/study/sampling_goal.cpp
  src/study/long_status.cpp
  src/study/cost.cpp
  src/study/incline_friction.cpp
  src/study/accuracy_study.cpp
  src/study/surface_condition.cpp
  src/study/travel_plan.cpp
  src/tools/ledger_command.cpp
  src/tools/long_status_command.cpp
  src/tools/study_command.cpp
  src/tools/study_render.cpp
  src/tools/bracket_command.cpp
  src/tools/accuracy_study_command.cpp
  src/tools/accuracy_study_render.cpp
  src/stats/bracket.cpp
)
target_include_directories(ngf PUBLIC src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(ngf PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(ngf
  PUBLIC Threads::Threads Eigen3::Eigen GSL::gsl
  PRIVATE ${HDF5_C_LIBRARIES} ZLIB::ZLIB zstd::libzstd_shared FastFloat::fast_float)
# GCC 12 warns falsely (-Wrestrict, a known GCC 12 false positive) on "literal" + std::string at -O2: the warning is off
# there, so that a real one stands out in a build that is otherwise silent
set(NGF_WARNINGS -Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12 AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND NGF_WARNINGS -Wno-restrict)
endif()
target_compile_options(ngf PRIVATE ${NGF_WARNINGS})

set(NGF_TOOLS ngf-bin ngf-average ngf-fit ngf-pde-solve ngf-compare ngf-accuracy ngf-systematics ngf-hstop ngf-annulus ngf-study)
foreach(tool ${NGF_TOOLS})
  add_executable(${tool} apps/${tool}.cpp)
  target_link_libraries(${tool} PRIVATE ngf CLI11::CLI11)
  target_compile_options(${tool} PRIVATE ${NGF_WARNINGS})
endforeach()
include(GNUInstallDirs)
install(TARGETS ${NGF_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# the decks, so that an installed toolkit can run the flows (share/ngf-tools/lammps-inputs/run-flow.sh)
install(DIRECTORY lammps-inputs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ngf-tools/lammps-inputs USE_SOURCE_PERMISSIONS)
# a manual page per tool, made from its --help and --version at build time (Debian's help2man) with the
# examples in docs/man/TOOL.h2m
set(NGF_NAME_ngf-bin "LAMMPS dumps to per-frame layer sums")
set(NGF_NAME_ngf-average "layer data to a steady profile with errors and checks")
set(NGF_NAME_ngf-fit "fit mu(I) and the hyperbola F(Phi) to the profiles of many flows")
set(NGF_NAME_ngf-pde-solve "the steady NGF fluidity of one profile")
set(NGF_NAME_ngf-compare "the three fluidities per flow and family, report and figures")
set(NGF_NAME_ngf-accuracy "a profile's noise and its difference from a reference run")
set(NGF_NAME_ngf-systematics "the spread of the headline numbers over analysis variants")
set(NGF_NAME_ngf-hstop "NGF's stopping height on a rough incline from a fitted mu(I) and A")
set(NGF_NAME_ngf-annulus "annular shear profiles against NGF and the local rheology in r")
set(NGF_NAME_ngf-study "a study's tables (means, errors, shifts, verdicts) from its plan")
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(NGF_MAN_PAGES)
  foreach(tool ${NGF_TOOLS})
    set(page ${CMAKE_BINARY_DIR}/man/${tool}.1)
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
      COMMAND ${HELP2MAN} --no-info --name "${NGF_NAME_${tool}}" --include ${PROJECT_SOURCE_DIR}/docs/man/${tool}.h2m
              --output ${page} $<TARGET_FILE:${tool}>
      DEPENDS ${tool} ${PROJECT_SOURCE_DIR}/docs/man/${tool}.h2m
      COMMENT "man page ${tool}.1" VERBATIM)
    list(APPEND NGF_MAN_PAGES ${page})
  endforeach()
  add_custom_target(man-pages ALL DEPENDS ${NGF_MAN_PAGES})
  install(FILES ${NGF_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no manual pages (scripts/install-deps installs it)")
endif()

if(NGF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NGF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
