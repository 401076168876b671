add_executable(regolith
  main.cpp
  command_output.cpp
  contact_models_command.cpp
  figures_command.cpp
  install_paths.cpp
  lune_cases.cpp
  lune_commands.cpp
  mpi_farm.cpp
  reproduce_command.cpp
  run_command.cpp
  run_record.cpp
  shape_commands.cpp
  stop_on_signals.cpp
  theory_commands.cpp
  threads_option.cpp
)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(regolith PRIVATE regolith_theory regolith_io regolith_dem_io regolith_lune regolith_shape CLI11::CLI11 OpenMP::OpenMP_CXX regolith_warnings)
# The MPI task farm of `regolith reproduce` (mpi_farm.hpp); without MPI the binary refuses an
# MPI launch with a message and runs as before otherwise.
if(REGOLITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(regolith PRIVATE MPI::MPI_CXX)
endif()
target_compile_definitions(regolith PRIVATE
  REGOLITH_HAVE_MPI=$<BOOL:${REGOLITH_MPI}>
  REGOLITH_VERSION="${PROJECT_VERSION}"
  REGOLITH_PYTHON_EXECUTABLE="$<IF:$<BOOL:${REGOLITH_PYTHON}>,${Python_EXECUTABLE},>"
)
