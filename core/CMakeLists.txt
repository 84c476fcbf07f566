# The core library, one static library per folder (no terminal I/O; returns values and throws
# typed errors). Each folder names the folders it may include; the configure step below fails
# when a file includes a folder its own does not list, directly or through those it lists, so the
# layers (README, Architecture) are the build's, not a convention. `cmake --graphviz=FILE` draws
# the graph.

# The folders in layer order: each may list only folders before it.
set(RINGTOSS_LAYERS
  #  folder       may include
  "errors      :"
  "math        : errors"
  "text        : errors"
  "parallel    :"
  "model       : errors text"
  "kinematics  : errors model"
  "dynamics    : errors kinematics model"
  "scene       : errors math model text"
  "trajectory  : errors model text"
  "flight      : errors scene"
  "grasp       : errors kinematics model scene"
  "ik          : errors kinematics model"
  "physics     : errors dynamics flight kinematics model scene text trajectory"
  "collision   : errors kinematics model physics scene text trajectory"
  "planning    : errors collision flight grasp ik kinematics model physics scene text trajectory"
  "execution   : errors collision flight math model physics planning text"
  "analysis    : errors grasp kinematics model parallel physics planning scene text"
  "experiments : errors execution math model parallel physics planning scene text"
  "plot        : errors analysis execution experiments flight kinematics math model planning scene text")

# External libraries per folder (PUBLIC where the folder's headers include them).
set(RINGTOSS_EXTERNAL_model PRIVATE PkgConfig::URDFDOM)
set(RINGTOSS_EXTERNAL_scene PRIVATE PkgConfig::YAMLCPP)
set(RINGTOSS_EXTERNAL_parallel PUBLIC Threads::Threads)
set(RINGTOSS_EXTERNAL_ik PRIVATE PkgConfig::NLOPT)
set(RINGTOSS_EXTERNAL_physics PUBLIC PkgConfig::BULLET)
set(RINGTOSS_EXTERNAL_collision PUBLIC PkgConfig::BULLET)
set(RINGTOSS_EXTERNAL_planning PRIVATE PkgConfig::NLOPT ${OMPL_LIBRARIES})

set(RINGTOSS_CORE_TARGETS)
foreach(layer IN LISTS RINGTOSS_LAYERS)
  string(REGEX MATCH "^([a-z]+) *:(.*)$" _ "${layer}")
  set(folder ${CMAKE_MATCH_1})
  string(REGEX MATCHALL "[a-z]+" allowed "${CMAKE_MATCH_2}")
  set(RINGTOSS_ALLOWED_${folder} ${allowed})
  # What the folder reaches through the folders it lists (they are all defined before it).
  set(reach ${allowed})
  foreach(dep IN LISTS allowed)
    if(NOT RINGTOSS_LAYER_${dep})
      message(FATAL_ERROR "core/${folder} lists '${dep}', which is not a folder before it in RINGTOSS_LAYERS")
    endif()
    list(APPEND reach ${RINGTOSS_REACH_${dep}})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  set(RINGTOSS_REACH_${folder} ${reach})
  set(RINGTOSS_LAYER_${folder} TRUE)

  # Check every include of a core folder against what this one reaches.
  if(folder STREQUAL "errors")
    file(GLOB files ${CMAKE_CURRENT_SOURCE_DIR}/errors.h)
  else()
    file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  endif()
  foreach(file IN LISTS files)
    file(STRINGS ${file} includes REGEX "^#include \"core/")
    foreach(line IN LISTS includes)
      if(line MATCHES "^#include \"core/errors\\.h\"")
        set(target_folder errors)
      elseif(line MATCHES "^#include \"core/([a-z_]+)/")
        set(target_folder ${CMAKE_MATCH_1})
      else()
        message(FATAL_ERROR "${file}: unexpected core include: ${line}")
      endif()
      if(NOT target_folder STREQUAL folder AND NOT target_folder IN_LIST reach)
        file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${file})
        list(JOIN reach " " reach_text)
        message(FATAL_ERROR "${rel}: core/${folder} may not include core/${target_folder} "
                            "(it may include: ${reach_text}; core/CMakeLists.txt, RINGTOSS_LAYERS)")
      endif()
    endforeach()
  endforeach()

  set(target ringtoss_${folder})
  list(FILTER files INCLUDE REGEX "\\.cpp$")
  if(files)
    add_library(${target} STATIC ${files})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC PkgConfig::EIGEN3)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
  endif()
  foreach(dep IN LISTS allowed)
    if(files)
      target_link_libraries(${target} PUBLIC ringtoss_${dep})
    else()
      target_link_libraries(${target} INTERFACE ringtoss_${dep})
    endif()
  endforeach()
  if(DEFINED RINGTOSS_EXTERNAL_${folder})
    target_link_libraries(${target} ${RINGTOSS_EXTERNAL_${folder}})
  endif()
  list(APPEND RINGTOSS_CORE_TARGETS ${target})
endforeach()
target_include_directories(ringtoss_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})

# Every core folder that is not in a layer is an error (a new folder must take its place above).
file(GLOB entries LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(entry IN LISTS entries)
  if(IS_DIRECTORY ${entry})
    get_filename_component(name ${entry} NAME)
    if(NOT RINGTOSS_LAYER_${name})
      message(FATAL_ERROR "core/${name} is in no layer: add it to RINGTOSS_LAYERS in core/CMakeLists.txt")
    endif()
  endif()
endforeach()

# The whole library, for the shell and the tests.
add_library(ringtoss_core INTERFACE)
target_link_libraries(ringtoss_core INTERFACE ${RINGTOSS_CORE_TARGETS})
target_compile_definitions(ringtoss_core INTERFACE RINGTOSS_VERSION="${PROJECT_VERSION}")
