# The `regolith` Python package: the compiled theory (_regolith) plus pure-Python helpers and the
# figure maker, assembled in ${PROJECT_BINARY_DIR}/python/regolith so PYTHONPATH=build/python works.
set(package_dir ${PROJECT_BINARY_DIR}/python/regolith)

pybind11_add_module(_regolith MODULE bindings.cpp shape_bindings.cpp engine_bindings.cpp)
target_link_libraries(_regolith PRIVATE regolith_theory regolith_io regolith_shape regolith_dem_io regolith_lune regolith_warnings)
set_target_properties(_regolith PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regolith/*.py)
set(copied_sources)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
    DEPENDS ${source})
  list(APPEND copied_sources ${package_dir}/${name})
endforeach()
add_custom_target(regolith_python_package ALL DEPENDS ${copied_sources})
add_dependencies(_regolith regolith_python_package)

install(DIRECTORY ${package_dir} DESTINATION lib/regolith/python
  PATTERN __pycache__ EXCLUDE)

if(REGOLITH_TESTS)
  add_test(NAME python_module_and_cli
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module_and_cli PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;REGOLITH_CLI=$<TARGET_FILE:regolith>;MPLBACKEND=Agg")
endif()
