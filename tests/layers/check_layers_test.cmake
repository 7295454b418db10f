# Test of cmake/check_layers.cmake (run by CTest with -DCHECKER=... -DFIXTURE=... -DSOURCE_ROOT=...):
#   - on fixture/, whose model/part.h line 4 includes io (a layer after model), the check
#     must fail and name that file, line and edge, and nothing else (io -> model and the core
#     includes point down);
#   - on the library's own src/ahtsim it must pass, and its matrix must hold no upward entry.
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${FIXTURE} -P ${CHECKER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the layer check passed a tree with an upward include:\n${out}${err}")
endif()
if(NOT err MATCHES "model/part\\.h:4: upward include model -> io \\(\"ahtsim/io/reader\\.h\"\\)")
  message(FATAL_ERROR "the layer check's message does not name model/part.h:4 and the edge model -> io:\n${err}")
endif()
string(REGEX MATCHALL "upward include" violations "${err}")
list(LENGTH violations n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected exactly one upward include in the fixture, the check reports ${n}:\n${err}")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${FIXTURE} -DMODE=matrix -P ${CHECKER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT out MATCHES "\n(model +)[^\n]*!1")
  message(FATAL_ERROR "the fixture's matrix does not mark model's include of io as upward:\n${out}${err}")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${SOURCE_ROOT} -DMODE=matrix -P ${CHECKER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR out MATCHES "![0-9]")
  message(FATAL_ERROR "src/ahtsim has an upward include:\n${out}${err}")
endif()
message(STATUS "layer check: fixture rejected, src/ahtsim accepted\n${out}")
