include(GoogleTest)

# mpirun's environment for the tests of label `mpi`:
# Root in CI containers; no shared-memory single copy there (no ptrace);
# idle ranks yield the cores to the working ones; ranks on this machine
# only (the isolated launcher, no ssh).
set(mpi_environment
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_mpi_yield_when_idle=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_plm=isolated")

# One executable per label; ctest -L <label> runs a layer's tests.
# Tests of labels `fluid` and `coupling` run on 2 threads: ctest reserves 2 processors for
# each, so that `ctest -j2` never oversubscribes the cores (OpenMP threads
# that wait for a core spin and slow both tests several times over).
function(sph_test_suite name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE scene_common coupling output GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/sph/src ${CMAKE_CURRENT_SOURCE_DIR})
  sph_trap_fp_exceptions(${name})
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
  unit/CheckpointTests.cpp
  unit/WallLawTests.cpp
  unit/PipelineTests.cpp
  unit/DensityDiffusionTests.cpp
  unit/FluidPairSumsTests.cpp
  unit/HydrostaticEstimateTests.cpp
)
target_link_libraries(unit_tests PRIVATE ${VTK_LIBRARIES})
sph_test_suite(fluid_tests fluid
  fluid/HydrostaticTankTests.cpp
  fluid/DamBreakTests.cpp
  fluid/DamBreakOnObstacleTests.cpp
  fluid/DfsphTests.cpp
  fluid/WaveFlumeTests.cpp
)

sph_test_suite(coupling_tests coupling
  coupling/CouplingTests.cpp
)

# Stress suite: extreme but legal settings at small resolutions (SPH_STRESS_LONG=1: finer, longer).
sph_test_suite(stress_tests stability
  stability/StressTests.cpp
)

# Every C++ source is formatted by .clang-format (tools/dev format).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
set_tests_properties(format_check PROPERTIES LABELS unit)

# The fluid core must never depend on Bullet or VTK.
add_test(NAME sph_core_has_no_bullet_or_vtk
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/sph -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreIsolation.cmake)
set_tests_properties(sph_core_has_no_bullet_or_vtk PROPERTIES LABELS unit)

