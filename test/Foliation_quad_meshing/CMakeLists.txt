# Boost.Test suites, one executable per pipeline stage (few translation units: CGAL compiles slowly).
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# The sanitizer build (FQM_SANITIZE) compiles only the suites that exercise input handling,
# index bookkeeping and memory limits: an instrumented CGAL translation unit takes 5-10 minutes
# on two cores, and the whole set made CI take 75 minutes (the CI budget is 90).
set(FQM_SANITIZED_TESTS test_foundation test_robustness test_io test_reflex_corners
    CACHE STRING "The test suites built in a FQM_SANITIZE build")

# fqm_add_test(name [LABELS ...]): builds name.cpp and registers it with ctest; the working
# directory is this source folder, so tests read data/*.off by relative path.
function(fqm_add_test name)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  if(FQM_SANITIZE AND NOT name IN_LIST FQM_SANITIZED_TESTS)
    return()
  endif()
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE CGAL::Foliation_quad_meshing Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

fqm_add_test(test_foundation LABELS fast)
fqm_add_test(test_harmonic_map LABELS fast)
fqm_add_test(test_quad_mesh_quality LABELS fast)
fqm_add_test(test_robustness LABELS fast)
fqm_add_test(test_quadratic_differential LABELS fast)
fqm_add_test(test_quad_extraction LABELS fast)
fqm_add_test(test_entry_points LABELS fast)
if(FQM_SANITIZE AND TARGET test_entry_points)
  target_compile_definitions(test_entry_points PRIVATE FQM_NO_EXACT_KERNEL_TEST)
endif()
fqm_add_test(test_star_weights LABELS fast)

# Issue 14: the solver output (Gmsh, VTU) and the Gmsh reader. test_io writes its files to
# io_output/ in the build tree; the external checks (gmsh -check, meshio) read them.
fqm_add_test(test_io LABELS fast)
set(FQM_IO_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/io_output)
set_tests_properties(test_io PROPERTIES ENVIRONMENT "FQM_IO_OUTPUT_DIR=${FQM_IO_OUTPUT_DIR}"
                     FIXTURES_SETUP fqm_io_files)
# Debian's interpreter explicitly: the python3 on PATH may be another one without python3-meshio.
find_program(FQM_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FQM_DEBIAN_PYTHON)
  foreach(check gmsh meshio)
    add_test(NAME test_io_${check}_check
             COMMAND ${FQM_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_io_files.py ${check} ${FQM_IO_OUTPUT_DIR})
    # exit code 77: the tool is missing, the test is reported as skipped (with the script's message)
    set_tests_properties(test_io_${check}_check PROPERTIES FIXTURES_REQUIRED fqm_io_files SKIP_RETURN_CODE 77 LABELS fast)
  endforeach()
endif()
fqm_add_test(test_reflex_corners LABELS fast)
