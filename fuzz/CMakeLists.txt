# libFuzzer targets (docs/robustness.md). Configure with the "fuzz" preset (clang++-14):
#   cmake --preset fuzz && cmake --build --preset fuzz && scripts/fuzz
# The library is rebuilt with coverage instrumentation and ASan + UBSan for these targets.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PANTOSIM_BUILD_FUZZ needs clang (libFuzzer): configure with "
                      "CMAKE_CXX_COMPILER=clang++-14, e.g. cmake --preset fuzz")
endif()

set(PANTOSIM_FUZZ_SANITIZERS address,undefined)
# The libFuzzer convention for "this build is fuzzed": it lowers the library's size caps
# (catenary_spec.hpp) so that the largest line an input can ask for is checked within the
# fuzzer's 5 s timeout under the sanitizers. PUBLIC: the targets see the same caps.
target_compile_definitions(pantosim PUBLIC FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
# Every library object gets coverage counters and the sanitizers; UB aborts (a crash to report).
target_compile_options(pantosim PRIVATE -fsanitize=fuzzer-no-link,${PANTOSIM_FUZZ_SANITIZERS}
                       -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

foreach(name fuzz_case fuzz_overrides)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pantosim pantosim_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${PANTOSIM_FUZZ_SANITIZERS}
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${PANTOSIM_FUZZ_SANITIZERS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