# Scene executables: bad input gets a one-line error naming the flag and exit 2.
if(SPH_BUILD_SCENES)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_exit.sh)
  set(probe_files ${CMAKE_CURRENT_SOURCE_DIR}/scenes/probes)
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
    "floating-box|--box-velocity|--box-velocity 40 0 0"
    "floating-box|--box-velocity|--box-velocity 1 0"
    "dam-break|--target-density-error|--target-density-error 0"
    "floating-box|--fps|--fps 0"
    "dam-break|--threads|--threads -1"
    "floating-box|--water-depth|--water-depth 0"
    "floating-box|--box-z|--box-z 5"
    "dam-break-on-obstacle|--wet-bed|--wet-bed -0.1"
    "hydrostatic-tank|--depth|--depth -1"
    "dam-break|--alpha|--alpha -1"
    "floating-box|--tank|--tank 1 1 0"
    "hydrostatic-tank|--kernel|--kernel gauss"
    "dam-break|--end-time|--end-time 0"
    "floating-box|--box-size|--box-size 0.4 0 0.1"
    "hydrostatic-tank|--cfl|--cfl 1.5"
    "dam-break|--stiffness|--stiffness 200"
    "floating-box|--sound-speed|--sound-speed 20 --stiffness 400 --solver classic"
    "dam-break-on-obstacle|--density-tolerance|--density-tolerance 1e-4 --solver wcsph"
    "dam-break|--relaxation is an iterative solver's|--relaxation 0.7 --solver wcsph"
    "dam-break|--relaxation|--relaxation 0 --solver dfsph"
    "dam-break|--warm-start|--warm-start 1.5 --solver dfsph"
    "dam-break|--wall-repulsion-below is DFSPH's|--wall-repulsion-below 8"
    "dam-break|--wall-repulsion-below|--wall-repulsion-below -1 --solver dfsph"
    "dam-break|--force-limit|--force-limit all --solver dfsph"
    "dam-break|--pair-loops|--pair-loops simd"
    "hydrostatic-tank|--force-limit total adds an implicit solver's|--force-limit total"
    "dam-break|--rebalance-above|--rebalance-above 0.5"
    "hydrostatic-tank|--sound-speed|--sound-speed 20 --solver dfsph"
    "dam-break|--wall-friction|--wall-friction no-slip"
    "dam-break|--density-diffusion|--density-diffusion fourtakas2019"
    "hydrostatic-tank|--density-equation|--density-equation continuity --solver dfsph"
    "floating-box|--delta|--density-equation continuity --delta 0.2"
    "dam-break|--delta|--density-equation continuity --density-diffusion molteni2009 --delta 2"
    "floating-box|--max-steps|--max-steps -3"
    "dam-break|unknown flag --end-tme (did you mean --end-time?)|--end-tme 1"
    "floating-box|unknown flag --box-densty (did you mean --box-density?)|--box-densty=400"
    "dam-break-on-obstacle|probe 'P1' at (3.5, 0.471, 0.021) lies outside the tank|--probes ${probe_files}/outside-the-tank.csv"
    "dam-break-on-obstacle|line 2: a pressure probe needs z|--probes ${probe_files}/pressure-without-z.csv"
    "dam-break-on-obstacle|line 2: has 4 fields, expected 5|--probes ${probe_files}/four-fields.csv"
    "dam-break-on-obstacle|line 3: probe name 'H1' given twice|--probes ${probe_files}/name-twice.csv"
    "hydrostatic-tank|--dimensions|--dimensions 4"
    "dam-break|--dimensions|--dimensions 1"
    "dam-break-on-obstacle|--dimensions 2: dam-break-on-obstacle has no 2D form|--dimensions 2"
    "floating-box|dfsph has no 2D form yet|--dimensions 2 --solver dfsph"
    "wave-flume|--wavemaker|--wavemaker paddle"
    "wave-flume|--paddle-motion|--paddle-motion /nonexistent.csv"
    "wave-flume|--flap-hinge-z|--wavemaker flap --flap-hinge-z 0.5"
    "wave-flume|--wave-height|--wave-height 0"
    "wave-flume|--wave-period|--wave-period -1"
    "wave-flume|--wave-order|--wave-order 3"
    "wave-flume|--wave-order 2|--wavemaker flap --wave-order 2"
    "wave-flume|--tank-length|--tank-length 0"
    "wave-flume|--water-depth|--water-depth 0"
    "wave-flume|--paddle-x|--paddle-x 0.05"
    "wave-flume|--beach|--beach 3 2 0.5"
    "wave-flume|--damping-zone|--damping-zone -1 2"
    "wave-flume|--box-size|--box-size 0 0.2"
    "wave-flume|--box-center|--box-center 0.2 0.4"
    "wave-flume|--box-density|--box-density 0"
    "wave-flume|--box-density: give it once|--box-center 2 0.4 --box-center 3 0.4 --box-density 500 --box-density 600 --box-density 700"
    "wave-flume|--box-size: give it once|--box-center 2 0.4 --box-center 3 0.4 --box-size 0.3 0.2 --box-size 0.3 0.2 --box-size 0.2 0.2"
    "wave-flume|boxes 1 and 2 would start closer than dx|--box-center 2 0.4 --box-center 2.2 0.4"
    "wave-flume|--gauges|--gauges 1.0,abc"
    "wave-flume|--gauges|--gauges 99"
    "wave-flume|--dimensions 3|--dimensions 3"
    "wave-flume|--kernel-support|--kernel-support 4"
    "hydrostatic-tank|--kernel-support: only 2 with --solver dfsph|--solver dfsph --kernel-support 3"
    "hydrostatic-tank|--kernel muller: not with --solver dfsph|--solver dfsph --kernel muller"
    "hydrostatic-tank|--boundary-model|--boundary-model akinci"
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

  # tools/dev run offers only the catalog's scenes.
  add_test(NAME bad_input_dev_run_unknown_scene
    COMMAND ${check} 2 "tools/dev run: unknown scene 'reference'" ${PROJECT_SOURCE_DIR}/tools/dev run reference)
  set_tests_properties(bad_input_dev_run_unknown_scene PROPERTIES LABELS unit)
  # A probe file whose height probe leaves z empty is good input.
  add_test(NAME probes_file_height_probe_without_z_runs
    COMMAND $<TARGET_FILE:dam-break-on-obstacle> --probes ${probe_files}/good.csv --max-steps 1 --no-output)
  # More threads than cores: a warning, and the run goes on.
  add_test(NAME warns_about_more_threads_than_cores
    COMMAND ${check} 0 "warning: --threads 1024 is more than this machine's" $<TARGET_FILE:dam-break>
            --threads 1024 --max-steps 1 --no-output)
  # A --dx too fine for the memory there is (here: ulimit -v 2 GB) is refused
  # before the Simulation allocates, naming the estimate.
  add_test(NAME bad_input_dx_beyond_memory
    COMMAND bash -c "ulimit -v 2000000 && exec '${check}' 2 'GiB, more than the' '$<TARGET_FILE:floating-box>' --dx 0.004 --max-steps 1 --no-output")
  # An --out that holds another run: refused, or replaced with --overwrite.
  add_test(NAME out_folder_in_use_is_refused_or_overwritten
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_out_in_use.sh ${CMAKE_CURRENT_BINARY_DIR}/scenes/out-in-use
            $<TARGET_FILE:dam-break> --dx 0.01 --end-time 0.03 --threads 1)
  # Each validation scene plots its probes against its reference data.
  set(plots ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_plots.sh)
  set(plot_cases
    "dam-break-on-obstacle|heights.png pressures.png|--dx 0.11 --end-time 0.5 --threads 1"
    "dam-break|front.png|--dx 0.005715 --end-time 0.12 --threads 1"
    "floating-box|draft.png motion.png|--dx 0.05 --end-time 0.3 --threads 1"
    "hydrostatic-tank|floor-pressure.png|--dx 0.1 --end-time 0.3 --threads 1")
  foreach(case IN LISTS plot_cases)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 scene)
    list(GET parts 1 pngs)
    list(GET parts 2 flags)
    separate_arguments(flags)
    add_test(NAME plots_against_reference_${scene}
      COMMAND ${plots} ${CMAKE_CURRENT_BINARY_DIR}/scenes/plots-${scene} "${pngs}" $<TARGET_FILE:${scene}> ${flags})
    set_tests_properties(plots_against_reference_${scene} PROPERTIES LABELS unit)
  endforeach()
  # view.pvsm: it matches the run (files, radius dx/2, robust colour ranges,
  # camera), and Debian's ParaView GUI loads it (skipped without ParaView).
  set(view ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_view_state.sh)
  add_test(NAME view_state_matches_the_run
    COMMAND ${view} match ${CMAKE_CURRENT_BINARY_DIR}/scenes/view-match $<TARGET_FILE:floating-box>
            --dx 0.05 --end-time 0.3 --write-boundary --threads 1)
  add_test(NAME view_state_loads_in_paraview
    COMMAND ${view} paraview ${CMAKE_CURRENT_BINARY_DIR}/scenes/view-paraview $<TARGET_FILE:dam-break-on-obstacle>
            --dx 0.11 --end-time 0.2 --threads 1)
  set_tests_properties(view_state_loads_in_paraview PROPERTIES SKIP_RETURN_CODE 77)
  set_tests_properties(view_state_matches_the_run view_state_loads_in_paraview PROPERTIES LABELS unit)
  set_tests_properties(probes_file_height_probe_without_z_runs warns_about_more_threads_than_cores
    bad_input_dx_beyond_memory out_folder_in_use_is_refused_or_overwritten PROPERTIES LABELS unit)
