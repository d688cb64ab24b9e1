# Fails if any file under SOURCE_DIR includes Bullet or VTK headers or names
# their types (bt*, vtk*).
file(GLOB_RECURSE sources "${SOURCE_DIR}/*.hpp" "${SOURCE_DIR}/*.cpp" "${SOURCE_DIR}/CMakeLists.txt")
set(offenders "")
foreach(source IN LISTS sources)
  file(STRINGS "${source}" hits REGEX "(#include[ \t]*[<\"](bt|vtk|Bullet|LinearMath|BulletDynamics|BulletCollision))|[^a-zA-Z_](bt[A-Z][a-zA-Z]+|vtk[A-Z][a-zA-Z]+)|BULLET|VTK::")
  if(hits)
    list(APPEND offenders "${source}: ${hits}")
  endif()
endforeach()
if(offenders)
  message(FATAL_ERROR "sph/ must not know Bullet or VTK:\n${offenders}")
endif()
message(STATUS "sph/ is free of Bullet and VTK (${CMAKE_ARGV0})")
