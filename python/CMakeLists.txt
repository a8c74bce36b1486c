# The Python module fqm and its tests (issue 14). Added by the top-level CMakeLists.txt when
# FQM_BUILD_PYTHON is ON.
# SPDX-License-Identifier: GPL-3.0-or-later

pybind11_add_module(fqm fqm_module.cpp)
target_link_libraries(fqm PRIVATE CGAL::Foliation_quad_meshing)
# the module alone in its folder: PYTHONPATH=<build>/python/module
set(FQM_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/module)
set_target_properties(fqm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FQM_PYTHON_MODULE_DIR})

if(FQM_BUILD_TESTS)
  # the C++ reference the pytest suite compares with, exactly
  add_executable(fqm_reference tests/fqm_reference.cpp)
  target_link_libraries(fqm_reference PRIVATE CGAL::Foliation_quad_meshing)
  set(FQM_PYTHON_ENV PYTHONPATH=${FQM_PYTHON_MODULE_DIR} FQM_REFERENCE_EXE=$<TARGET_FILE:fqm_reference>
                     FQM_SOURCE_DIR=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1)
  add_test(NAME python_tests
           COMMAND ${CMAKE_COMMAND} -E env ${FQM_PYTHON_ENV}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME python_example
           COMMAND ${CMAKE_COMMAND} -E env ${FQM_PYTHON_ENV}
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/plate_with_hole.py
                   ${PROJECT_SOURCE_DIR}/examples/Foliation_quad_meshing/data/plate_with_hole.off
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_tests python_example PROPERTIES LABELS python)
endif()