endif()

# Identity: short runs of every scene must give the digests recorded before
# the refactors they guard (stability/state-digests.txt), on 1 and 2 threads.
if(SPH_BUILD_SCENES)
  add_executable(sph_state_digest stability/StateDigest.cpp)
  target_link_libraries(sph_state_digest PRIVATE scene_common)
  set_target_properties(sph_state_digest PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  file(STRINGS stability/state-digests.txt digest_cases REGEX "^[a-z0-9_]+\\|")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/state-digests.txt)
  foreach(case IN LISTS digest_cases)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 scene)
    list(GET parts 2 flags)
    list(GET parts 3 digest)
    separate_arguments(flags)
    add_test(NAME digest_${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_digest.sh $<TARGET_FILE:sph_state_digest> ${digest} ${scene} ${flags})
    set_tests_properties(digest_${name} PROPERTIES LABELS digest PROCESSORS 2)
    # The same digest with the pair sums one particle at a time: on a CPU with
    # AVX-512 the line above runs the vectorised sums and this one the scalar
    # loops, which must agree to the last bit (forces/FluidPairSums.hpp).
    add_test(NAME digest_scalar_${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/check_digest.sh $<TARGET_FILE:sph_state_digest> ${digest} ${scene} ${flags}
              --pair-loops scalar)
    set_tests_properties(digest_scalar_${name} PROPERTIES LABELS digest PROCESSORS 2)
  endforeach()
endif()

# Stability: checkpoints and determinism, through the scene executables.
# compare_runs compares two output folders frame by frame (positions matched
# by particle id, every array, probes.csv, bodies.csv); run_pair.sh makes the
# two runs (see its header for the modes).
if(SPH_BUILD_SCENES)
  add_executable(compare_runs stability/CompareRuns.cpp)
  target_link_libraries(compare_runs PRIVATE ${VTK_LIBRARIES})
  set(pair ${CMAKE_CURRENT_SOURCE_DIR}/stability/run_pair.sh)
  # name|mode|scene|tolerance [m]|processors|extra flags|scene flags
  set(dam_break "--dx 0.004 --end-time 0.12 --fps 50")
  set(floating_box "--dx 0.05 --end-time 0.3 --fps 25 --body-rate 100")
  # A box 3x as dense as water resting on the floor at the checkpoint:
  # Bullet's contact cache is not restored (RigidBodyState), so the resumed
  # run agrees to about 1e-4 m (measured), not bit for bit.
  set(sinking_box "--dx 0.05 --end-time 0.9 --fps 25 --box-density 3000 --water-depth 0.2")
  set(obstacle "--dx 0.055 --end-time 0.5 --fps 20")
  # The paddle mid-stroke at the checkpoint (t = 0.4 s of a 1.2 s period).
  set(flume "--dx 0.04 --end-time 0.8 --fps 25 --body-rate 100 --tank-length 3 --damping-zone 2 3 --paddle-x 0.3")
  set(pair_cases
    "resume_dam_break_wcsph|resume|dam-break|0|1|--checkpoint-every 0.04 --max-steps 500|${dam_break} --threads 1"
    "resume_dam_break_wcsph_2_threads|resume|dam-break|0|2|--checkpoint-every 0.04 --max-steps 500|${dam_break} --threads 2"
    "resume_dam_break_dfsph|resume|dam-break|0|1|--checkpoint-every 0.03 --max-steps 40|${dam_break} --solver dfsph --threads 1"
    "resume_hydrostatic_tank|resume|hydrostatic-tank|0|1|--checkpoint-every 0.05 --max-steps 150|--dx 0.05 --end-time 0.15 --threads 1"
    "resume_floating_box|resume|floating-box|1e-5|1|--checkpoint-every 0.1 --max-steps 300|${floating_box} --threads 1"
    "resume_floating_box_on_the_floor|resume|floating-box|1e-3|1|--checkpoint-every 0.5 --max-steps 1300|${sinking_box} --threads 1"
    "resume_dam_break_on_obstacle_static|resume|dam-break-on-obstacle|0|1|--checkpoint-every 0.3 --max-steps 700|${obstacle} --threads 1"
    "resume_dam_break_on_obstacle_dynamic|resume|dam-break-on-obstacle|1e-5|1|--checkpoint-every 0.3 --max-steps 700|${obstacle} --obstacle dynamic --threads 1"
    "resume_wave_flume|resume|wave-flume|1e-5|1|--checkpoint-every 0.4 --max-steps 900|${flume} --threads 1"
    "resume_dam_break_2d|resume|dam-break|0|1|--checkpoint-every 0.04 --max-steps 500|${dam_break} --dimensions 2 --threads 1"
    "repeat_dam_break_2_threads|repeat|dam-break|0|2||${dam_break} --threads 2"
    "threads_wave_flume|threads|wave-flume|0|2||${flume}"
    "threads_dam_break_wcsph|threads|dam-break|0|2||${dam_break}"
    "threads_dam_break_dfsph|threads|dam-break|0|2||${dam_break} --solver dfsph"
    "threads_floating_box|threads|floating-box|0|2||${floating_box}"
    "compare_runs_sees_a_perturbation|perturbed|dam-break|0|1|--alpha 0.1001|${dam_break} --threads 1"
  )
  foreach(case IN LISTS pair_cases)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 mode)
    list(GET parts 2 scene)
    list(GET parts 3 tolerance)
    list(GET parts 4 processors)
    list(GET parts 5 extra)
    list(GET parts 6 flags)
    separate_arguments(flags)
    add_test(NAME stability_${name}
      COMMAND ${pair} ${mode} $<TARGET_FILE:compare_runs> $<TARGET_FILE:${scene}>
              ${CMAKE_CURRENT_BINARY_DIR}/stability/${name} ${tolerance} "${extra}" -- ${flags})
    set_tests_properties(stability_${name} PROPERTIES LABELS stability PROCESSORS ${processors})
  endforeach()

  # The guard stops a run that goes wrong with exit code 3 and one diagnosis
  # line, and what was written stays valid: too little viscosity (the energy
  # check) and a speed of sound below the flow's (the runaway-speed check).
  set(blow_up ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_blow_up.sh)
  add_test(NAME stability_blow_up_keeps_output_dam_break_no_viscosity
    COMMAND ${blow_up} ${CMAKE_CURRENT_BINARY_DIR}/stability/blow-up-dam-break
            $<TARGET_FILE:dam-break> --dx 0.005715 --alpha 0 --threads 1 --fps 100)
  add_test(NAME stability_blow_up_keeps_output_tank_slow_sound
    COMMAND ${blow_up} ${CMAKE_CURRENT_BINARY_DIR}/stability/blow-up-tank
            $<TARGET_FILE:hydrostatic-tank> --dx 0.05 --sound-speed 1.5 --alpha 0.1 --threads 1 --fps 100)
  set_tests_properties(stability_blow_up_keeps_output_dam_break_no_viscosity stability_blow_up_keeps_output_tank_slow_sound
    PROPERTIES LABELS stability)
  if(SPH_WITH_MPI)  # the same on 2 ranks: every rank stops at the same step, rank 0 says it once
    add_test(NAME mpi_blow_up_keeps_output_dam_break_no_viscosity
      COMMAND ${blow_up} ${CMAKE_CURRENT_BINARY_DIR}/mpi/blow-up-dam-break
              ${MPIEXEC_EXECUTABLE} --quiet --oversubscribe -np 2 $<TARGET_FILE:dam-break> --dx 0.005715 --alpha 0
              --threads 1 --fps 100)
    add_test(NAME mpi_blow_up_keeps_output_tank_slow_sound
      COMMAND ${blow_up} ${CMAKE_CURRENT_BINARY_DIR}/mpi/blow-up-tank
              ${MPIEXEC_EXECUTABLE} --quiet --oversubscribe -np 2 $<TARGET_FILE:hydrostatic-tank> --dx 0.05
              --sound-speed 1.5 --alpha 0.1 --threads 1 --fps 100)
    set_tests_properties(mpi_blow_up_keeps_output_dam_break_no_viscosity mpi_blow_up_keeps_output_tank_slow_sound
      PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 600 ENVIRONMENT "${mpi_environment}")
  endif()

  # SIGTERM and SIGINT stop a run after a whole step with a checkpoint, a
  # run.json marked interrupted and exit 143/130; --resume then gives the
  # uninterrupted run's output.
  set(interrupt ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_interrupt.sh)
  add_test(NAME stability_sigterm_checkpoints_and_resumes_dam_break
    COMMAND ${interrupt} $<TARGET_FILE:compare_runs> $<TARGET_FILE:dam-break>
            ${CMAKE_CURRENT_BINARY_DIR}/stability/sigterm-dam-break TERM 143 0 -- --dx 0.004 --end-time 0.3 --fps 50 --threads 1)
  add_test(NAME stability_sigint_checkpoints_and_resumes_floating_box
    COMMAND ${interrupt} $<TARGET_FILE:compare_runs> $<TARGET_FILE:floating-box>
            ${CMAKE_CURRENT_BINARY_DIR}/stability/sigint-floating-box INT 130 1e-5 -- --dx 0.05 --end-time 0.6 --fps 25 --body-rate 100 --threads 1)
  # A write that fails mid-run (a full disk) ends in one line and exit 4.
  add_test(NAME stability_write_failure_is_one_line
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_write_failure.sh ${CMAKE_CURRENT_BINARY_DIR}/stability/write-failure 50
            $<TARGET_FILE:dam-break> --dx 0.004 --end-time 0.3 --fps 50 --threads 1)
  add_test(NAME stability_output_folder_removed_is_one_line
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenes/check_folder_removed.sh ${CMAKE_CURRENT_BINARY_DIR}/stability/folder-removed
            $<TARGET_FILE:dam-break> --dx 0.004 --end-time 0.3 --fps 50 --threads 1 --no-plots)
  set_tests_properties(stability_sigterm_checkpoints_and_resumes_dam_break stability_sigint_checkpoints_and_resumes_floating_box
    stability_write_failure_is_one_line stability_output_folder_removed_is_one_line PROPERTIES LABELS stability)

  # Stress sweep: a fixed subset of tools/stress_sweep.py's random flag combinations;
  # every run must end held (exit 0), refused (exit 2, one line) or stopped
  # (exit 3, one-line diagnosis): never a crash, a signal or a hang.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME stability_stress_sweep_subset
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/stress_sweep.py --build-dir ${PROJECT_BINARY_DIR}
            --count 4 --seed 7 --timeout 120 --check)
  set_tests_properties(stability_stress_sweep_subset PROPERTIES LABELS stability TIMEOUT 600)

  # Bad --resume / --checkpoint-every input: one line naming the problem, exit 2.
  set(fixture ${CMAKE_CURRENT_BINARY_DIR}/stability/bad-resume)
  add_test(NAME stability_bad_resume_setup
    COMMAND bash -c "rm -rf '${fixture}' && '$<TARGET_FILE:dam-break>' ${dam_break} --threads 1 --checkpoint-every 0.01 --max-steps 200 --out '${fixture}/good' >/dev/null 2>&1 && mkdir -p '${fixture}/truncated' '${fixture}/flipped' && head -c 3000 '${fixture}/good/checkpoint.bin' >'${fixture}/truncated/checkpoint.bin' && cp '${fixture}/good/checkpoint.bin' '${fixture}/flipped/' && printf X | dd of='${fixture}/flipped/checkpoint.bin' bs=1 seek=5000 conv=notrunc 2>/dev/null")
  set_tests_properties(stability_bad_resume_setup PROPERTIES LABELS stability FIXTURES_SETUP bad_resume)
  separate_arguments(dam_break_flags UNIX_COMMAND "${dam_break}")
  set(bad_resume_cases
    "missing|dam-break|no checkpoint|--resume ${fixture}/none"
    "wrong_scene|hydrostatic-tank|belongs to scene dam-break|--resume ${fixture}/good"
    "other_dx|dam-break|--dx|--resume ${fixture}/good --dx 0.005 --end-time 0.12 --fps 50"
    "other_solver|dam-break|--solver|--resume ${fixture}/good ${dam_break} --solver dfsph"
    "truncated|dam-break|truncated|--resume ${fixture}/truncated ${dam_break}"
    "flipped_byte|dam-break|hash mismatch|--resume ${fixture}/flipped ${dam_break}"
    "no_output|dam-break|--no-output|--resume ${fixture}/good ${dam_break} --no-output"
    "checkpoint_no_output|dam-break|--no-output|--checkpoint-every 0.1 --no-output"
    "checkpoint_zero|dam-break|--checkpoint-every|--checkpoint-every 0"
  )
  foreach(case IN LISTS bad_resume_cases)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 scene)
    list(GET parts 2 text)
    list(GET parts 3 flags)
    separate_arguments(flags)
    add_test(NAME stability_bad_resume_${name}
      COMMAND ${check} 2 "${text}" $<TARGET_FILE:${scene}> ${flags} --max-steps 1
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(stability_bad_resume_${name} PROPERTIES LABELS stability FIXTURES_REQUIRED bad_resume)
  endforeach()
endif()

# MPI: scenes on 1, 2 and 4 ranks (oversubscribed on a 2-core machine)
# against one process, particle by particle (tests/mpi/MpiEquivalence.cpp).
if(SPH_WITH_MPI)
  add_executable(mpi_equivalence mpi/MpiEquivalence.cpp)
  target_link_libraries(mpi_equivalence PRIVATE scene_common coupling output)
  sph_trap_fp_exceptions(mpi_equivalence)
  # name|ranks|steps|scene and flags|position tolerance [m]|wall force
  # tolerance (of the largest). The sums of neighbours run in another order
  # on N ranks (other lists, ghosts last), so the results differ from one
  # process's in the last bits:
  # - 1 rank goes through the decomposition and must match bit for bit;
  # - wcsph: 16 float ulps of the scene's largest coordinate L (the tank),
  #   16 * 2^-23 * 2^floor(log2 L): 1e-6 m for dam-break (L = 0.57 m),
  #   and hydrostatic-tank (L = 0.5 m), 2e-6 m for floating-box (L = 1 m),
  #   4e-6 m for dam-break-on-obstacle (L = 3.2 m);
  # - dfsph stops its Jacobi iterations at a tolerance: a round-off change
  #   can end a step one iteration sooner or later, moving particles by about
  #   eta h per step, 1e-4 * 0.004 m * 50 steps = 2e-5 m.
  # - wall forces are pressure forces, and the EOS turns a density change
  #   into a pressure change c0^2 / (g H) = 100 times larger relative to the
  #   hydrostatic pressure: the density round-off of each case (3e-6 in the
  #   dam break and the tank, 1e-5 with the obstacle, 2e-5 around the box, measured) times
  #   100, times 3 for other rank counts and rebalances; DFSPH's pressure is
  #   solved, not taken from the EOS, and its iteration count may differ
  #   (above): 2e-3.
  # - rebalance: --rebalance-above 1 moves the borders at every step, and
  #   the walls with them (the wall exchange between ranks).
  # The figures measured are in docs/scaling.md.
  set(mpi_cases
    "dam-break-wcsph|1|50|dam-break --dx 0.004 --solver wcsph|0|0"
    "dam-break-wcsph|2|50|dam-break --dx 0.004 --solver wcsph|1e-6|1e-3"
    "dam-break-wcsph|4|50|dam-break --dx 0.004 --solver wcsph|1e-6|1e-3"
    "dam-break-rebalance|4|50|dam-break --dx 0.004 --solver wcsph --rebalance-above 1|1e-6|1e-3"
    "dam-break-dfsph|2|50|dam-break --dx 0.004 --solver dfsph|2e-5|2e-3"
    "dam-break-dfsph|4|50|dam-break --dx 0.004 --solver dfsph|2e-5|2e-3"
    "floating-box|2|300|floating-box --dx 0.04|2e-6|6e-3"
    "dam-break-on-obstacle|2|50|dam-break-on-obstacle|4e-6|3e-3"
    "hydrostatic-tank|2|100|hydrostatic-tank --dx 0.04|1e-6|1e-3"
  )
  foreach(case IN LISTS mpi_cases)
    string(REPLACE "|" ";" fields "${case}")
    list(GET fields 0 name)
    list(GET fields 1 ranks)
    list(GET fields 2 steps)
    list(GET fields 3 command)
    list(GET fields 4 tolerance)
    list(GET fields 5 wall_tolerance)
    separate_arguments(command)
    add_test(NAME mpi_${name}_np${ranks}
      COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${ranks} $<TARGET_FILE:mpi_equivalence> ${command}
              --threads 1 --steps ${steps} --position-tolerance ${tolerance}
              --wall-force-tolerance ${wall_tolerance})
    set_tests_properties(mpi_${name}_np${ranks} PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 600
      ENVIRONMENT "${mpi_environment}")
  endforeach()
  if(SPH_BUILD_SCENES)
    # A whole default run on 2 ranks against one process, through the scene
    # executable: the scene's own validation metric within a small part of
    # its error against the experiment (dam-break: front RMS 0.17 Z; the
    # ranks may differ by 0.01 Z), the .pvtp frames and run.json.
    add_test(NAME mpi_scene_dam_break_np2
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_scene_run.sh 2 0.01 front_rms_error_Z ${CMAKE_BINARY_DIR} dam-break)
    # Bad input on several ranks: one line, exit 2, no hang.
    add_test(NAME mpi_bad_input_empty_rank
      COMMAND ${check} 2 "12 ranks for 10 fluid particles leave rank"
              ${MPIEXEC_EXECUTABLE} --quiet --oversubscribe -np 12 $<TARGET_FILE:dam-break>
              --dx 0.02 --column-width 0.04 --column-height 0.1 --no-output)
    # Checkpoints on 2 ranks: a run stopped and resumed on 2 ranks writes the
    # same frames and probes, bit for bit, as one that was not; another rank
    # count is refused with one line.
    file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi/dam-break-on-2-ranks
      CONTENT "#!/bin/sh\nexec ${MPIEXEC_EXECUTABLE} --quiet --oversubscribe -np 2 $<TARGET_FILE:dam-break> \"$@\"\n"
      FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
    add_test(NAME mpi_resume_dam_break_np2
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stability/run_pair.sh resume $<TARGET_FILE:compare_runs>
              ${CMAKE_CURRENT_BINARY_DIR}/mpi/dam-break-on-2-ranks ${CMAKE_CURRENT_BINARY_DIR}/mpi/resume 0
              "--checkpoint-every 0.05 --max-steps 2000" -- --dx 0.004 --threads 1 --no-plots)
    add_test(NAME mpi_resume_needs_the_same_ranks
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_resume_ranks.sh ${CMAKE_CURRENT_BINARY_DIR}/mpi/resume-ranks
              ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:dam-break> --dx 0.004 --threads 1 --no-plots)
    set_tests_properties(mpi_resume_dam_break_np2 mpi_resume_needs_the_same_ranks PROPERTIES
      LABELS mpi PROCESSORS 2 TIMEOUT 600 ENVIRONMENT "${mpi_environment}")
    # A failure on one rank ends all of them, with one line naming it.
    add_test(NAME mpi_rank_failure_ends_every_rank
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/check_rank_failure.sh ${CMAKE_CURRENT_BINARY_DIR}/mpi/rank-failure
              ${MPIEXEC_EXECUTABLE} --quiet --oversubscribe -np 2 $<TARGET_FILE:dam-break> --dx 0.004 --threads 1
              --no-plots)
    set_tests_properties(mpi_scene_dam_break_np2 mpi_bad_input_empty_rank mpi_rank_failure_ends_every_rank PROPERTIES
      LABELS mpi PROCESSORS 2 TIMEOUT 600 ENVIRONMENT "${mpi_environment}")
  endif()
endif()
