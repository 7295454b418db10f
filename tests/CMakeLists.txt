find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE AHTSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(ahtsim_tests ${AHTSIM_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
target_link_libraries(ahtsim_tests PRIVATE ahtsim_lib GTest::gtest GTest::gtest_main)
# The animation page test reads its screenshots with libpng (png.h in the default include
# path; linked by name so the other tests' compile lines stay as they are).
find_library(AHTSIM_PNG_LIBRARY png REQUIRED)
target_link_libraries(ahtsim_tests PRIVATE ${AHTSIM_PNG_LIBRARY})
target_include_directories(ahtsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The checkout's paths are compiled into support/test_paths.cpp only; in every other test
# source the macros call its functions (support/test_paths.h, included first), so those
# objects do not depend on where the checkout lies and a shared ccache serves every checkout.
target_compile_options(ahtsim_tests PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.h)
target_compile_definitions(ahtsim_tests PRIVATE
  "AHTSIM_SOURCE_DIR=::ahtsim::testing::checkout_dir()"
  "AHTSIM_SHARED_DATA_DIR=::ahtsim::testing::shared_data_dir()"
  "AHTSIM_CLI=::ahtsim::testing::cli_path()")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "AHTSIM_TEST_CHECKOUT_DIR=\"${CMAKE_SOURCE_DIR}\";AHTSIM_TEST_SHARED_DATA_DIR=\"${CMAKE_SOURCE_DIR}/../shared/data\";AHTSIM_TEST_CLI_PATH=\"$<TARGET_FILE:ahtsim>\"")
add_dependencies(ahtsim_tests ahtsim)
gtest_discover_tests(ahtsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 TEST_FILTER "-*Slow.*")
# Suites named *Slow (minutes each: rare-event methods on the real model) are one CTest test
# each, labelled `slow`: `ctest` runs them with the rest, `ctest -LE slow` leaves them out.
add_test(NAME RareEventAgreementSlow COMMAND ahtsim_tests --gtest_filter=RareEventAgreementSlow.*)
set_tests_properties(RareEventAgreementSlow PROPERTIES LABELS slow TIMEOUT 3600)

# The layer check (cmake/check_layers.cmake) on a fixture with an upward include, and on src/ahtsim.
add_test(NAME LayerCheck.RejectsUpwardIncludeAcceptsSources
         COMMAND ${CMAKE_COMMAND} -DCHECKER=${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake
                 -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/layers/fixture -DSOURCE_ROOT=${CMAKE_SOURCE_DIR}/src/ahtsim
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_test.cmake)

# Every bash example of README.md and docs/*.md, in order, in a fresh folder laid out as a
# clone, on shipped files; fails on a non-zero exit or a write into the repository or
# ../shared/data (scripts/docs-examples.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Docs.ExamplesRunInOrder
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/docs-examples.py --ahtsim $<TARGET_FILE:ahtsim>
                 --repo ${CMAKE_SOURCE_DIR})
set_tests_properties(Docs.ExamplesRunInOrder PROPERTIES LABELS docs TIMEOUT 900)
# docs/validation.md is what scripts/validation-table.py makes from docs/validation-data.toml
# with this binary (its cheap rows recomputed; the recorded study rows as recorded).
add_test(NAME Docs.ValidationTableCurrent
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/validation-table.py --ahtsim $<TARGET_FILE:ahtsim>
                 --repo ${CMAKE_SOURCE_DIR} --check)
set_tests_properties(Docs.ValidationTableCurrent PROPERTIES LABELS docs TIMEOUT 300)
# models/infant-*-calibrated.toml are what scripts/calibrated-models.py makes from the shipped
# calibration result (docs/calibration.md).
add_test(NAME Models.CalibratedModelsCurrent
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/calibrated-models.py
                 ${CMAKE_SOURCE_DIR}/examples/calibrate/infant-4.5mo-fig6.5.result.json --repo ${CMAKE_SOURCE_DIR} --check)
set_tests_properties(Models.CalibratedModelsCurrent PROPERTIES LABELS docs TIMEOUT 60)
# docs/rare-events.md's tables are what scripts/rare-event-table.py makes from docs/rare-events-data.json.
add_test(NAME Docs.RareEventTableCurrent
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/rare-event-table.py --repo ${CMAKE_SOURCE_DIR} --check)
set_tests_properties(Docs.RareEventTableCurrent PROPERTIES LABELS docs TIMEOUT 60)
# Its design-point start from a crude store (--start-from) on closed forms and a small store.
add_test(NAME Scripts.RareEventTableSelfTest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/rare-event-table.py --self-test)
set_tests_properties(Scripts.RareEventTableSelfTest PROPERTIES LABELS docs TIMEOUT 60)
