# Example programs. They run from this folder's copy of data/ (see DATA_DIR below).
add_executable(foliation_quad_mesh foliation_quad_mesh.cpp)
target_link_libraries(foliation_quad_mesh PRIVATE CGAL::Foliation_quad_meshing)
target_compile_definitions(foliation_quad_mesh PRIVATE
  FQM_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

if(FQM_BUILD_TESTS)
  # The examples are tests too: the default run and a refused input must behave as documented.
  add_test(NAME example_default_mesh COMMAND foliation_quad_mesh)
  add_test(NAME example_refused_input COMMAND foliation_quad_mesh ${PROJECT_SOURCE_DIR}/test/Foliation_quad_meshing/data/nefertiti.off)
  set_tests_properties(example_refused_input PROPERTIES WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "Q_NOT_INTEGRAL")
  add_test(NAME example_unreadable_input COMMAND foliation_quad_mesh /nonexistent.off)
  set_tests_properties(example_unreadable_input PROPERTIES WILL_FAIL TRUE)
endif()

add_executable(foliation_picture foliation_picture.cpp)
target_link_libraries(foliation_picture PRIVATE CGAL::Foliation_quad_meshing)
target_compile_definitions(foliation_picture PRIVATE FQM_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
