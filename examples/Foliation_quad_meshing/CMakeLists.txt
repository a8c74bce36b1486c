# Example programs. They run from this folder's copy of data/ (see DATA_DIR below).
add_executable(foliation_quad_mesh foliation_quad_mesh.cpp)
target_link_libraries(foliation_quad_mesh PRIVATE CGAL::Foliation_quad_meshing)
target_compile_definitions(foliation_quad_mesh PRIVATE
  FQM_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

if(FQM_BUILD_TESTS)
  # The examples are tests too, run through check_run.cmake, which checks the exit status
  # (PASS_REGULAR_EXPRESSION alone would ignore it), the output and the files written.
  set(FQM_TEST_DATA ${PROJECT_SOURCE_DIR}/test/Foliation_quad_meshing/data)
  set(FQM_CHECK_RUN ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:foliation_quad_mesh> -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME example_default_mesh
           COMMAND ${FQM_CHECK_RUN} -DEXPECT_RC=0 -DEXPECT_FILE=plate_with_hole_quads.off
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  add_test(NAME example_refused_input
           COMMAND ${FQM_CHECK_RUN} -DARGS=${FQM_TEST_DATA}/nefertiti.off -DEXPECT_RC=2 -DEXPECT_REGEX=Q_NOT_INTEGRAL
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  add_test(NAME example_unreadable_input
           COMMAND ${FQM_CHECK_RUN} -DARGS=/nonexistent.off -DEXPECT_RC=1
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  add_test(NAME example_plain_holes
           COMMAND ${FQM_CHECK_RUN} "-DARGS=${FQM_TEST_DATA}/holes.off|holes_plain_quads.off|--plain|--report|holes_plain.json"
                   -DEXPECT_RC=0 -DEXPECT_FILE=holes_plain_quads.off
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  set_tests_properties(example_default_mesh example_refused_input example_unreadable_input example_plain_holes
                       PROPERTIES LABELS fast)
endif()

add_executable(foliation_picture foliation_picture.cpp)
target_link_libraries(foliation_picture PRIVATE CGAL::Foliation_quad_meshing)
target_compile_definitions(foliation_picture PRIVATE FQM_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
