# The example programs of the package (the command-line tool is in tools/Foliation_quad_meshing/).
# They run from this folder's copy of data/ (FQM_EXAMPLE_DATA_DIR); each is also a test, run through
# check_run.cmake (which the tool's tests use as well).
add_executable(foliation_picture foliation_picture.cpp)
target_link_libraries(foliation_picture PRIVATE CGAL::Foliation_quad_meshing)
target_compile_definitions(foliation_picture PRIVATE FQM_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

if(FQM_BUILD_TESTS)
  # The pictures of the manual's figures on graphs beyond the star: a pinned boundary's critical
  # edges are border edges of the cover (the program once read a face across them).
  set(FQM_PICTURE_RUN ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:foliation_picture> -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME picture_l_bracket
           COMMAND ${FQM_PICTURE_RUN} "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/data/l_bracket.off|--output|picture_l_bracket"
                   -DEXPECT_RC=0 -DEXPECT_FILE=picture_l_bracket.svg "-DEXPECT_REGEX=zero of order 4"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  add_test(NAME picture_plate_with_rectangular_hole
           COMMAND ${FQM_PICTURE_RUN}
                   "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/data/plate_with_rectangular_hole.off|--tagging|1|--output|picture_rect_hole"
                   -DEXPECT_RC=0 -DEXPECT_FILE=picture_rect_hole.svg "-DEXPECT_REGEX=cylinder 3"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  add_test(NAME picture_l_bracket_with_hole
           COMMAND ${FQM_PICTURE_RUN} "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/data/l_bracket_with_hole.off|--output|picture_l_bracket_with_hole"
                   -DEXPECT_RC=0 -DEXPECT_FILE=picture_l_bracket_with_hole.svg "-DEXPECT_REGEX=legs at a junction"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
  set_tests_properties(picture_l_bracket picture_plate_with_rectangular_hole picture_l_bracket_with_hole PROPERTIES LABELS fast)
endif()

# The CGAL-style examples (issue 12): short programs, each also a test through check_run.cmake.
# plain_foliation_quad_mesh reads the test suite's holes.off (seven boundary loops) by default.
foreach(example corner_preserving_quad_mesh plain_foliation_quad_mesh foliation_steps)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Foliation_quad_meshing)
  target_compile_definitions(${example} PRIVATE FQM_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             FQM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/Foliation_quad_meshing/data")
endforeach()
if(FQM_BUILD_TESTS)
  function(fqm_example_test program file regex)
    add_test(NAME example_${program}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}
                     -DEXPECT_RC=0 -DEXPECT_FILE=${file} "-DEXPECT_REGEX=${regex}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
    set_tests_properties(example_${program} PROPERTIES LABELS fast TIMEOUT 60)
  endfunction()
  fqm_example_test(corner_preserving_quad_mesh corner_preserving_quads.off
                   "status: +OK.*singularities: +[0-9]+ \\([0-9]+ at zeros\\).*corners preserved: all 4.*output contract: +holds")
  fqm_example_test(plain_foliation_quad_mesh plain_quads.off
                   "status: +OK.*boundary loops: +7.*singularities: +[0-9]+ .*output contract: +holds")
  fqm_example_test(foliation_steps foliation_cylinders.off
                   "step 1: 4 corners.*step 3: OK.*step 5: OK.*step 6: OK, 4 cylinders, 4 zeros.*wrote foliation_cylinders.off")
endif()
