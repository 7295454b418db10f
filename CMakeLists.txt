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
option(AHTSIM_BUILD_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; scripts/sanitize.sh)" OFF)
# The Python package (python/): on by default where Debian's pybind11-dev and python3-dev are installed.
# Debian's interpreter is the one with Debian's NumPy (python3-numpy), preferred over any other on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_Development.Module_FOUND)
  set(AHTSIM_PYTHON_DEFAULT ON)
else()
  set(AHTSIM_PYTHON_DEFAULT OFF)
endif()
option(AHTSIM_BUILD_PYTHON "Build the Python module ahtsim (pybind11; README \"Python\")" ${AHTSIM_PYTHON_DEFAULT})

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
find_package(OpenTURNS REQUIRED CONFIG) # rare-event probabilities and Sobol' indices of studies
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
  COMMAND ${CMAKE_COMMAND} -DOUT=${AHTSIM_EMBEDDED_CPP} -DSRC=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${AHTSIM_MODEL_FILES} ${AHTSIM_SHAKER_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding reference models and shakers")
set(AHTSIM_CHARTJS_CPP ${CMAKE_BINARY_DIR}/generated/chart_js.cpp)
add_custom_command(
  OUTPUT ${AHTSIM_CHARTJS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${AHTSIM_CHARTJS_CPP} -DCHARTJS=${AHTSIM_CHARTJS} -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${AHTSIM_CHARTJS} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding Chart.js")
# three.js for the animation page's 3-D view: Debian's libjs-three, compiled in the same way.
find_file(AHTSIM_THREEJS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
set(AHTSIM_THREEJS_CPP ${CMAKE_BINARY_DIR}/generated/three_js.cpp)
add_custom_command(
  OUTPUT ${AHTSIM_THREEJS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${AHTSIM_THREEJS_CPP} -DTHREEJS=${AHTSIM_THREEJS} -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${AHTSIM_THREEJS} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding three.js")

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/ahtsim/version.h @ONLY)

# One library per layer of src/ahtsim, in the order of cmake/layers.cmake (README "Layout"):
# each layer links the one before it and only the third-party libraries it uses itself, and
# no layer compiles before cmake/check_layers.cmake has found no upward include.
include(cmake/layers.cmake)
file(GLOB_RECURSE AHTSIM_ALL_SOURCES CONFIGURE_DEPENDS src/ahtsim/*.h src/ahtsim/*.cpp)
set(AHTSIM_LAYER_STAMP ${CMAKE_BINARY_DIR}/layer_check.stamp)
add_custom_command(
  OUTPUT ${AHTSIM_LAYER_STAMP}
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR}/src/ahtsim -DSTAMP=${AHTSIM_LAYER_STAMP}
          -P ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake
  DEPENDS ${AHTSIM_ALL_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake ${CMAKE_SOURCE_DIR}/cmake/layers.cmake
  COMMENT "Checking that every include points down the layers (cmake/layers.cmake)")
add_custom_target(ahtsim_layer_check DEPENDS ${AHTSIM_LAYER_STAMP})

set(AHTSIM_GENERATED_SOURCES_io ${AHTSIM_EMBEDDED_CPP})
set(AHTSIM_GENERATED_SOURCES_report ${AHTSIM_CHARTJS_CPP} ${AHTSIM_THREEJS_CPP})
set(AHTSIM_LIBRARY_LAYERS "")
set(previous "")
foreach(layer IN LISTS AHTSIM_LAYERS)
  if(layer STREQUAL "cli")  # the executable below
    continue()
  endif()
  if(layer STREQUAL "core")  # error.h and the generated version.h: headers only
    add_library(ahtsim_core INTERFACE)
    target_include_directories(ahtsim_core INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
  else()
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS src/ahtsim/${layer}/*.cpp)
    add_library(ahtsim_${layer} STATIC ${sources} ${AHTSIM_GENERATED_SOURCES_${layer}})
    target_link_libraries(ahtsim_${layer} PUBLIC ahtsim_${previous})
    add_dependencies(ahtsim_${layer} ahtsim_layer_check)
  endif()
  list(APPEND AHTSIM_LIBRARY_LAYERS ahtsim_${layer})
  set(previous ${layer})
endforeach()

# Third-party libraries by layer: PUBLIC when a layer's headers include them.
target_link_libraries(ahtsim_laws PUBLIC Eigen3::Eigen PRIVATE muparser::muparser)
target_link_libraries(ahtsim_numerics PUBLIC Eigen3::Eigen PRIVATE SimTKmath SimTKcommon fmt::fmt PkgConfig::FFTW3)
target_link_libraries(ahtsim_motion PRIVATE fmt::fmt)
target_link_libraries(ahtsim_engine PUBLIC SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(ahtsim_engine PRIVATE ${SUNDIALS_INCLUDE_DIR})
# The chain engine's integration loop runs Eigen on fixed-capacity storage whose sizes
# compile_chain() checks once; Eigen's per-coefficient debug assertions (on, since the build
# has no NDEBUG, SPEC §13) cost about a third of each evaluation there. EIGEN_NO_DEBUG
# switches off only Eigen's assertions (no layout change); everywhere else they stay on.
# The optimised builds compile these sources at -O3: without -ffast-math and without FMA
# (the x86-64 baseline) it keeps IEEE semantics, the same operations in the same order, so
# the same numbers as -O2 (docs/performance.md); the sanitizer build keeps its own -O1.
file(GLOB AHTSIM_CHAIN_SOURCES CONFIGURE_DEPENDS src/ahtsim/engine/chain/*.cpp)
set_source_files_properties(${AHTSIM_CHAIN_SOURCES} PROPERTIES COMPILE_DEFINITIONS EIGEN_NO_DEBUG
                            COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
target_link_libraries(ahtsim_inverse PRIVATE fmt::fmt)
target_link_libraries(ahtsim_analysis PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
target_link_libraries(ahtsim_shaker PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
target_link_libraries(ahtsim_injury PRIVATE fmt::fmt)
target_link_libraries(ahtsim_anatomy PUBLIC Eigen3::Eigen PRIVATE fmt::fmt nanoflann::nanoflann)
target_link_libraries(ahtsim_study PUBLIC Eigen3::Eigen
                      PRIVATE fmt::fmt Boost::headers SQLite::SQLite3 MPI::MPI_C Threads::Threads OT nlohmann_json::nlohmann_json)
target_link_libraries(ahtsim_identify PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE Ceres::ceres fmt::fmt nlohmann_json::nlohmann_json)
target_link_libraries(ahtsim_report PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
target_link_libraries(ahtsim_io PUBLIC tomlplusplus::tomlplusplus pugixml::pugixml nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt tinyobjloader::tinyobjloader_double ZLIB::ZLIB)
target_link_libraries(ahtsim_tools PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
# NLopt (Debian libnlopt-cxx-dev): the worst-case search's optimisers (study/worst_case_search.h).
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
target_link_libraries(ahtsim_study PRIVATE PkgConfig::NLOPT)

# The Python extension links the layers into a shared object: their code must be position independent.
if(AHTSIM_BUILD_PYTHON)
  set(AHTSIM_COMPILED_LAYERS ${AHTSIM_LIBRARY_LAYERS})
  list(REMOVE_ITEM AHTSIM_COMPILED_LAYERS ahtsim_core)
  set_target_properties(${AHTSIM_COMPILED_LAYERS} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# Every layer in one target, for tests/, bench/ and other programs built on the library.
add_library(ahtsim_lib INTERFACE)
target_link_libraries(ahtsim_lib INTERFACE ${AHTSIM_LIBRARY_LAYERS} fmt::fmt)

file(GLOB AHTSIM_CLI_SOURCES CONFIGURE_DEPENDS src/ahtsim/cli/*.cpp)
add_executable(ahtsim ${AHTSIM_CLI_SOURCES})
target_link_libraries(ahtsim PRIVATE ahtsim_tools CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(ahtsim ahtsim_layer_check)

if(AHTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AHTSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AHTSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(AHTSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
