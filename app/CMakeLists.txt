add_executable(regolith
  main.cpp
  command_output.cpp
  figures_command.cpp
  lune_cases.cpp
  lune_commands.cpp
  reproduce_command.cpp
  run_command.cpp
  shape_commands.cpp
  stop_on_signals.cpp
  theory_commands.cpp
)
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(regolith PRIVATE regolith_theory regolith_io regolith_dem_io regolith_lune regolith_shape CLI11::CLI11 OpenMP::OpenMP_CXX regolith_warnings)
target_compile_definitions(regolith PRIVATE
  REGOLITH_VERSION="${PROJECT_VERSION}"
  REGOLITH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  REGOLITH_PYTHON_EXECUTABLE="$<IF:$<BOOL:${REGOLITH_PYTHON}>,${Python_EXECUTABLE},>"
  REGOLITH_PYTHON_PATH="${PROJECT_BINARY_DIR}/python"
)
