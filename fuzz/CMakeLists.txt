# libFuzzer harnesses, one per reader (fuzz/README.md). Built with clang and
# -fsanitize=fuzzer-no-link in the compile flags of the whole build (scripts/sanitize.sh
# configures that), so the library is coverage-instrumented; each harness links libFuzzer's
# main with -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AHTSIM_BUILD_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++-14")
endif()
file(GLOB AHTSIM_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${AHTSIM_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ahtsim_lib)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The .vtp layouts the shared data lacks (base64, appended, zlib) as seeds (fuzz/seeds.sh).
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE ahtsim_lib)
