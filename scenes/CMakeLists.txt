# The scene runner and the scene declarations, shared by the executables, the
# tests and the benchmarks.
# Every .cpp of the runner and of the scene folders (a scene is a folder:
# its declaration and the validation beside it).
file(GLOB scene_sources CONFIGURE_DEPENDS runner/*.cpp */*.cpp)
add_library(scene_common SceneCatalog.cpp ${scene_sources})
# Reference data copied into the repository, with its citations.
target_compile_definitions(scene_common PRIVATE SPH_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
                                                SPH_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
file(GLOB scene_entries LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(scene_folders "")
foreach(entry IN LISTS scene_entries)
  if(IS_DIRECTORY ${entry} AND NOT entry MATCHES "/reference$")
    list(APPEND scene_folders ${entry})
  endif()
endforeach()
target_include_directories(scene_common PUBLIC . ${scene_folders})
target_link_libraries(scene_common PUBLIC sph coupling output CLI11::CLI11 nlohmann_json::nlohmann_json)

# run.json's "made": the commit the build was configured at (re-read when
# HEAD moves) and the build type.
set(SPH_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE SPH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT SPH_GIT_COMMIT)
    set(SPH_GIT_COMMIT "unknown")
  endif()
  if(EXISTS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
  endif()
endif()
set_source_files_properties(runner/SceneApplication.cpp PROPERTIES
  COMPILE_DEFINITIONS "SPH_GIT_COMMIT=\"${SPH_GIT_COMMIT}\";SPH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")

# One executable per scene of the catalog, all from main.cpp: the names are
# read from SceneCatalog.cpp's lines {"name", &make<...>}.
file(STRINGS SceneCatalog.cpp catalog_lines REGEX "^ *\\{\"[a-z0-9-]+\", &make<")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS SceneCatalog.cpp)
set(SPH_SCENES "")
foreach(line IN LISTS catalog_lines)
  string(REGEX MATCH "\"([a-z0-9-]+)\"" _ "${line}")
  list(APPEND SPH_SCENES ${CMAKE_MATCH_1})
endforeach()
set(SPH_SCENES ${SPH_SCENES} PARENT_SCOPE)
if(SPH_BUILD_SCENES)
  foreach(scene IN LISTS SPH_SCENES)
    add_executable(${scene} main.cpp)
    target_compile_definitions(${scene} PRIVATE SPH_SCENE_NAME="${scene}")
    target_link_libraries(${scene} PRIVATE scene_common)
    sph_trap_fp_exceptions(${scene})
    set_target_properties(${scene} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/scenes)
  endforeach()
endif()
