file(GLOB PANTOSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pantosim_cli ${PANTOSIM_CLI_SOURCES})
set_target_properties(pantosim_cli PROPERTIES OUTPUT_NAME pantosim
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pantosim_cli PRIVATE pantosim CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json pantosim_warnings)
# `pantosim study` (study.cpp) runs `<python> -m pantosim.thesis_study` with the build tree's
# Python package (python/CMakeLists.txt builds it into ${CMAKE_BINARY_DIR}/python); when that is
# absent (an installed binary) it looks for <prefix>/lib/python*/{dist,site}-packages/pantosim.
if(Python3_EXECUTABLE)
  set(pantosim_study_python ${Python3_EXECUTABLE})
else()
  set(pantosim_study_python /usr/bin/python3)
endif()
target_compile_definitions(pantosim_cli PRIVATE
  PANTOSIM_STUDY_PYTHON="${pantosim_study_python}"
  PANTOSIM_PYTHON_BUILD_DIR="${CMAKE_BINARY_DIR}/python"
  PANTOSIM_SOURCE_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
install(TARGETS pantosim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
