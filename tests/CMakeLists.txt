include(GoogleTest)

# One executable per label; ctest -L <label> runs a layer's tests.
# Tests of label `fluid` run on 2 threads: ctest reserves 2 processors for
# each, so that `ctest -j2` never oversubscribes the cores (OpenMP threads
# that wait for a core spin and slow both tests several times over).
function(sph_test_suite name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE scene_common coupling output GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/sph/src ${CMAKE_CURRENT_SOURCE_DIR})
  set(processors 1)
  if(label STREQUAL "fluid")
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
)
target_link_libraries(unit_tests PRIVATE ${VTK_LIBRARIES})
sph_test_suite(fluid_tests fluid
  fluid/HydrostaticTankTests.cpp
  fluid/DamBreakTests.cpp
)

# The fluid core must never depend on Bullet or VTK.
add_test(NAME sph_core_has_no_bullet_or_vtk
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/sph -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreIsolation.cmake)
set_tests_properties(sph_core_has_no_bullet_or_vtk PROPERTIES LABELS unit)
