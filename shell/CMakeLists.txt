# The ringtoss executable: command table, parser, REPL, script runner, formatting.
file(GLOB RINGTOSS_SHELL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM RINGTOSS_SHELL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(ringtoss_shell STATIC ${RINGTOSS_SHELL_SOURCES})
target_include_directories(ringtoss_shell PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtoss_shell PUBLIC ringtoss_core PRIVATE PkgConfig::LIBEDIT)
# The three.js that `export replay` inlines (Debian's libjs-three; scripts/setup.sh installs it).
set(RINGTOSS_THREE_JS "/usr/share/javascript/three/three.min.js" CACHE FILEPATH "three.js inlined by export replay")
target_compile_definitions(ringtoss_shell PRIVATE RINGTOSS_THREE_JS="${RINGTOSS_THREE_JS}")

add_executable(ringtoss main.cpp)
target_link_libraries(ringtoss PRIVATE ringtoss_shell)
# build/ringtoss, as the README and tests name it.
set_target_properties(ringtoss PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
