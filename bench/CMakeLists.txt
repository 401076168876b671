find_package(OpenMP REQUIRED COMPONENTS CXX)

# One-thread timings pinned to one CPU (its own library: the unit tests check it).
add_library(regolith_bench_pinning STATIC cpu_pinning.cpp)
target_include_directories(regolith_bench_pinning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(regolith_bench_pinning PUBLIC regolith_dem PRIVATE regolith_warnings)

# The workload of issue 4 and the bare contact kernel, shared by both benchmarks.
add_library(regolith_bench_workload STATIC bed_workload.cpp bare_kernel.cpp)
target_include_directories(regolith_bench_workload PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(regolith_bench_workload PUBLIC regolith_dem_io regolith_bench_pinning PRIVATE regolith_warnings)

add_executable(regolith_bed_benchmark bed_benchmark.cpp)
target_link_libraries(regolith_bed_benchmark PRIVATE regolith_bench_workload CLI11::CLI11 OpenMP::OpenMP_CXX regolith_warnings)

find_package(benchmark REQUIRED)
add_executable(regolith_kernel_benchmark kernel_benchmark.cpp)
target_link_libraries(regolith_kernel_benchmark PRIVATE regolith_bench_workload benchmark::benchmark regolith_warnings)

# Collision outcomes against the time step at the lune's escape speed (issue 30).
add_executable(regolith_time_step_study time_step_study.cpp)
target_link_libraries(regolith_time_step_study PRIVATE regolith_lune CLI11::CLI11 regolith_warnings)

# The shapes' surface pass: facet-pairs per second (issue 26).
add_executable(regolith_shape_benchmark shape_benchmark.cpp)
target_link_libraries(regolith_shape_benchmark PRIVATE regolith_shape CLI11::CLI11 OpenMP::OpenMP_CXX regolith_warnings)
