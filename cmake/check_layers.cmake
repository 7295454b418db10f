# Checks that every #include "ahtsim/<layer>/..." in src/ahtsim points down the layer order
# of cmake/layers.cmake (a layer may include itself and the layers before it), or prints the
# layer-to-layer include matrix.
#
#   cmake -DROOT=<dir holding the layer folders> [-DSTAMP=<file>] -P cmake/check_layers.cmake
#       fails naming file, line and the upward edge of every violation; on success touches
#       STAMP (the build runs it this way before compiling any layer).
#   cmake -DROOT=<dir> -DMODE=matrix -P cmake/check_layers.cmake
#       prints the matrix: row = including layer, column = included layer, entry = number of
#       include lines; upward entries are marked with '!' (and make the run fail).
#
# Only quoted includes of "ahtsim/..." count: a header directly under ahtsim/ (error.h,
# version.h) is the core layer; "ahtsim/X/..." is layer X, which must be in the list.
cmake_minimum_required(VERSION 3.18)

if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layers.cmake: give -DROOT=<folder holding the layer folders, e.g. src/ahtsim>")
endif()
set(ROOT_SHOWN "${ROOT}")  # messages name files as the caller named the root
get_filename_component(ROOT "${ROOT}" ABSOLUTE)
if(NOT IS_DIRECTORY "${ROOT}")
  message(FATAL_ERROR "check_layers.cmake: ROOT '${ROOT}' is not a folder")
endif()
if(NOT DEFINED LAYERS_FILE)
  set(LAYERS_FILE "${CMAKE_CURRENT_LIST_DIR}/layers.cmake")
endif()
include("${LAYERS_FILE}")

# rank of each layer in the order
set(rank 0)
foreach(layer IN LISTS AHTSIM_LAYERS)
  set(rank_${layer} ${rank})
  math(EXPR rank "${rank} + 1")
endforeach()

# The layer of a path relative to ROOT (a file or an include target), or "" when the first
# folder is not a layer.
function(layer_of rel out)
  string(FIND "${rel}" "/" slash)
  if(slash EQUAL -1)
    set(${out} core PARENT_SCOPE)
    return()
  endif()
  string(SUBSTRING "${rel}" 0 ${slash} first)
  if(DEFINED rank_${first} AND NOT first STREQUAL "core")
    set(${out} ${first} PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

file(GLOB_RECURSE files RELATIVE "${ROOT}" "${ROOT}/*.h" "${ROOT}/*.cpp")
list(SORT files)
set(errors "")
foreach(rel IN LISTS files)
  layer_of("${rel}" from)
  if(from STREQUAL "")
    string(APPEND errors "  ${ROOT_SHOWN}/${rel}: folder is not a layer of ${LAYERS_FILE} (${AHTSIM_LAYERS})\n")
    continue()
  endif()
  # Lines are numbered by reading the whole file; ';' would split CMake list items, so it
  # is replaced first. Only lines holding an ahtsim include are looked at further.
  file(READ "${ROOT}/${rel}" text)
  string(FIND "${text}" "ahtsim/" any)
  if(any EQUAL -1)
    continue()
  endif()
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(line_no 0)
  foreach(line IN LISTS lines)
    math(EXPR line_no "${line_no} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"ahtsim/([^\"]+)\"")
      continue()
    endif()
    set(target "${CMAKE_MATCH_1}")
    layer_of("${target}" to)
    if(to STREQUAL "")
      string(APPEND errors "  ${ROOT_SHOWN}/${rel}:${line_no}: includes \"ahtsim/${target}\", whose folder is not a layer\n")
      continue()
    endif()
    if(DEFINED count_${from}_${to})
      math(EXPR count_${from}_${to} "${count_${from}_${to}} + 1")
    else()
      set(count_${from}_${to} 1)
    endif()
    if(rank_${to} GREATER rank_${from})
      string(APPEND errors "  ${ROOT_SHOWN}/${rel}:${line_no}: upward include ${from} -> ${to} (\"ahtsim/${target}\")\n")
    endif()
  endforeach()
endforeach()

if(MODE STREQUAL "matrix")
  # Columns are 4 characters wide, headed by the first four letters of each layer.
  set(out "Include lines from layer (row) to layer (column); '!' marks an upward edge.\n")
  string(APPEND out "          ")
  foreach(to IN LISTS AHTSIM_LAYERS)
    string(SUBSTRING "${to}" 0 4 head)
    string(LENGTH "${head}" len)
    math(EXPR pad "4 - ${len}")
    string(REPEAT " " ${pad} spaces)
    string(APPEND out " ${spaces}${head}")
  endforeach()
  string(APPEND out "\n")
  foreach(from IN LISTS AHTSIM_LAYERS)
    string(SUBSTRING "${from}          " 0 10 name)
    string(APPEND out "${name}")
    foreach(to IN LISTS AHTSIM_LAYERS)
      if(DEFINED count_${from}_${to})
        set(cell "${count_${from}_${to}}")
        if(rank_${to} GREATER rank_${from})
          set(cell "!${cell}")
        endif()
      elseif(from STREQUAL to)
        set(cell "\\")
      else()
        set(cell ".")
      endif()
      string(LENGTH "${cell}" len)
      math(EXPR pad "4 - ${len}")
      string(REPEAT " " ${pad} spaces)
      string(APPEND out " ${spaces}${cell}")
    endforeach()
    string(APPEND out "\n")
  endforeach()
  execute_process(COMMAND ${CMAKE_COMMAND} -E echo_append "${out}")
endif()

if(NOT errors STREQUAL "")
  message(FATAL_ERROR "Layer check failed (the order is in ${LAYERS_FILE}):\n${errors}")
endif()
if(DEFINED STAMP)
  file(TOUCH "${STAMP}")
endif()
