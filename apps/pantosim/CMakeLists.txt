file(GLOB PANTOSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pantosim_cli ${PANTOSIM_CLI_SOURCES})
set_target_properties(pantosim_cli PROPERTIES OUTPUT_NAME pantosim
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pantosim_cli PRIVATE pantosim CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json pantosim_warnings)
install(TARGETS pantosim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
