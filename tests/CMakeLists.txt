find_package(GTest REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)  # the neighbour list's test builds it in a team
include(GoogleTest)

add_executable(regolith_unit_tests
  unit/brute_force_failure.cpp
  unit/test_asteroid_regolith.cpp
  unit/test_bond_number.cpp
  unit/test_cpu_pinning.cpp
  unit/test_csv_reader.cpp
  unit/test_failed_region.cpp
  unit/test_free_cores.cpp
  unit/test_failure_spin.cpp
  unit/test_first_failure.cpp
  unit/test_fission_orbit.cpp
  unit/test_lcdb_catalog.cpp
  unit/test_onset_criterion.cpp
  unit/test_output_folder.cpp
  unit/test_phase_diagram.cpp
  unit/test_polyhedron.cpp
  unit/test_record_format.cpp
  unit/test_sin_cos.cpp
  unit/test_spin_rate.cpp
)
target_link_libraries(regolith_unit_tests PRIVATE regolith_theory regolith_io regolith_lune regolith_shape regolith_bench_pinning GTest::gtest_main regolith_warnings)
target_compile_definitions(regolith_unit_tests PRIVATE REGOLITH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(regolith_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(regolith_physics_tests
  physics/test_batch_gather.cpp
  physics/test_box_energy.cpp
  physics/test_checkpoint.cpp
  physics/test_cohesive_pair.cpp
  physics/test_contact_batch.cpp
  physics/test_damped_pile.cpp
  physics/test_jkr_adhesion.cpp
  physics/test_lune_building_blocks.cpp
  physics/test_lune_scenario.cpp
  physics/test_lune_vector_loops.cpp
  physics/test_leapfrog.cpp
  physics/test_memory.cpp
  physics/test_neighbor_list.cpp
  physics/test_periodic.cpp
  physics/test_normal_collision.cpp
  physics/test_oblique_impact.cpp
  physics/test_rolling_resistance.cpp
  physics/test_sphere_run.cpp
  physics/test_sphere_scenario.cpp
  physics/test_sub_models.cpp
  physics/test_reorder.cpp
  physics/test_run_loop.cpp
  physics/test_threads.cpp
  physics/test_touch_search.cpp
  physics/test_uniform_gravity.cpp
  physics/test_velocity_dependent_forces.cpp
  physics/test_wall_contacts.cpp
  physics/test_walls.cpp
)
target_include_directories(regolith_physics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/physics)
target_compile_definitions(regolith_physics_tests PRIVATE REGOLITH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(regolith_physics_tests PRIVATE regolith_dem_io regolith_scenario regolith_lune GTest::gtest_main OpenMP::OpenMP_CXX regolith_warnings)
gtest_discover_tests(regolith_physics_tests PROPERTIES LABELS "physics" DISCOVERY_TIMEOUT 60)

# Longer validation runs (tens of seconds each): in the default test run, left out of the
# sanitizer pass.
add_executable(regolith_long_tests
  long/test_lune_settling.cpp
  long/test_repose_angle.cpp
  long/test_shear_strength.cpp
  long/test_tensile_strength.cpp
  long/test_lune_validation.cpp
)
target_link_libraries(regolith_long_tests PRIVATE regolith_lune GTest::gtest_main regolith_warnings)
gtest_discover_tests(regolith_long_tests PROPERTIES LABELS "long" DISCOVERY_TIMEOUT 60)

# The optimised engine's AVX code clears the vector registers' upper halves before every call and
# return (tests/build/check_vector_registers.py; why: core/vector_clones.hpp). GCC on x86-64 only,
# where the clones and versions exist; objdump is binutils' (scripts/setup.sh).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_BUILD_TYPE STREQUAL "Release" AND Python_EXECUTABLE)
  add_test(NAME vector_registers_clean
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build/check_vector_registers.py
            $<TARGET_FILE:regolith>)
  set_tests_properties(vector_registers_clean PROPERTIES LABELS build)
endif()

# The layers of src/CMakeLists.txt hold: no source includes a header of a library its own does
# not link (label build).
if(Python_EXECUTABLE)
  add_test(NAME layers_hold
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build/check_layers.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(layers_hold PROPERTIES LABELS build)
endif()

# A folder of pytest tests against the built program, as one CTest entry with a label.
# `folder`: a folder of tests/ or one test file in it.
function(regolith_pytest name folder label timeout environment)
  add_test(NAME ${name}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
    ENVIRONMENT "${environment}")
endfunction()

if(Python_EXECUTABLE)
  # What regolith promises about a user's files (docs/files.md): the built program against
  # every case of issue 25 (the mutation fuzzer over every input reader is below).
  regolith_pytest(safety_cli safety safety 1500 "REGOLITH_CLI=$<TARGET_FILE:regolith>")
  # Stored outputs of four small runs a refactor must reproduce.
  regolith_pytest(regression_references regression regression 1500
                  "REGOLITH_CLI=$<TARGET_FILE:regolith>")
  # The full sphere through the driver (examples/sphere/shell_spin_up.toml), reduced: a cohesive
  # shell spun up sheds at the equator.
  regolith_pytest(sphere_driver_example sphere/test_shell_spin_up.py sphere 1500
                  "REGOLITH_CLI=$<TARGET_FILE:regolith>")
  if(REGOLITH_PYTHON)
    # The full sphere's example, reduced: a cohesive shell spun up sheds at the equator.
    regolith_pytest(sphere_example sphere/test_spin_up_shell.py sphere 1200
                    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;REGOLITH_CLI=$<TARGET_FILE:regolith>")
  endif()
  if(REGOLITH_MPI)
    # `regolith reproduce` farmed over MPI ranks, run by mpirun from pytest.
    regolith_pytest(mpi_reproduce mpi mpi 1200
                    "REGOLITH_CLI=$<TARGET_FILE:regolith>;REGOLITH_MPIRUN=${MPIEXEC_EXECUTABLE}")
  endif()
  if(REGOLITH_PYTHON)
    # An installed prefix, moved, runs on its own; `pip install .` builds an importable package.
    regolith_pytest(install_prefix install install 1500 "REGOLITH_BUILD_DIR=${PROJECT_BINARY_DIR}")
  endif()
endif()

add_executable(regolith_fuzz_inputs safety/fuzz_inputs.cpp)
target_link_libraries(regolith_fuzz_inputs PRIVATE regolith_dem_io regolith_lune GTest::gtest_main regolith_warnings)
target_compile_definitions(regolith_fuzz_inputs PRIVATE REGOLITH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(regolith_fuzz_inputs PROPERTIES LABELS "safety" DISCOVERY_TIMEOUT 60)
