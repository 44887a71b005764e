file(GLOB_RECURSE PANTOSIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pantosim ${PANTOSIM_SOURCES})
add_library(pantosim::pantosim ALIAS pantosim)
target_include_directories(pantosim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pantosim
  PUBLIC Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
          $<BUILD_INTERFACE:pantosim_warnings>)
set_target_properties(pantosim PROPERTIES POSITION_INDEPENDENT_CODE ON)
