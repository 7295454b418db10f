# The Python package `ahtsim` (README "Python"): the extension _ahtsim (pybind11) beside the
# pure-Python files of python/ahtsim/, laid out in build/python/ahtsim so that
# PYTHONPATH=build/python imports it from the build tree. setup.py builds the same target for
# `pip install --no-build-isolation .`.
set(AHTSIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/ahtsim)
# NO_EXTRAS: no LTO (the layers it links are not LTO objects) and no stripping.
pybind11_add_module(_ahtsim NO_EXTRAS src/module.cpp)
target_link_libraries(_ahtsim PRIVATE ahtsim_lib fmt::fmt)
add_dependencies(_ahtsim ahtsim_layer_check)
set_target_properties(_ahtsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AHTSIM_PYTHON_PACKAGE_DIR})
file(GLOB AHTSIM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ahtsim/*.py ${CMAKE_CURRENT_SOURCE_DIR}/ahtsim/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/ahtsim/py.typed)
set(AHTSIM_PYTHON_COPIES "")
foreach(f IN LISTS AHTSIM_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${AHTSIM_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${AHTSIM_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f})
  list(APPEND AHTSIM_PYTHON_COPIES ${AHTSIM_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(ahtsim_python_files ALL DEPENDS ${AHTSIM_PYTHON_COPIES})
add_dependencies(_ahtsim ahtsim_python_files)

# Tests (label python): the package against the CLI, the pip install, the examples and notebook.
if(AHTSIM_BUILD_TESTS)
  set(AHTSIM_PYTHON_TEST_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "AHTSIM_CLI=$<TARGET_FILE:ahtsim>"
      "AHTSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  add_test(NAME Python.PackageMatchesCli
           COMMAND ${Python3_EXECUTABLE} -m unittest -v test_ahtsim
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME Python.PipInstallsOffline
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install_test.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  add_test(NAME Python.ExamplesAndNotebookRun
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/examples_test.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(Python.PackageMatchesCli Python.PipInstallsOffline Python.ExamplesAndNotebookRun
                       PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT "${AHTSIM_PYTHON_TEST_ENV}")
endif()
