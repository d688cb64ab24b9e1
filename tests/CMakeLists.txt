include(GoogleTest)

# One executable per label; ctest -L <label> runs a layer's tests.
# Tests of labels `fluid` and `coupling` run on 2 threads: ctest reserves 2 processors for
# each, so that `ctest -j2` never oversubscribes the cores (OpenMP threads
# that wait for a core spin and slow both tests several times over).
function(sph_test_suite name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE scene_common coupling output GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/sph/src ${CMAKE_CURRENT_SOURCE_DIR})
  set(processors 1)
  if(label STREQUAL "fluid" OR label STREQUAL "coupling")
    set(processors 2)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} PROCESSORS ${processors} DISCOVERY_TIMEOUT 60)
endfunction()

sph_test_suite(unit_tests unit
  unit/KernelTests.cpp
  unit/NeighborSearchTests.cpp
  unit/ParticleStoreTests.cpp
  unit/EquationOfStateTests.cpp
  unit/BoundaryTests.cpp
  unit/OutputTests.cpp
  unit/ConvexHullTests.cpp
  unit/ParameterChoiceTests.cpp
)
target_link_libraries(unit_tests PRIVATE ${VTK_LIBRARIES})
sph_test_suite(fluid_tests fluid
  fluid/HydrostaticTankTests.cpp
  fluid/DamBreakTests.cpp
  fluid/DamBreakOnObstacleTests.cpp
  fluid/DfsphTests.cpp
)

sph_test_suite(coupling_tests coupling
  coupling/CouplingTests.cpp
)

# The fluid core must never depend on Bullet or VTK.
add_test(NAME sph_core_has_no_bullet_or_vtk
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/sph -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreIsolation.cmake)
set_tests_properties(sph_core_has_no_bullet_or_vtk PROPERTIES LABELS unit)

# Scene executables: bad input gets a one-line error naming the flag and exit 2.
if(SPH_BUILD_SCENES)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_exit.sh)
  set(bad_input_cases
    "hydrostatic-tank|--dx|--dx 0"
    "hydrostatic-tank|--dx|--dx -0.01"
    "hydrostatic-tank|--end-time|--end-time -1"
    "hydrostatic-tank|--eos|--eos ideal"
    "hydrostatic-tank|--dx|--dx 0.3"
    "hydrostatic-tank|--bogus|--bogus"
    "dam-break|--solver|--solver sph"
    "dam-break|--column-width|--column-width 0"
    "dam-break|--tank-length|--tank-length 0.05"
    "dam-break|--out|--out /proc/forbidden"
    "dam-break-on-obstacle|--column|--column 4 1 0.5"
    "dam-break-on-obstacle|--obstacle-center|--obstacle-center 3.2 0.5"
    "dam-break-on-obstacle|--probes|--probes /nonexistent.csv"
    "dam-break-on-obstacle|--tank|--tank 1 1"
    "dam-break-on-obstacle|--obstacle|--obstacle wobbly"
    "dam-break-on-obstacle|--obstacle-density|--obstacle dynamic --obstacle-density 0"
    "dam-break-on-obstacle|--obstacle-density|--obstacle dynamic --obstacle-density 30000"
    "dam-break-on-obstacle|--body-rate|--body-rate -5"
    "floating-box|--boxes|--boxes 10 --box-size 0.08 0.3 0.1 --dx 0.04"
    "floating-box|--box-density|--box-density 0"
    "floating-box|--tilt|--tilt 120"
    "dam-break|--target-density-error|--target-density-error 0"
    "hydrostatic-tank|--cfl|--cfl 1.5"
    "dam-break|--stiffness|--stiffness 200"
    "floating-box|--sound-speed|--sound-speed 20 --stiffness 400 --solver classic"
    "dam-break-on-obstacle|--density-tolerance|--density-tolerance 1e-4 --solver wcsph"
    "hydrostatic-tank|--sound-speed|--sound-speed 20 --solver dfsph"
  )
  set(index 0)
  foreach(case IN LISTS bad_input_cases)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 scene)
    list(GET parts 1 text)
    list(GET parts 2 flags)
    separate_arguments(flags)
    math(EXPR index "${index} + 1")
    add_test(NAME bad_input_${scene}_${index}
      COMMAND ${check} 2 "${text}" $<TARGET_FILE:${scene}> ${flags} --max-steps 1
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(bad_input_${scene}_${index} PROPERTIES LABELS unit)
  endforeach()
endif()
