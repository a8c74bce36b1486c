# Documentation of Foliation_quad_meshing: the `doc` target.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Added by the top-level CMakeLists.txt when FQM_BUILD_DOC is ON.  Runs Doxygen on the
# Doxyfile configured from Doxyfile.in; the HTML goes to <build>/doc/Foliation_quad_meshing/html.
# Any Doxygen warning makes the target fail (WARN_AS_ERROR = FAIL_ON_WARNINGS).

find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: the 'doc' target is not available")
  return()
endif()

if(DOXYGEN_VERSION VERSION_LESS 1.9.4)
  # Doxyfile.in uses WARN_AS_ERROR = FAIL_ON_WARNINGS (Doxygen 1.9.0) and
  # WARN_IF_INCOMPLETE_DOC (Doxygen 1.9.4, the version of Debian 12).
  message(STATUS "Doxygen ${DOXYGEN_VERSION} is older than 1.9.4: the 'doc' target is not available")
  return()
endif()

set(FQM_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
set(FQM_DOXYFILE "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile")
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in" "${FQM_DOXYFILE}" @ONLY)

# Doxygen keeps stale pages of removed entities; start from an empty html/ each time.
add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E remove_directory "${FQM_DOC_OUTPUT_DIR}/html"
  COMMAND Doxygen::doxygen "${FQM_DOXYFILE}"
  COMMAND ${CMAKE_COMMAND} -DHTML_DIR=${FQM_DOC_OUTPUT_DIR}/html
          -P "${CMAKE_CURRENT_SOURCE_DIR}/strip_concept_includes.cmake"
  COMMAND ${CMAKE_COMMAND} -E echo "Documentation: ${FQM_DOC_OUTPUT_DIR}/html/index.html"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "Running Doxygen (any warning is an error)"
  VERBATIM)
