# libFuzzer targets for every loader and the config parser (scripts/fuzz builds them with clang in
# build-fuzz/, TABLETOP_FUZZ=ON: core and io instrumented with ASan and UBSan).
set(_targets fuzz_pcd fuzz_mesh fuzz_image fuzz_grasps fuzz_ycb_video fuzz_config)
foreach(_t ${_targets})
  add_executable(${_t} ${_t}.cpp)
  target_link_libraries(${_t} PRIVATE tabletop::io tabletop::core)
  target_link_options(${_t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${_targets})
