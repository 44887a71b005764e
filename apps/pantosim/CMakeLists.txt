file(GLOB PANTOSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pantosim_cli ${PANTOSIM_CLI_SOURCES})
set_target_properties(pantosim_cli PROPERTIES OUTPUT_NAME pantosim
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pantosim_cli PRIVATE pantosim CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json pantosim_warnings)
target_compile_options(pantosim_cli PRIVATE ${PANTOSIM_COLD_CODE_OPTIONS})
# `pantosim plot`, `run --plot` and `study` (study.cpp) run `<python> -m pantosim.<module>` with
# the pantosim Python package on PYTHONPATH. No build-tree or source-tree path is compiled in:
# the package and the shipped cases are found relative to the executable, by the layout of
# cmake/PantosimLayout.cmake (the same in the build tree and an installed prefix);
# python/CMakeLists.txt adds PANTOSIM_PYTHON_RELATIVE_DIR when it builds the package. The
# interpreter is a system path and stays configured here (PANTOSIM_PYTHON overrides it).
include(${PROJECT_SOURCE_DIR}/cmake/PantosimLayout.cmake)
if(Python3_EXECUTABLE)
  set(pantosim_default_python ${Python3_EXECUTABLE})
else()
  set(pantosim_default_python /usr/bin/python3)
endif()
pantosim_layout_link(${CMAKE_INSTALL_DATADIR}/pantosim/cases ${PROJECT_SOURCE_DIR}/cases
                     pantosim_cases_relative_dir)
target_compile_definitions(pantosim_cli PRIVATE
  PANTOSIM_DEFAULT_PYTHON="${pantosim_default_python}"
  PANTOSIM_CASES_RELATIVE_DIR="${pantosim_cases_relative_dir}")
install(TARGETS pantosim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
