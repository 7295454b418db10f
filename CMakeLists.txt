cmake_minimum_required(VERSION 3.18)
project(ahtsim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Head-neck simulation of shaken infants, animal models and phantoms")

# C++17: Simbody 3.7's headers do not compile as C++20 (SPEC §13).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# SPEC §13: Debian's libSimTK was built without NDEBUG and a class in StateImpl.h changes
# layout with it, so code compiled with -DNDEBUG crashes. CMake's Release and RelWithDebInfo
# add -DNDEBUG: replace their flags. ahtsim's own checks never depend on NDEBUG.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags, without -DNDEBUG (SPEC §13)" FORCE)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "RelWithDebInfo flags, without -DNDEBUG (SPEC §13)" FORCE)

option(AHTSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AHTSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Simbody REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math (quantiles)
find_package(Threads REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)  # Open MPI: studies split across ranks
find_package(pugixml REQUIRED)          # OpenSim .osim / setup XML, VTK .vtp meshes
find_package(muparser REQUIRED)         # OpenSim ExpressionBasedCoordinateForce expressions
find_package(Ceres REQUIRED)            # bounded least squares (parameter identification)
find_package(nanoflann REQUIRED)        # k-d tree nearest neighbours (ICP)
find_package(tinyobjloader REQUIRED)    # Wavefront .obj meshes
find_package(ZLIB REQUIRED)             # compressed appended data of .vtp meshes
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # amplitude spectra of IMU channels
# SUNDIALS CVODE for the chain engine: headers at build time; the library is loaded at run
# time with dlopen (see src/ahtsim/engine/chain/cvode_solver.cpp for why), so check it exists.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
find_library(SUNDIALS_CVODE_LIBRARY NAMES libsundials_cvode.so.6 sundials_cvode REQUIRED)

add_compile_options(-Wall -Wextra)

# Reference models and shakers shipped inside the library (so `--model infant-4.5mo` works
# from any directory); the files under models/ and shakers/ stay the editable sources.
file(GLOB AHTSIM_MODEL_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/models/*.toml)
file(GLOB AHTSIM_SHAKER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shakers/*.toml)
# Chart.js for the HTML reports: Debian's libjs-chart.js, compiled into the library so the
# reports are self-contained (no network, no files needed at run time).
find_file(AHTSIM_CHARTJS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH REQUIRED)
set(AHTSIM_EMBEDDED_CPP ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
add_custom_command(
  OUTPUT ${AHTSIM_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${AHTSIM_EMBEDDED_CPP} -DSRC=${CMAKE_SOURCE_DIR} -DCHARTJS=${AHTSIM_CHARTJS} -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${AHTSIM_MODEL_FILES} ${AHTSIM_SHAKER_FILES} ${AHTSIM_CHARTJS} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding reference models and shakers")

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/ahtsim/version.h @ONLY)

file(GLOB_RECURSE AHTSIM_LIB_SOURCES CONFIGURE_DEPENDS src/ahtsim/*.cpp)
list(FILTER AHTSIM_LIB_SOURCES EXCLUDE REGEX "/cli/")
add_library(ahtsim_lib ${AHTSIM_LIB_SOURCES} ${AHTSIM_EMBEDDED_CPP})
# The chain engine's integration loop (issue 3) runs Eigen on fixed-capacity storage whose
# sizes compile_chain() checks once; Eigen's per-coefficient debug assertions (on, since the
# build has no NDEBUG, SPEC §13) cost about a third of each evaluation there. EIGEN_NO_DEBUG
# switches off only Eigen's assertions (no layout change); everywhere else they stay on.
file(GLOB AHTSIM_CHAIN_SOURCES CONFIGURE_DEPENDS src/ahtsim/engine/chain/*.cpp)
set_source_files_properties(${AHTSIM_CHAIN_SOURCES} PROPERTIES COMPILE_DEFINITIONS EIGEN_NO_DEBUG)
set_target_properties(ahtsim_lib PROPERTIES OUTPUT_NAME ahtsim)
target_include_directories(ahtsim_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ahtsim_lib PUBLIC SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen
                      tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt
                      SQLite::SQLite3 Boost::headers Threads::Threads MPI::MPI_C ${CMAKE_DL_LIBS}
                      pugixml::pugixml muparser::muparser Ceres::ceres nanoflann::nanoflann
                      tinyobjloader::tinyobjloader_double ZLIB::ZLIB PkgConfig::FFTW3)

file(GLOB AHTSIM_CLI_SOURCES CONFIGURE_DEPENDS src/ahtsim/cli/*.cpp)
add_executable(ahtsim ${AHTSIM_CLI_SOURCES})
target_link_libraries(ahtsim PRIVATE ahtsim_lib CLI11::CLI11)

if(AHTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AHTSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
