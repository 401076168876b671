# The commit the binary is built from, refreshed at every build (cmake/build_info.cmake).
set(build_commit_file ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
add_custom_target(regolith_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${build_commit_file}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_commit_file}
  COMMENT "Reading the source tree's git commit")

add_library(regolith_core
  core/build_info.cpp
  core/input_error.cpp
  ${build_commit_file}
)
add_dependencies(regolith_core regolith_build_commit)
target_include_directories(regolith_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(regolith_core PUBLIC fmt::fmt PRIVATE regolith_warnings)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set_source_files_properties(core/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "REGOLITH_BUILD_VERSION=\"${PROJECT_VERSION}\";REGOLITH_BUILD_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";REGOLITH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";REGOLITH_BUILD_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}\"")

add_library(regolith_theory
  theory/asteroid_regolith.cpp
  theory/bond_number.cpp
  theory/failed_region.cpp
  theory/failure_criteria.cpp
  theory/failure_mode.cpp
  theory/first_failure.cpp
  theory/fission_orbit.cpp
  theory/phase_diagram.cpp
  theory/spin_rate.cpp
)
target_link_libraries(regolith_theory PUBLIC regolith_core PRIVATE regolith_warnings)

# Shape models: closed triangle meshes, their mass properties and polyhedron gravity.
add_library(regolith_shape
  shape/polyhedron.cpp
  shape/polyhedron_gravity.cpp
  shape/surface_failure.cpp
  shape/mesh_vtp.cpp
)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(regolith_shape PUBLIC regolith_theory PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX regolith_warnings)

add_library(regolith_io
  io/append_file.cpp
  io/atomic_file.cpp
  io/input_file.cpp
  io/folder_lock.cpp
  io/output_folder.cpp
  io/progress_line.cpp
  io/csv_reader.cpp
  io/lcdb_catalog.cpp
  io/record_format.cpp
  io/shape_index.cpp
)
target_link_libraries(regolith_io PUBLIC regolith_core nlohmann_json::nlohmann_json PRIVATE regolith_warnings)

# The DEM engine, one library per layer, each linking only the layers below it
# (tests/build/check_layers.py fails on an include that reaches upward):
#   state (the grains' columns) <- contact (the law), dynamics (walls, fields)
#   <- neighbor (the list and its histories) <- sim (the integrator, the step's loops).
add_library(regolith_state
  state/particle_state.cpp
)
target_link_libraries(regolith_state PUBLIC regolith_core PRIVATE regolith_warnings)

add_library(regolith_contact
  contact/batch_gather.cpp
  contact/contact_parameters.cpp
  contact/normal_damping.cpp
  contact/sub_models.cpp
)
target_link_libraries(regolith_contact PUBLIC regolith_core PRIVATE regolith_warnings)

add_library(regolith_dynamics
  dynamics/external_field.cpp
  dynamics/stokes_drag.cpp
  dynamics/wall.cpp
)
target_link_libraries(regolith_dynamics PUBLIC regolith_state PRIVATE regolith_warnings)

add_library(regolith_neighbor
  neighbor/neighbor_list.cpp
)
target_link_libraries(regolith_neighbor PUBLIC regolith_state regolith_contact PRIVATE OpenMP::OpenMP_CXX regolith_warnings)

add_library(regolith_dem
  sim/health_check.cpp
  sim/leapfrog.cpp
  sim/simulation.cpp
  sim/periodic_images.cpp
  sim/pair_loop.cpp
  sim/run_loop.cpp
  sim/simulation_snapshot.cpp
  sim/spatial_order.cpp
  sim/free_cores.cpp
  sim/time_step.cpp
  sim/touch_search.cpp
  sim/wall_contacts.cpp
)
target_link_libraries(regolith_dem PUBLIC regolith_contact regolith_dynamics regolith_neighbor PRIVATE OpenMP::OpenMP_CXX regolith_warnings)

# Scene files and run outputs of the DEM engine.
add_library(regolith_dem_io
  io/checkpoint.cpp
  io/contact_table.cpp
  io/run_identity.cpp
  io/run_output.cpp
  io/scene.cpp
  io/toml_reader.cpp
)
target_link_libraries(regolith_dem_io PUBLIC regolith_dem regolith_io regolith_scenario regolith_sphere tomlplusplus::tomlplusplus PRIVATE regolith_warnings)

# The asteroid lune scenario: shell gravity, rotating frame, lune walls.
add_library(regolith_scenario
  scenario/dem_bond_number.cpp
  scenario/lune_geometry.cpp
  scenario/rotating_frame.cpp
  scenario/shell_gravity.cpp
)
target_link_libraries(regolith_scenario PUBLIC regolith_dynamics PRIVATE regolith_warnings)

# The full sphere: the body's shell gravity and rotating frame in Cartesian coordinates about
# its centre, and a spherical core wall (no mapped box).
add_library(regolith_sphere
  sphere/body_spin.cpp
  sphere/central_gravity.cpp
  sphere/radial_shell_gravity.cpp
  sphere/shell_packing.cpp
  sphere/sphere_wall.cpp
)
target_link_libraries(regolith_sphere PUBLIC regolith_scenario PRIVATE regolith_warnings)

# The runs of the settling, spin-up and hold protocol: their config, the scenarios (the paper's
# lune, the full sphere: lune/scenario.hpp), the staged protocol and the one driver, the bed's
# measures and the calibration beds.
add_library(regolith_lune
  lune/bed_measures.cpp
  lune/failure_watch.cpp
  lune/onset_criterion.cpp
  lune/lune_config.cpp
  lune/lune_packing.cpp
  lune/lune_folder.cpp
  lune/lune_run.cpp
  lune/lune_scenario.cpp
  lune/resume_rules.cpp
  lune/run_report.cpp
  lune/run_summary.cpp
  lune/scenario.cpp
  lune/speed_profile.cpp
  lune/sphere_scenario.cpp
  lune/run_state.cpp
  lune/settled_bed.cpp
  lune/stage_plan.cpp
  lune/calibration_bed.cpp
  lune/repose_angle.cpp
  lune/shear_strength.cpp
  lune/tensile_strength.cpp
  lune/spin_protocol.cpp
)
target_link_libraries(regolith_lune PUBLIC regolith_scenario regolith_sphere regolith_dem_io regolith_theory PRIVATE regolith_warnings)
