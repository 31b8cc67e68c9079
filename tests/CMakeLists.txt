find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ngf_unit_tests
  unit/test_geometry.cpp
  unit/test_binning.cpp
  unit/test_reader.cpp
  unit/test_averaging.cpp
  unit/test_rheology.cpp
  unit/test_f_diagnostics.cpp
  unit/test_systematics.cpp
  unit/test_pde_profiles.cpp
  unit/test_annulus.cpp
  unit/test_pde.cpp
  unit/test_incline.cpp
  unit/test_accuracy.cpp
  unit/test_core.cpp
  unit/test_formats.cpp
  unit/test_stats.cpp
  unit/test_cylindrical.cpp
  unit/test_accuracy_study.cpp
)
target_link_libraries(ngf_unit_tests PRIVATE ngf GTest::gtest_main ZLIB::ZLIB zstd::libzstd_shared)
target_compile_definitions(ngf_unit_tests PRIVATE NGF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  NGF_SAMPLES="${PROJECT_SOURCE_DIR}/data-samples")
gtest_discover_tests(ngf_unit_tests DISCOVERY_TIMEOUT 30)

# CLI tests run the built tools: every test binary knows every tool and the bundled data
function(ngf_cli_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    NGF_BIN="$<TARGET_FILE:ngf-bin>"
    NGF_AVERAGE="$<TARGET_FILE:ngf-average>"
    NGF_FIT="$<TARGET_FILE:ngf-fit>"
    NGF_PDE="$<TARGET_FILE:ngf-pde-solve>"
    NGF_COMPARE="$<TARGET_FILE:ngf-compare>"
    NGF_ACCURACY="$<TARGET_FILE:ngf-accuracy>"
    NGF_SYSTEMATICS="$<TARGET_FILE:ngf-systematics>"
    NGF_HSTOP="$<TARGET_FILE:ngf-hstop>"
    NGF_ANNULUS="$<TARGET_FILE:ngf-annulus>"
    NGF_STUDY="$<TARGET_FILE:ngf-study>"
    NGF_SAMPLES="${PROJECT_SOURCE_DIR}/data-samples"
    NGF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NGF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(${name} ${NGF_TOOLS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()
ngf_cli_test(ngf_cli_tests cli/test_cli.cpp ${HDF5_C_LIBRARIES})
target_include_directories(ngf_cli_tests PRIVATE ${HDF5_INCLUDE_DIRS})
ngf_cli_test(ngf_cli_average_tests cli/test_cli_average.cpp)
ngf_cli_test(ngf_cli_chain_tests cli/test_cli_chain.cpp)
ngf_cli_test(ngf_cli_guard_tests cli/test_cli_guard.cpp)
ngf_cli_test(ngf_cli_study_tests cli/test_cli_study.cpp)

# the library's layers (README, Layout): no include runs up them; and the check refuses a tree where one does
set(NGF_LAYERING ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh)
add_test(NAME layering COMMAND ${NGF_LAYERING} ${PROJECT_SOURCE_DIR})
add_test(NAME layering.violation-refused
         COMMAND sh -c "! '${NGF_LAYERING}' \"$0\" >/dev/null && '${NGF_LAYERING}' \"$0\" | grep -qx 'src/io/schema.hpp:2: io includes binning (a higher or parallel layer)'"
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/layering-violation)

# the goal that ends a chain's sampling (lammps-inputs/part-goal.sh) on committed parts
add_test(NAME part-goal COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/part-goal.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-average> ${CMAKE_CURRENT_BINARY_DIR}/tmp/part-goal)
# the long chains' CPU ledger (scripts/ledger.sh), superseded runs counted, on a made-up run root
add_test(NAME ledger COMMAND ${CMAKE_COMMAND} -E env BUILD=$<TARGET_FILE_DIR:ngf-study>
         ${CMAKE_CURRENT_SOURCE_DIR}/scripts/ledger.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/ledger)
# the systematics command reproduces its bundled tables (docs/systematics.md; ~3.5 min)
add_test(NAME systematics COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/systematics.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-average> ${CMAKE_CURRENT_BINARY_DIR}/tmp/systematics)
set_tests_properties(systematics PROPERTIES TIMEOUT 900)
# the stopping-height bisection (studies/incline/hstop.sh) over a stand-in lmp with a known threshold: the
# steps are ngf-study bracket's, an undecided layer is rerun twice as long, the ends are checked
add_test(NAME hstop-bisection COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/hstop.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-study> ${CMAKE_CURRENT_BINARY_DIR}/tmp/hstop-bisection)
# the cell study's verdicts (studies/cell/analyse.sh) on made-up runs of the long chute-fv-90's parts whose
# shifts are known: its own parts (every shift 0), its later half against its earlier, core.md's bins and
# their jackknife errors (~6 min: 30 jackknife headlines of ~8 s)
# the annulus study over its committed chains: physics of steady annular flow and the bundled numbers
add_test(NAME annulus-study COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/annulus-study.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-average> ${CMAKE_CURRENT_BINARY_DIR}/tmp/annulus-study)
add_test(NAME cell-study COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/cell-study.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-average> ${CMAKE_CURRENT_BINARY_DIR}/tmp/cell-study)
set_tests_properties(cell-study PROPERTIES TIMEOUT 1800)
# ngf-bin's memory is bounded whatever the dump's size (issue 28): the gate's RSS check on its 210 and
# 393 MB dumps (tests/bench/bench-gate.sh; the timing gate itself is make bench-gate, on an idle machine)
add_test(NAME bench-gate-rss COMMAND ${CMAKE_COMMAND} -E env RSS_ONLY=1 ${PROJECT_SOURCE_DIR}/tests/bench/bench-gate.sh
         $<TARGET_FILE_DIR:ngf-bin> ${CMAKE_CURRENT_BINARY_DIR}/tmp/bench-gate)
# CI cannot pass on a skip (issue 34): .ci/run's check of the ctest log refuses a skipped, unrun or
# missing test (made-up logs against this build's suite)
add_test(NAME ci-check-ctest COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/ci-check-ctest.sh ${PROJECT_SOURCE_DIR}
         ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/ci-check-ctest)
# the bundled long profiles are what ngf-average makes of the committed parts (issue 34)
add_test(NAME long-profiles COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/long-profiles.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-average> ${CMAKE_CURRENT_BINARY_DIR}/tmp/long-profiles)
# make install into a temporary prefix: the tools, their manual pages, the decks; a tool and a deck run
# from there (issue 27)
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/install.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/tmp/install)
# the Python recipes of docs/formats.md, run as written on bundled outputs (pandas, h5py)
add_test(NAME python-recipe COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/python-recipe.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-fit> ${CMAKE_CURRENT_BINARY_DIR}/tmp/python-recipe)
set_tests_properties(python-recipe PROPERTIES SKIP_RETURN_CODE 77)
# where the long runs stand (scripts/long-status.sh) on the committed long chains
add_test(NAME long-status COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/long-status.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE_DIR:ngf-average> ${CMAKE_CURRENT_BINARY_DIR}/tmp/long-status)

# the code's contracts (one number parser, no shell in the library, profile columns named by their owner, no
# awk arithmetic in the scripts beyond the allowed list, each formula in one place); and the check refuses a
# tree that breaks each (a study script's awk sum, a second steps-per-tau formula, a stale allowed entry)
set(NGF_CONTRACTS ${PROJECT_SOURCE_DIR}/scripts/check-contracts.sh)
add_test(NAME contracts COMMAND ${NGF_CONTRACTS} ${PROJECT_SOURCE_DIR})
add_test(NAME contracts.violations-refused
         COMMAND sh -c "! '${NGF_CONTRACTS}' \"$0\" >/dev/null && test \"$('${NGF_CONTRACTS}' \"$0\" | cut -d: -f1,2 | sort -u | tr '\\n' ' ')\" = 'scripts/arithmetic-allowed.tsv:2 src/tools/bad.cpp:12 src/tools/bad.cpp:13 src/tools/bad.cpp:15 src/tools/bad.cpp:6 src/tools/bad.cpp:7 src/tools/bad.cpp:8 src/tools/bad.cpp:9 studies/bad.sh:3 studies/bad.sh:4 '"
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/contract-violation)

# run-flow.sh hands the caller's -var to LAMMPS before the scale's per-flow knobs, so they override them
# (a stand-in lmp: no LAMMPS needed)
add_test(NAME run-flow-args COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/run-flow-args.sh ${PROJECT_SOURCE_DIR}/lammps-inputs
         ${CMAKE_CURRENT_BINARY_DIR}/tmp/run-flow-args)

find_program(LMP lmp)
if(LMP)
  add_test(NAME lammps.restitution
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/restitution.sh ${PROJECT_SOURCE_DIR}/lammps-inputs)
  # one ci flow per family: starts, wall pressure within 5 % of P_wall, complete metadata
  # (chute-p-90 takes its load from chute-fv-90's run in the same directory: it is loaded from P0 while it
  # flows, and a chute must flow)
  foreach(flow planar-V1 gravity-P1-V1 chute-fv-90 chute-p-90)
    add_test(NAME lammps.ci-flow.${flow}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/ci-flow.sh ${PROJECT_SOURCE_DIR}/lammps-inputs ${flow}
                     ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps)
  endforeach()
  # the annular shear deck at a small size: load held, torques of the stress against LAMMPS's, the creeping tail
  add_test(NAME lammps.annulus
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/annulus.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/annulus)
  set_tests_properties(lammps.annulus PROPERTIES SKIP_RETURN_CODE 77)
  set_tests_properties(lammps.ci-flow.chute-fv-90 PROPERTIES FIXTURES_SETUP ci_fv90)
  set_tests_properties(lammps.ci-flow.chute-p-90 PROPERTIES FIXTURES_REQUIRED ci_fv90)
  # a ci run stopped by SIGTERM mid-sampling and resumed gives the uninterrupted run's frames and profile
  add_test(NAME lammps.chain-resume
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/chain-resume.sh ${PROJECT_SOURCE_DIR}/lammps-inputs
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps)
  # a damaged newest checkpoint (cut short, one byte flipped): set aside by its checksum, the chain goes
  # on from the one before and gives the uninterrupted run's frames and profile
  add_test(NAME lammps.chain-damaged
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/chain-damaged.sh ${PROJECT_SOURCE_DIR}/lammps-inputs
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps)
  # SIGKILL of lmp mid-part, of lmp inside a checkpoint's write, of the whole leg: the resumed chain has
  # every frame once, the uninterrupted run's profile, and redoes at most one restart interval
  add_test(NAME lammps.chain-crash
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/chain-crash.sh ${PROJECT_SOURCE_DIR}/lammps-inputs
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps)
  set_tests_properties(lammps.chain-crash PROPERTIES TIMEOUT 1800)
  # a SIGTERM as the chain finishes (lmp ended, or past its last checkpoint): exit 0, or 75 and a resume
  add_test(NAME lammps.chain-late-stop
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/chain-late-stop.sh ${PROJECT_SOURCE_DIR}/lammps-inputs
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps)
  # the incline family at a ci scale: the free surface, its equilibrium check, mu = tan(theta), a stop
  add_test(NAME lammps.incline
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/incline.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/incline)
  set_tests_properties(lammps.incline PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # a steady incline flow as a chain: stopped and resumed gives the uninterrupted profile; refusals
  add_test(NAME lammps.incline-chain
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/incline-chain.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/incline-chain)
  set_tests_properties(lammps.incline-chain PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # our 2-D deck (disks): area fractions, stresses per length, the equilibrium check
  add_test(NAME lammps.planar-2d
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/planar-2d.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/planar-2d)
  set_tests_properties(lammps.planar-2d PROPERTIES SKIP_RETURN_CODE 77)
  # ngf-bin on dumps of decks that are not ours: flat planes with the gradient along y, and grain walls
  # with the top wall below the box's mid-plane; profiles checked against the decks' own wall forces; LAMMPS's
  # rotating drum refused as not axisymmetric
  foreach(case couette-y tall-box pour-flatwall pour-2d pour-drum)
    add_test(NAME lammps.foreign.${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/foreign.sh ${CMAKE_CURRENT_SOURCE_DIR}/lammps/foreign
                     ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps ${case})
  endforeach()
  # the Makefile route from LAMMPS to the report (make reproduce SCALE=ci, in a directory of its own)
  add_test(NAME lammps.reproduce-ci
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/reproduce-ci.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/reproduce-ci)
  set_tests_properties(lammps.reproduce-ci PROPERTIES TIMEOUT 2400 PROCESSORS 2)
  # the batch-cluster route: a single-node Slurm cluster started by the test runs a ci flow as a chain
  # of one-minute legs; skipped (77) where the daemons cannot be started; RUN_SERIAL: it needs a core
  add_test(NAME lammps.slurm-chain
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/slurm-chain.sh ${PROJECT_SOURCE_DIR}/lammps-inputs
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/lammps)
  set_tests_properties(lammps.slurm-chain PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  # without lmp the LAMMPS tests cannot be registered: one test says so, skipped, and failed in CI
  add_test(NAME lammps.not-installed
           COMMAND sh -c "echo 'no lmp at configure time: the LAMMPS tests were not registered (apt-get install lammps)'; [ \"$CI\" = true ] && exit 1; exit 77")
  set_tests_properties(lammps.not-installed PROPERTIES SKIP_RETURN_CODE 77)
endif()

if(NGF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
