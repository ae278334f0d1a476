cmake_minimum_required(VERSION 3.22)
# C is declared because Debian's PCL config pulls in VTK, which needs MPI::MPI_C.
project(tabletop VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
option(TABLETOP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TABLETOP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# libFuzzer targets (tests/fuzz; clang only): every target compiled with ASan and UBSan.
option(TABLETOP_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz)" OFF)
if(TABLETOP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TABLETOP_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as for TABLETOP_SANITIZE below
endif()
# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test --sanitize,
# build-asan/): every project target instrumented; the Debian libraries are not.
option(TABLETOP_SANITIZE "Build with -fsanitize=address,undefined (scripts/test --sanitize)" OFF)
if(TABLETOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen replaces malloc by its own aligned allocator (it cannot assume glibc's
  # 16-byte alignment then), while Debian's PCL was built without ASan: a PCL cloud grown inside
  # libpcl_surface and freed here was freed by the wrong allocator (heap-buffer-overflow in
  # handmade_aligned_free, found by the first sanitized run). glibc's and ASan's malloc both
  # align to 16 bytes, so the uninstrumented libraries' choice holds for us too.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(MPI COMPONENTS C)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search filters surface segmentation)
# OpenBLAS is linked directly (not the libblas alternative) so the dense GP algebra always gets its
# runtime-dispatched kernels; the trials run one BLAS thread each.
find_library(OPENBLAS_LIBRARY NAMES openblas REQUIRED)
find_package(octomap REQUIRED)
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
# CHOLMOD ships no CMake config: the library, with its headers under suitesparse/.
find_library(CHOLMOD_LIBRARY NAMES cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR NAMES cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

# Provenance recorded in every run's manifest.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(TABLETOP_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")
string(STRIP "${TABLETOP_CXX_FLAGS}" TABLETOP_CXX_FLAGS)

# The default data root: ../shared/data beside the checkout, when it exists at run time.
get_filename_component(TABLETOP_DEFAULT_DATA_ROOT "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# The harness and the studies fill option and query structs by designated initializers, which
# leave the other members at their defaults on purpose: no missing-initializer warnings there.
set(TABLETOP_DESIGNATED_INIT -Wno-missing-field-initializers)

# One static library per module: src/<module>/*.cpp with public headers in src/<module>/include.
function(tabletop_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(tabletop_${name} STATIC ${_sources})
  add_library(tabletop::${name} ALIAS tabletop_${name})
  target_include_directories(tabletop_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src/${name}/include)
  target_link_libraries(tabletop_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

tabletop_module(core DEPS Eigen3::Eigen Threads::Threads PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)
# The checkout's commit and dirty state when the binary is built (not when it runs: a copied or
# edited checkout must not change what an existing binary reports).
add_custom_target(tabletop_git_state
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/git_state.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_state.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_state.h
  COMMENT "Recording the checkout's git state")
add_dependencies(tabletop_core tabletop_git_state)
target_include_directories(tabletop_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(tabletop_core PRIVATE
  TABLETOP_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  TABLETOP_CXX_FLAGS="${TABLETOP_CXX_FLAGS}"
  TABLETOP_VERSION="${PROJECT_VERSION}")
# The experiment harness: study interface, registry, runner, run directory assembly, resume,
# worker processes, reports and compare. It depends on core only (no PCL, CGAL, OpenCV, libsvm).
tabletop_module(harness DEPS tabletop::core PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_compile_options(tabletop_harness PRIVATE ${TABLETOP_DESIGNATED_INIT})
tabletop_module(gp DEPS tabletop::core PRIVATE_DEPS Ceres::ceres ${OPENBLAS_LIBRARY} ${CHOLMOD_LIBRARY})
target_include_directories(tabletop_gp PRIVATE ${CHOLMOD_INCLUDE_DIR})
# The kernels' exponentials at AVX2 width (src/gp/vector_exp.hpp): one file built with -mavx2
# and no FMA, taken where the CPU has AVX2, equal bit for bit to Eigen's baseline expression. A
# build that adds its own -march/-mavx/-mfma flags has Eigen's expression use them and keeps it.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT TABLETOP_CXX_FLAGS MATCHES "-march|-mavx|-mfma")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/gp/vector_exp_avx2.cpp PROPERTIES
                              COMPILE_OPTIONS "-mavx2;-mno-fma")
  target_compile_definitions(tabletop_gp PRIVATE TABLETOP_AVX2_EXP)
else()
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/gp/vector_exp_avx2.cpp PROPERTIES
                              HEADER_FILE_ONLY ON)
endif()
tabletop_module(synth DEPS tabletop::core tabletop::maps PRIVATE_DEPS CGAL::CGAL)
# Haptic exploration (study 2): the tactile sensor, spanning-tree coverage, the roadmap and the
# incremental GP map; Boost.Graph (header-only) behind plain edge lists.
find_package(Boost REQUIRED)
tabletop_module(explore DEPS tabletop::core tabletop::gp tabletop::maps PRIVATE_DEPS Boost::boost)
tabletop_module(maps DEPS tabletop::core PRIVATE_DEPS ${OCTOMAP_LIBRARIES} CGAL::CGAL)
target_include_directories(tabletop_maps PRIVATE ${OCTOMAP_INCLUDE_DIRS})
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)
tabletop_module(io DEPS tabletop::core PRIVATE_DEPS ${PCL_LIBRARIES} assimp::assimp ${OpenCV_LIBS})
target_include_directories(tabletop_io PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
find_library(SVM_LIBRARY NAMES svm REQUIRED)
tabletop_module(learn DEPS tabletop::core PRIVATE_DEPS ${SVM_LIBRARY})
# The SVM's fast prediction computes libsvm's kernel values bit for bit: no fused multiply-add
# where libsvm (built for baseline x86-64) has none, even when the build adds -march flags.
target_compile_options(tabletop_learn PRIVATE -ffp-contract=off)
tabletop_module(segment DEPS tabletop::core tabletop::learn PRIVATE_DEPS ${PCL_LIBRARIES} ${OpenCV_LIBS} Boost::boost)
target_include_directories(tabletop_segment PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
tabletop_module(shape DEPS tabletop::core PRIVATE_DEPS CGAL::CGAL ${PCL_LIBRARIES})
target_include_directories(tabletop_shape PRIVATE ${PCL_INCLUDE_DIRS})
tabletop_module(registration DEPS tabletop::core PRIVATE_DEPS ${PCL_LIBRARIES})
target_include_directories(tabletop_registration PRIVATE ${PCL_INCLUDE_DIRS})
tabletop_module(grasp DEPS tabletop::core PRIVATE_DEPS ${OpenCV_LIBS})
target_include_directories(tabletop_grasp PRIVATE ${OpenCV_INCLUDE_DIRS})
# Studies: one library per folder src/studies/<folder>/ (its headers included as
# "<folder>/x.hpp"), on the harness and the algorithm modules it uses; `recorded` and `objects`
# are what several studies share. tabletop::studies registers them all.
function(tabletop_study_library folder)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/studies/${folder}/*.cpp)
  add_library(tabletop_studies_${folder} STATIC ${_sources})
  add_library(tabletop::studies_${folder} ALIAS tabletop_studies_${folder})
  target_include_directories(tabletop_studies_${folder} PUBLIC ${CMAKE_SOURCE_DIR}/src/studies)
  target_link_libraries(tabletop_studies_${folder} PUBLIC tabletop::harness ${ARG_DEPS}
    PRIVATE nlohmann_json::nlohmann_json ${ARG_PRIVATE_DEPS})
  target_compile_options(tabletop_studies_${folder} PRIVATE ${TABLETOP_DESIGNATED_INIT})
endfunction()
tabletop_study_library(recorded DEPS tabletop::io tabletop::segment tabletop::maps)
tabletop_study_library(objects DEPS tabletop::shape tabletop::synth tabletop::io tabletop::segment
  tabletop::studies_recorded)
tabletop_study_library(grid_scenes DEPS tabletop::gp tabletop::maps tabletop::synth
  tabletop::studies_recorded)
tabletop_study_library(occupancy_kernels DEPS tabletop::gp tabletop::maps tabletop::synth
  tabletop::studies_grid_scenes tabletop::studies_recorded)
tabletop_study_library(haptic_exploration DEPS tabletop::explore tabletop::gp tabletop::maps
  tabletop::synth tabletop::studies_grid_scenes)
tabletop_study_library(height_maps DEPS tabletop::explore tabletop::gp tabletop::maps
  tabletop::synth tabletop::studies_recorded)
tabletop_study_library(shape_completion DEPS tabletop::shape tabletop::synth tabletop::io
  tabletop::studies_objects)
tabletop_study_library(icp_recognition DEPS tabletop::registration tabletop::shape tabletop::synth
  tabletop::io tabletop::segment tabletop::studies_objects tabletop::studies_recorded)
tabletop_study_library(shape_context DEPS tabletop::grasp tabletop::learn tabletop::synth tabletop::io
  tabletop::studies_recorded)
tabletop_study_library(segment_entropy DEPS tabletop::segment tabletop::learn tabletop::synth
  tabletop::io tabletop::studies_recorded)
tabletop_study_library(example DEPS tabletop::gp)
tabletop_module(studies DEPS tabletop::harness tabletop::studies_occupancy_kernels
  tabletop::studies_haptic_exploration
  tabletop::studies_height_maps tabletop::studies_segment_entropy tabletop::studies_shape_completion
  tabletop::studies_icp_recognition tabletop::studies_shape_context
  tabletop::studies_example
  PRIVATE_DEPS tabletop::gp tabletop::io)

add_executable(tabletop src/app/main.cpp)
target_link_libraries(tabletop PRIVATE tabletop::studies CLI11::CLI11 nlohmann_json::nlohmann_json)
# `cmake --install build --prefix P`: P/bin/tabletop, and under P/share/tabletop the plotting
# script, the experiment configs, the docs and the README; the installed binary finds them
# relative to itself (core/provenance.hpp: installed_share_dir).
install(TARGETS tabletop RUNTIME DESTINATION bin)
install(FILES scripts/plot.py README.md DESTINATION share/tabletop)
install(DIRECTORY experiments docs DESTINATION share/tabletop)

if(TABLETOP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(tabletop_bench_gpc bench/gpc_bench.cpp)
  target_link_libraries(tabletop_bench_gpc PRIVATE tabletop::gp tabletop::synth tabletop::maps benchmark::benchmark)
  add_executable(tabletop_bench_height bench/height_bench.cpp)
  target_link_libraries(tabletop_bench_height PRIVATE tabletop::gp tabletop::synth tabletop::maps benchmark::benchmark)
  add_executable(tabletop_bench_grasp bench/grasp_bench.cpp)
  target_link_libraries(tabletop_bench_grasp PRIVATE tabletop::grasp benchmark::benchmark)
  add_executable(tabletop_bench_shape bench/shape_bench.cpp)
  target_link_libraries(tabletop_bench_shape PRIVATE tabletop::shape tabletop::synth benchmark::benchmark)
  add_executable(tabletop_bench_explore bench/explore_bench.cpp)
  target_link_libraries(tabletop_bench_explore PRIVATE tabletop::explore benchmark::benchmark)
  add_executable(tabletop_bench_segment bench/segment_bench.cpp)
  target_link_libraries(tabletop_bench_segment PRIVATE tabletop::segment tabletop::io benchmark::benchmark)
  target_compile_definitions(tabletop_bench_segment PRIVATE
    TABLETOP_DEFAULT_DATA_ROOT="${TABLETOP_DEFAULT_DATA_ROOT}")
  add_executable(tabletop_bench_registration bench/registration_bench.cpp)
  target_link_libraries(tabletop_bench_registration PRIVATE tabletop::registration tabletop::shape
    tabletop::synth benchmark::benchmark)
endif()

if(TABLETOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TABLETOP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
