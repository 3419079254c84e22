find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: fast, in the default suite.
add_executable(unit_tests kernel_test.cpp operators_test.cpp neighbours_test.cpp profiles_test.cpp
                          output_test.cpp amg_test.cpp
  sparse_solver_test.cpp coupling_test.cpp
  elastic_test.cpp
  suspension_test.cpp
  scene_test.cpp settings_test.cpp lattice_case_test.cpp pressure_history_test.cpp
  prescribed_motion_test.cpp wave_theory_test.cpp damping_zone_test.cpp)
target_link_libraries(unit_tests PRIVATE isph_scene isph_core GTest::gtest_main)
# amg_test.cpp and sparse_solver_test.cpp test libisph's internal linear solvers.
target_include_directories(unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/libisph/src)
target_compile_definitions(unit_tests PRIVATE ISPH_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
gtest_discover_tests(unit_tests TEST_FILTER "-*Validation*" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(unit_tests TEST_FILTER "*Validation*" TEST_PREFIX "validation." PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)

# libgeom: meshes, checks, seeding, mass properties.
add_executable(geom_tests geom_test.cpp)
target_link_libraries(geom_tests PRIVATE isph_geom GTest::gtest_main)
target_compile_definitions(geom_tests PRIVATE ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(geom_tests DISCOVERY_TIMEOUT 60)
add_executable(seeding_tests seeding_test.cpp)
target_link_libraries(seeding_tests PRIVATE isph_scene isph_geom GTest::gtest_main)
target_compile_definitions(seeding_tests PRIVATE ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(seeding_tests DISCOVERY_TIMEOUT 60)

# The renderer (headless OSMesa).
add_executable(render_tests render_test.cpp plot_test.cpp surface_test.cpp)
target_link_libraries(render_tests PRIVATE isph_render GTest::gtest_main)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# Physics tests: whole simulations against exact or published answers, their cases built with
# libisph alone (isph/core/lattice_case.hpp).
add_executable(physics_tests hydrostatic_test.cpp poiseuille_test.cpp bingham_test.cpp dam_break_test.cpp
  elastic_layer_test.cpp rigid_test.cpp wall_condition_test.cpp dormant_walls_test.cpp
  removal_test.cpp wall_function_test.cpp moving_walls_test.cpp)
target_link_libraries(physics_tests PRIVATE isph_core fmt::fmt GTest::gtest_main)
target_compile_definitions(physics_tests PRIVATE ISPH_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
gtest_discover_tests(physics_tests TEST_FILTER "-*Validation*" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(physics_tests TEST_FILTER "*Validation*" TEST_PREFIX "validation." PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)

# The shipped scenes run (assets/scenes, read by the scene reader): published cases, checkpoints,
# the wall's active set, the structures' metrics.
add_executable(scene_case_tests louvain_test.cpp checkpoint_test.cpp active_set_test.cpp
  wall_pressure_test.cpp metrics_test.cpp waves_test.cpp)
target_link_libraries(scene_case_tests PRIVATE isph_metrics isph_scene isph_core fmt::fmt GTest::gtest_main)
target_compile_definitions(scene_case_tests PRIVATE ISPH_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
  ISPH_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
gtest_discover_tests(scene_case_tests TEST_FILTER "-*Validation*" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(scene_case_tests TEST_FILTER "*Validation*" TEST_PREFIX "validation." PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)

# The command line: exit codes and outputs of `isph run` on a short scene.
add_test(NAME cli.run_writes_outputs
  COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DSCENE=${PROJECT_SOURCE_DIR}/assets/scenes/dam_break_2d.yaml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_run -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_run.cmake)
add_test(NAME cli.mesh_check_and_seed
  COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DASSETS=${PROJECT_SOURCE_DIR}/assets
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_geometry -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_geometry.cmake)
add_test(NAME cli.compare_designs
  COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_compare
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_compare.cmake)
add_test(NAME cli.validation_report
  COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_report
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_report.cmake)
add_test(NAME docs.readme_keys
  COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_keys.cmake)
add_test(NAME docs.readme_images
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_images.cmake)
# Checkpoint and restart: runs stopped by SIGTERM and SIGKILL, continued, equal the whole run.
add_test(NAME cli.restart_water
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_restart.sh $<TARGET_FILE:isph>
          ${PROJECT_SOURCE_DIR}/assets/scenes/dam_break_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_restart_water
          --set dx=0.004 --set time.end=0.2)
add_test(NAME cli.restart_soil_structure
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_restart.sh $<TARGET_FILE:isph>
          ${PROJECT_SOURCE_DIR}/assets/scenes/seawall_on_soil_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_restart_soil
          --set dx=0.02 --set time.end=0.6)
add_test(NAME soak.kill_stress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_kill_stress.sh $<TARGET_FILE:isph> 30)
set_tests_properties(soak.kill_stress PROPERTIES LABELS soak)

# libFuzzer targets (scripts/fuzz.sh builds them with clang and runs them, label fuzz): the scene
# parser and the mesh loader, each for ISPH_FUZZ_SECONDS, from the seeds in assets/.
if(ISPH_FUZZ)
  set(ISPH_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test runs")
  add_executable(scene_fuzz fuzz/scene_fuzz.cpp)
  target_link_libraries(scene_fuzz PRIVATE isph_scene)
  add_executable(mesh_fuzz fuzz/mesh_fuzz.cpp)
  target_link_libraries(mesh_fuzz PRIVATE isph_geom)
  foreach(t scene mesh)
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz.${t}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh $<TARGET_FILE:${t}_fuzz> ${t}
              ${ISPH_FUZZ_SECONDS} ${PROJECT_SOURCE_DIR}/assets ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${t})
    set_tests_properties(fuzz.${t} PROPERTIES LABELS fuzz
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  endforeach()
endif()
add_test(NAME soak.long_runs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soak.sh $<TARGET_FILE:isph> ${CMAKE_CURRENT_BINARY_DIR}/soak)
set_tests_properties(soak.long_runs PROPERTIES LABELS soak TIMEOUT 7200)

# Every test that starts ranks starts them through tests/mpiexec_confined.sh (the ranks on one CPU
# of their own, yielding it to one another: beside any other work, ranks that poll crawl), with
# this environment: Open MPI refuses root unless told (CI runs as root); one thread a rank.
set(ISPH_MPIEXEC ${CMAKE_CURRENT_SOURCE_DIR}/mpiexec_confined.sh)
set(ISPH_MPI_ENV "ISPH_MPIEXEC=${MPIEXEC_EXECUTABLE};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")

# What runs on several ranks (the domain decomposition, CG with AMG over the ranks), on 1, 2 and 3
# ranks (3 on the 2 cores of CI: oversubscribed).
add_executable(mpi_tests mpi_main.cpp decomposition_test.cpp distributed_amg_cg_test.cpp
                         distributed_output_test.cpp distributed_poisson_test.cpp
                         distributed_step_test.cpp)
target_link_libraries(mpi_tests PRIVATE isph_core GTest::gtest)
target_include_directories(mpi_tests PRIVATE ${PROJECT_SOURCE_DIR}/libisph/src)
foreach(ranks 1 2 3)
  add_test(NAME mpi.np${ranks}
           COMMAND ${ISPH_MPIEXEC} -n ${ranks} --oversubscribe
                   $<TARGET_FILE:mpi_tests>)
  # A hang guard: 3 oversubscribed ranks took 40 s beside a two-job build and over 120 s beside
  # the build and two other tests (measured 2026-12-24); a busy machine must not fail them.
  set_tests_properties(mpi.np${ranks} PROPERTIES TIMEOUT 300 LABELS mpi
    ENVIRONMENT "${ISPH_MPI_ENV}")
endforeach()

# `isph run` under mpiexec on 2 ranks against one rank, and a setting refused on several ranks.
add_test(NAME mpi.cli_run_on_two_ranks
  COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DMPIEXEC=${ISPH_MPIEXEC}
          -DSCENE=${PROJECT_SOURCE_DIR}/assets/scenes/dam_break_2d.yaml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_ranks -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_ranks.cmake)
set_tests_properties(mpi.cli_run_on_two_ranks PROPERTIES TIMEOUT 300 LABELS mpi
  ENVIRONMENT "${ISPH_MPI_ENV}")

# A run killed inside its HDF5 writes (a preloaded shim).
add_library(kill_in_write MODULE kill_in_write.c)
target_link_libraries(kill_in_write PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME cli.kill_in_write
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_kill_in_write.sh $<TARGET_FILE:isph> $<TARGET_FILE:kill_in_write>
          ${PROJECT_SOURCE_DIR}/assets/scenes/dam_break_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_kill_in_write)

# ParaView opens the frames (label paraview, apart from the default suite; where pvpython is
# installed: Debian's paraview and python3-paraview).
find_program(PVPYTHON pvpython)
if(PVPYTHON)
  foreach(case dam_break_2d: dam_break_elastic_bed_2d: louvain_2d: seawall_on_soil_3d:0.04)
    string(REPLACE ":" ";" parts "${case}")
    list(GET parts 0 scene)
    list(LENGTH parts n)
    set(dx)
    if(n GREATER 1)
      list(GET parts 1 dx)
    endif()
    add_test(NAME paraview.reads_${scene}
      COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DPVPYTHON=${PVPYTHON} -DDX=${dx}
              -DSCENE=${PROJECT_SOURCE_DIR}/assets/scenes/${scene}.yaml
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/paraview/${scene} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_paraview.cmake)
    set_tests_properties(paraview.reads_${scene} PROPERTIES LABELS paraview TIMEOUT 300)
  endforeach()
endif()

# isph run --ranks N: the launch line it hands mpiexec (a stand-in), and its exit codes.
add_test(NAME cli.ranks_flag
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_ranks_flag.sh $<TARGET_FILE:isph>
          ${PROJECT_SOURCE_DIR}/assets/scenes/dam_break_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_ranks_flag)

# The same bytes on 1, 2 and 3 threads, and stopped on 1 and restarted on 2 (about 50 steps each).
add_test(NAME cli.threads_dam_break
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_threads.sh $<TARGET_FILE:isph>
          ${PROJECT_SOURCE_DIR}/assets/scenes/dam_break_2d.yaml 0.03 ${CMAKE_CURRENT_BINARY_DIR}/cli_threads_dam_break)
add_test(NAME cli.threads_seawall_on_soil
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_threads.sh $<TARGET_FILE:isph>
          ${PROJECT_SOURCE_DIR}/assets/scenes/seawall_on_soil_2d.yaml 0.075 ${CMAKE_CURRENT_BINARY_DIR}/cli_threads_seawall_on_soil)

# Every CSV read by pandas and numpy with their default options, and the frames by h5py
# (scripts/read_frames.py), with Debian's Python (python3-pandas, python3-numpy, python3-h5py):
# the first python3 that has them, /usr/bin's before one of a pyenv or a virtual environment.
foreach(candidate /usr/bin/python3 python3)
  find_program(ISPH_PYTHON_${candidate} NAMES ${candidate} NO_CACHE)
  set(python ${ISPH_PYTHON_${candidate}})
  if(python)
    execute_process(COMMAND ${python} -c "import pandas, numpy, h5py" RESULT_VARIABLE rc
                    OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(ISPH_PYTHON ${python})
      break()
    endif()
  endif()
endforeach()
if(ISPH_PYTHON)
  add_test(NAME cli.csv_and_frames_read_by_python
    COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DPYTHON=${ISPH_PYTHON}
            -DCSV_READERS=${CMAKE_CURRENT_SOURCE_DIR}/csv_readers.py
            -DREAD_FRAMES=${PROJECT_SOURCE_DIR}/scripts/read_frames.py
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_csv_readers -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_csv_readers.cmake)
  set_tests_properties(cli.csv_and_frames_read_by_python PROPERTIES TIMEOUT 300
                       FIXTURES_SETUP csv_runs)
  if(PVPYTHON) # and ParaView's CSV reader on the same CSVs (label paraview, as the frames')
    add_test(NAME paraview.reads_every_csv
      COMMAND ${PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview_csv_check.py 15
              ${CMAKE_CURRENT_BINARY_DIR}/cli_csv_readers/cmp)
    set_tests_properties(paraview.reads_every_csv PROPERTIES LABELS paraview TIMEOUT 300
                         FIXTURES_REQUIRED csv_runs)
  endif()
else()
  add_test(NAME cli.csv_and_frames_read_by_python
    COMMAND ${CMAKE_COMMAND} -E echo "no python3 with pandas, numpy and h5py: install python3-pandas python3-numpy python3-h5py (scripts/install-deps.sh)")
  set_tests_properties(cli.csv_and_frames_read_by_python PROPERTIES WILL_FAIL ON)
endif()

# The installed CMake package and a consumer of it (a build of its own, about a minute).
add_test(NAME package.consumer_builds_and_runs
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package_test -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package.consumer_builds_and_runs PROPERTIES TIMEOUT 600 LABELS package)

# A rank killed in the middle of a run over 2 ranks.
add_test(NAME mpi.cli_rank_killed
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_rank_killed.sh ${ISPH_MPIEXEC} $<TARGET_FILE:isph>
          ${PROJECT_SOURCE_DIR}/assets/scenes/dam_break_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_rank_killed)
set_tests_properties(mpi.cli_rank_killed PROPERTIES TIMEOUT 300 LABELS mpi
  ENVIRONMENT "${ISPH_MPI_ENV}")

# The issue's shipped scenes over short runs on 2 ranks against one: water over Bingham soil, a
# free seawall on soil, the elastic bed.
foreach(case louvain_2d:0.1 seawall_on_soil_2d:0.1 dam_break_elastic_bed_2d:0.05)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 scene)
  list(GET parts 1 end)
  add_test(NAME mpi.scene_on_two_ranks.${scene}
    COMMAND ${CMAKE_COMMAND} -DISPH=$<TARGET_FILE:isph> -DMPIEXEC=${ISPH_MPIEXEC}
            -DSCENE=${PROJECT_SOURCE_DIR}/assets/scenes/${scene}.yaml -DEND=${end}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scene_ranks/${scene}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_scene_ranks.cmake)
  set_tests_properties(mpi.scene_on_two_ranks.${scene} PROPERTIES TIMEOUT 600 LABELS mpi
    ENVIRONMENT "${ISPH_MPI_ENV}")
endforeach()
