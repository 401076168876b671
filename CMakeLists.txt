cmake_minimum_required(VERSION 3.25)
project(regolith VERSION 0.1.0 DESCRIPTION "Cohesive regolith failure on fast-spinning asteroids" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Nothing here reads errno after a math call or traps floating-point exceptions: without them the
# compiler can vectorise sqrt and compute both sides of a select (the batched contact law)
# instead of guarding each one with a branch. Neither changes a computed value.
add_compile_options(-fno-math-errno -fno-trapping-math)
# No fused multiply-adds behind the code's back: the contact batch is compiled for several
# instruction sets (contact/contact_batch.hpp), and each must round as the baseline does.
add_compile_options(-ffp-contract=off)
# Position-independent code (the libraries also go into the Python module) lets another library
# interpose any global function, so GCC inlines none of them, even within its own file (the
# lune's side walls: two calls per grain and step). Ours are linked statically into each binary
# and module: nothing interposes them. Inlining changes no value (no contraction, no x87).
add_compile_options(-fno-semantic-interposition)

option(REGOLITH_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
option(REGOLITH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REGOLITH_PYTHON "Build the pybind11 Python module and its tests" ON)
option(REGOLITH_TESTS "Build the tests" ON)
# On by default where OpenMPI (or another MPI) is installed: scripts/setup.sh installs it.
find_package(MPI QUIET COMPONENTS CXX)
option(REGOLITH_MPI "Farm `regolith reproduce` over MPI ranks (mpirun, srun)" ${MPI_CXX_FOUND})

add_library(regolith_warnings INTERFACE)
# -Wno-psabi: the vector loops (contact/batch_gather.cpp, core/flat_columns.hpp, the touch
# search) pass GCC vectors by value only between always-inlined helpers, so the ABI note GCC
# prints for such parameters (which a pragma does not silence) concerns no call that exists.
target_compile_options(regolith_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-psabi
                                                   $<$<BOOL:${REGOLITH_WERROR}>:-Werror>)
if(REGOLITH_SANITIZE)
  target_compile_options(regolith_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(regolith_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(REGOLITH_PYTHON)
  # The interpreter must be Debian's (it has numpy and matplotlib); a pyenv python3 first on
  # PATH has neither. Override with -DPython_EXECUTABLE=... if needed.
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
endif()

add_subdirectory(src)
add_subdirectory(app)
if(REGOLITH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REGOLITH_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(bench)

# The shipped data where the binary looks for it (app/install_paths.hpp): BUILD/share/regolith/data
# in the build tree (a link to the source's data/), PREFIX/share/regolith/data once installed.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/regolith)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/share/regolith/data SYMBOLIC)

# `cmake --install BUILD --prefix PREFIX`: bin/regolith, share/regolith/{data,examples},
# lib/regolith/python/regolith (python/CMakeLists.txt), the man page and bash completion.
install(TARGETS regolith RUNTIME DESTINATION bin)
install(DIRECTORY data/ DESTINATION share/regolith/data)
install(DIRECTORY examples/ DESTINATION share/regolith/examples)
install(FILES scripts/regolith-completion.bash DESTINATION share/bash-completion/completions
        RENAME regolith)
install(FILES LICENSE CITATION.cff DESTINATION share/doc/regolith)
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/regolith.1
    COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:regolith> -DOUT=${PROJECT_BINARY_DIR}/man_commands.h2m
            -P ${PROJECT_SOURCE_DIR}/cmake/man_commands.cmake
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --name "failure of cohesive regolith on fast-spinning asteroids"
            --version-string "regolith ${PROJECT_VERSION}" --include ${PROJECT_BINARY_DIR}/man_commands.h2m
            --output ${PROJECT_BINARY_DIR}/regolith.1 $<TARGET_FILE:regolith>
    DEPENDS regolith ${PROJECT_SOURCE_DIR}/cmake/man_commands.cmake
    COMMENT "Writing the man page (help2man)")
  add_custom_target(regolith_man ALL DEPENDS ${PROJECT_BINARY_DIR}/regolith.1)
  install(FILES ${PROJECT_BINARY_DIR}/regolith.1 DESTINATION share/man/man1)
endif()
