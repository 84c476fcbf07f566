# The core library: no terminal I/O; returns values and throws typed errors.
file(GLOB_RECURSE RINGTOSS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ringtoss_core STATIC ${RINGTOSS_CORE_SOURCES})
target_include_directories(ringtoss_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ringtoss_core PUBLIC RINGTOSS_VERSION="${PROJECT_VERSION}")
target_link_libraries(ringtoss_core
  PUBLIC PkgConfig::EIGEN3 PkgConfig::BULLET PkgConfig::NLOPT Threads::Threads
  PRIVATE PkgConfig::YAMLCPP PkgConfig::URDFDOM ${OMPL_LIBRARIES})
target_include_directories(ringtoss_core SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
