find_package(GTest REQUIRED)
set(PANTOSIM_TEST_BATCH 8 CACHE STRING "test files per unity-build batch (0 = all in one)")
include(GoogleTest)

# Library tests: every tests/<folder>/*.cpp but cli/ goes into one GoogleTest executable.
file(GLOB_RECURSE PANTOSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PANTOSIM_TEST_SOURCES EXCLUDE REGEX "/cli/")
add_executable(pantosim_tests ${PANTOSIM_TEST_SOURCES})
target_link_libraries(pantosim_tests PRIVATE pantosim fmt::fmt nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus PkgConfig::MATIO PkgConfig::HDF5
                      GTest::gtest_main pantosim_warnings)
target_include_directories(pantosim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pantosim_tests PRIVATE ${PANTOSIM_COLD_CODE_OPTIONS})
target_compile_definitions(pantosim_tests PRIVATE
  PANTOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Compiled in batches of files (CMake's unity build): gtest, Eigen and the library headers are
# parsed and instantiated once per batch rather than once per file, which is most of the test
# build's time. So helpers in a file's anonymous namespace need names of their own, and what
# several files share lives in tests/support/.
set_target_properties(pantosim_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${PANTOSIM_TEST_BATCH})
# Each test its own ctest test, but for the standards regression: its tests share the runs of the
# standards cases (tests/regression/test_standards.cpp runs each once per process), so they are one
# ctest test, StandardsRegression, which runs each case once rather than once per test.
gtest_discover_tests(pantosim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                     TEST_FILTER "-StandardsRegression.*")
add_test(NAME StandardsRegression COMMAND pantosim_tests --gtest_filter=StandardsRegression.*)
set_tests_properties(StandardsRegression PROPERTIES TIMEOUT 600 COST 50)
# The FE tests and the standards regression again with the baseline SIMD kernels, so that every
# kernel variant the build machine runs is checked (the default run uses the widest).
# Under the sanitizers the FE and modal unit tests suffice for the kernels' memory checks; the
# standards regression again would add about 2 min of CPU there (it runs with baseline kernels in
# the release pass).
# The modal runs' RK4 vector loops and mode shapes are kernels too: the thesis regression and
# the run tests (a few seconds) check them.
set(modal_kernel_tests ModalDynamics.*:Simulate.*:*ThesisForces*:*ThesisLossOfContact*)
if(PANTOSIM_SANITIZE)
  set(baseline_kernel_tests Fe*:${modal_kernel_tests})
else()
  set(baseline_kernel_tests Fe*:StandardsRegression.*:${modal_kernel_tests})
endif()
add_test(NAME fe_tests_baseline_kernels
         COMMAND pantosim_tests --gtest_filter=${baseline_kernel_tests})
set_tests_properties(fe_tests_baseline_kernels PROPERTIES ENVIRONMENT PANTOSIM_SIMD=baseline TIMEOUT 900
                     COST 107)
# The modal kernels with AVX2 too where the default is AVX-512 (a no-op repeat elsewhere).
add_test(NAME modal_tests_avx2_kernels COMMAND pantosim_tests --gtest_filter=${modal_kernel_tests})
set_tests_properties(modal_tests_avx2_kernels PROPERTIES ENVIRONMENT PANTOSIM_SIMD=avx2 COST 18)

# Command-line tests: run the built pantosim binary end to end.
if(PANTOSIM_BUILD_APPS)
  file(GLOB PANTOSIM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  if(PANTOSIM_CLI_TEST_SOURCES)
    add_executable(pantosim_cli_tests ${PANTOSIM_CLI_TEST_SOURCES})
    target_link_libraries(pantosim_cli_tests PRIVATE fmt::fmt nlohmann_json::nlohmann_json
                          GTest::gtest_main pantosim_warnings)
    target_compile_definitions(pantosim_cli_tests PRIVATE
      PANTOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PANTOSIM_CLI="$<TARGET_FILE:pantosim_cli>"
      PANTOSIM_VERSION_STRING="${PROJECT_VERSION}")
    add_dependencies(pantosim_cli_tests pantosim_cli)
    target_include_directories(pantosim_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(pantosim_cli_tests PRIVATE ${PANTOSIM_COLD_CODE_OPTIONS})
    set_target_properties(pantosim_cli_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${PANTOSIM_TEST_BATCH})
    gtest_discover_tests(pantosim_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endif()

# The longest tests first: `ctest -j` starts tests in descending COST (before it has timings of
# its own, as on a fresh build), so that none of them is left running alone at the end. Seconds
# under the sanitizers (asan preset, 2 cores), where the order matters most; a name that no
# longer exists is ignored. The add_test() ones above and python_tests have theirs beside them.
set(PANTOSIM_TEST_COSTS
  FeThreads.RunsGiveTheSameResultsBitForBitOnOneThreadOrTwo 66
  MovingWindow.ARunMatchesTheWholeLineWithinOnePercentOfSigma 61
  LineOverlap.SectionsRiseToTheirAnchorsAndThePantographTouchesBoth 46
  ModelFuzz.RandomValidLookingModelsRunCleanly 21
  CliWarnings.TheLongLineExampleStatesItsChosenMAndWarnsWithItsEstimatedError 20)
set(cost_script "")
while(PANTOSIM_TEST_COSTS)
  list(POP_FRONT PANTOSIM_TEST_COSTS name cost)
  string(APPEND cost_script "set_tests_properties(${name} PROPERTIES COST ${cost})\n")
endwhile()
# After the gtest_discover_tests() include files, which define the tests when ctest runs.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_costs.cmake "${cost_script}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/test_costs.cmake)
