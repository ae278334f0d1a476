find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per module: tests/<module>/*_test.cpp, linked against that module (and what
# its tests need); every TEST is its own ctest case.
function(tabletop_tests module)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT _sources)
    return()
  endif()
  add_executable(${module}_tests ${_sources})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_options(${module}_tests PRIVATE ${TABLETOP_DESIGNATED_INIT})
  target_compile_definitions(${module}_tests PRIVATE
    TABLETOP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    TABLETOP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    TABLETOP_DEFAULT_DATA_ROOT="${TABLETOP_DEFAULT_DATA_ROOT}"
    TABLETOP_BINARY="$<TARGET_FILE:tabletop>")
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

tabletop_tests(core tabletop::core)
tabletop_tests(gp tabletop::gp)
tabletop_tests(maps tabletop::maps)
tabletop_tests(synth tabletop::synth)
tabletop_tests(explore tabletop::explore)
tabletop_tests(io tabletop::io)
# PCL's writer is the reference the PCD reader is checked against.
if(TARGET io_tests)
  target_link_libraries(io_tests PRIVATE ${PCL_LIBRARIES} ${OpenCV_LIBS})
  target_include_directories(io_tests PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
endif()
tabletop_tests(segment tabletop::segment tabletop::io)
tabletop_tests(shape tabletop::shape tabletop::synth)
tabletop_tests(registration tabletop::registration tabletop::synth tabletop::io)
tabletop_tests(grasp tabletop::grasp)
tabletop_tests(learn tabletop::learn)
tabletop_tests(harness tabletop::harness)
tabletop_tests(studies tabletop::studies)
tabletop_tests(app tabletop::core tabletop::io)
# These drive the `tabletop` command itself.
foreach(_t app_tests harness_tests studies_tests)
  if(TARGET ${_t})
    add_dependencies(${_t} tabletop)
  endif()
endforeach()

# The build moves: cmake --install into a prefix, the installed binary run from another folder,
# and a binary in a copied checkout (tests/install/run.sh).
add_test(NAME Install.InstalledAndCopiedBinariesUseTheirOwnFiles
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/run.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Install.InstalledAndCopiedBinariesUseTheirOwnFiles PROPERTIES LABELS app)

# The scripts' command lines (scripts/run --dry-run, scripts/fuzz's refusals: nothing is set up,
# built or run).
add_test(NAME Scripts.CommandLinesKeepValuesAndRefuseBadArguments
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/scripts/args.sh)
set_tests_properties(Scripts.CommandLinesKeepValuesAndRefuseBadArguments PROPERTIES LABELS app)

# scripts/bench's comparison driver on its cheapest comparisons (the GP classifier at fixed
# hyperparameters among them, with both sides' factorisation counts), and its bad-argument
# refusals (the speed itself is measured by scripts/bench, not by a test). It runs the benchmark
# programs, so it exists only in builds that have them (not the sanitized build of
# scripts/test --sanitize, which leaves them out).
if(TABLETOP_BUILD_BENCHMARKS)
  add_test(NAME Bench.PeerComparisonsRunAndRefuseBadArguments
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/bench/run.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(Bench.PeerComparisonsRunAndRefuseBadArguments
                       PROPERTIES LABELS app TIMEOUT 600)
endif()

# The README's bring-your-own-data commands: examples/byod/run.sh writes its own small inputs
# (clouds, meshes, Jacquard and Cornell views) and runs every study that reads user files.
add_test(NAME Examples.BringYourOwnDataRunsAsWritten
         COMMAND bash ${CMAKE_SOURCE_DIR}/examples/byod/run.sh ${CMAKE_BINARY_DIR}/examples_byod
                 ${CMAKE_BINARY_DIR}/tabletop)
set_tests_properties(Examples.BringYourOwnDataRunsAsWritten PROPERTIES LABELS app TIMEOUT 1200)

# A real one-node Slurm cluster (slurm-wlm and munge, started and stopped by the script): two
# studies submitted as 3 shards by `tabletop slurm`, merged, equal to unsharded runs; a failed
# shard resubmitted. Skips (77) only without root or without the packages.
add_test(NAME Slurm.ShardedRunsOnARealClusterMergeToTheUnshardedResults
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/run.sh ${CMAKE_BINARY_DIR}/tabletop)
set_tests_properties(Slurm.ShardedRunsOnARealClusterMergeToTheUnshardedResults PROPERTIES
                     LABELS app TIMEOUT 1200 SKIP_RETURN_CODE 77)

# The outside methods of examples/external/ (Python: one per study, and two on recorded clouds)
# end to end at ci.yaml scale: tabletop export, the method, tabletop score (an agent for
# haptic-exploration). 169 s alone on 2 cores; 7 min beside other runs.
add_test(NAME Examples.OutsideMethodsExportPredictAndScore
         COMMAND bash ${CMAKE_SOURCE_DIR}/examples/external/run.sh ${CMAKE_BINARY_DIR}/tabletop
                 ${CMAKE_BINARY_DIR}/examples_external)
set_tests_properties(Examples.OutsideMethodsExportPredictAndScore PROPERTIES LABELS app TIMEOUT 1200)
