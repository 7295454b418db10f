find_package(benchmark REQUIRED)
add_executable(ahtsim_bench bench_simulate.cpp bench_identify.cpp)
target_link_libraries(ahtsim_bench PRIVATE ahtsim_lib benchmark::benchmark)
target_compile_definitions(ahtsim_bench PRIVATE AHTSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
