# The package's command-line tool, foliation_quad_mesher (an application, so outside examples/,
# as in CGAL). Without arguments it meshes the examples' bundled plate_with_hole.off.
# SPDX-License-Identifier: GPL-3.0-or-later
set(FQM_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples/Foliation_quad_meshing)
add_executable(foliation_quad_mesher foliation_quad_mesher.cpp)
target_link_libraries(foliation_quad_mesher PRIVATE CGAL::Foliation_quad_meshing)
target_compile_definitions(foliation_quad_mesher PRIVATE
  FQM_EXAMPLE_DATA_DIR="${FQM_EXAMPLES_DIR}/data")

if(FQM_BUILD_TESTS)
  # The tool's tests, run through the examples' check_run.cmake, which checks the exit status
  # (PASS_REGULAR_EXPRESSION alone would ignore it), the output and the files written.
  set(FQM_TEST_DATA ${PROJECT_SOURCE_DIR}/test/Foliation_quad_meshing/data)
  set(FQM_CHECK_RUN_SCRIPT ${FQM_EXAMPLES_DIR}/check_run.cmake)
  set(FQM_CHECK_RUN ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:foliation_quad_mesher> -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME cli_default_mesh
           COMMAND ${FQM_CHECK_RUN} -DEXPECT_RC=0 -DEXPECT_FILE=plate_with_hole_quads.off
                   -P ${FQM_CHECK_RUN_SCRIPT})
  add_test(NAME cli_refused_input
           COMMAND ${FQM_CHECK_RUN} -DARGS=${FQM_TEST_DATA}/nefertiti.off -DEXPECT_RC=2 -DEXPECT_REGEX=Q_NOT_INTEGRAL
                   -P ${FQM_CHECK_RUN_SCRIPT})
  add_test(NAME cli_unreadable_input
           COMMAND ${FQM_CHECK_RUN} -DARGS=/nonexistent.off -DEXPECT_RC=1
                   -P ${FQM_CHECK_RUN_SCRIPT})
  add_test(NAME cli_plain_holes
           COMMAND ${FQM_CHECK_RUN} "-DARGS=${FQM_TEST_DATA}/holes.off|holes_plain_quads.off|--plain|--report|holes_plain.json"
                   -DEXPECT_RC=0 -DEXPECT_FILE=holes_plain_quads.off
                   -P ${FQM_CHECK_RUN_SCRIPT})
  # The output contract (issue 15): every malformed file and absurd option gets its exit status
  # and a message that says why. fqm_cli_case(name "args|..." rc regex)
  set(FQM_BROKEN ${FQM_TEST_DATA}/broken)
  set(FQM_PLATE ${FQM_EXAMPLES_DIR}/data/plate_with_hole.off)
  set(FQM_CLI_TESTS cli_default_mesh cli_refused_input cli_unreadable_input cli_plain_holes)
  function(fqm_cli_case name args rc regex)
    add_test(NAME cli_${name}
             COMMAND ${FQM_CHECK_RUN} "-DARGS=${args}" -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}"
                     -P ${FQM_CHECK_RUN_SCRIPT})
    set_tests_properties(cli_${name} PROPERTIES LABELS fast TIMEOUT 60)
  endfunction()
  fqm_cli_case(nan_coordinate "${FQM_BROKEN}/nan_coordinate.off|out.off" 2 "refused: NON_FINITE_COORDINATES: .*line 6 has the non-finite number .nan.")
  fqm_cli_case(flipped_face "${FQM_BROKEN}/flipped_face.off|out.off|--plain" 2 "1 faces reoriented")
  fqm_cli_case(duplicate_face "${FQM_BROKEN}/duplicate_face.off|out.off" 2 "INVALID_MESH: .*faces 0 and 1 have the same vertices")
  fqm_cli_case(nonmanifold_edge "${FQM_BROKEN}/nonmanifold_edge.off|out.off" 2 "INVALID_MESH: .*edge between vertices 0 and 1 is in 3 faces")
  fqm_cli_case(moebius "${FQM_BROKEN}/moebius.off|out.off" 2 "INVALID_MESH: .*cannot be oriented")
  fqm_cli_case(huge_counts "${FQM_BROKEN}/huge_counts.off|out.off" 1 "more than the file's 34 bytes")
  fqm_cli_case(face_count_3e8 "${FQM_BROKEN}/face_count_3e8.off|out.off" 1 "announces 300000000")
  fqm_cli_case(negative_face_count "${FQM_BROKEN}/negative_face_count.off|out.off" 1 "face 0 has the entry '-3 0 1 2'")
  fqm_cli_case(binary_off "${FQM_BROKEN}/binary_negative_counts.off|out.off" 1 "binary OFF is not supported")
  fqm_cli_case(unsupported_format "${FQM_BROKEN}/README.md|out.off" 1 "unsupported format")
  fqm_cli_case(quads_1e100 "${FQM_PLATE}|out.off|--quads|1e100" 2 "refused: INVALID_PARAMETER: number_of_quads 1e\\+100 is outside")
  fqm_cli_case(quads_1e9 "${FQM_PLATE}|out.off|--quads|1e9" 2 "refused: MEMORY_LIMIT_EXCEEDED")
  fqm_cli_case(edge_1e-100 "${FQM_PLATE}|out.off|--edge-length|1e-100" 2 "refused: INVALID_PARAMETER: target_edge_length 1e-100")
  fqm_cli_case(edge_larger_than_part "${FQM_PLATE}|out.off|--edge-length|100" 2 "outside \\[1e-6, 1\\] x the bounding box diagonal")
  fqm_cli_case(memory_limit "${FQM_PLATE}|out.off|--memory-limit|1" 2 "MEMORY_LIMIT_EXCEEDED")
  fqm_cli_case(l_shape_reflex "${FQM_TEST_DATA}/l_shape.off|out.off" 0 "target graph: +metric tree.*corners: +6 of 6 with their 2 - n quads|corners: +6 of 6 with their 2 - n quads.*target graph: +metric tree")
  # Gmsh meshes (unstructured) of an L bracket, a U channel and a plate with a rectangular hole
  set(FQM_DATA ${FQM_EXAMPLES_DIR}/data)
  fqm_cli_case(l_bracket "${FQM_DATA}/l_bracket.off|out.off" 0 "corners: +6 of 6 with their 2 - n quads")
  fqm_cli_case(u_channel "${FQM_DATA}/u_channel.off|out.off" 0 "corners: +8 of 8 with their 2 - n quads")
  # reflex corners next to a round hole (Q = -2): the tree with the hole's legs at a junction; a
  # plate with a rectangular and a round hole (corners on two loops and a corner-free loop)
  # (the defect -2Q = 4 of the L is checked by the contract: two interior zeros, or, as the
  # holes' legs lengthened to one row give, four half-zeros on the tagged sides)
  fqm_cli_case(l_bracket_with_hole "${FQM_DATA}/l_bracket_with_hole.off|out.off" 0
               "corners: +6 of 6 with their 2 - n quads.*output contract: passed.*max aspect: +2\\.")
  fqm_cli_case(plate_with_two_holes "${FQM_DATA}/plate_with_two_holes.off|out.off" 0
               "singularities: +2.*corners: +8 of 8 with their 2 - n quads|corners: +8 of 8 with their 2 - n quads.*singularities: +2")
  fqm_cli_case(plate_with_rectangular_hole "${FQM_DATA}/plate_with_rectangular_hole.off|out.off" 0
               "corners: +8 of 8 with their 2 - n quads.*target graph: +metric graph")
  # the weight search on a simplified copy of about 500 faces of the cover's sheet (1678 faces)
  fqm_cli_case(weight_search_faces_500 "${FQM_DATA}/plate_with_two_holes.off|cli_wsf.off|--weight-search-faces|500" 0
               "corners: +8 of 8 with their 2 - n quads.*output contract: passed")
  fqm_cli_case(weight_search_faces_bad "${FQM_PLATE}|out.off|--weight-search-faces|-1" 1
               "--weight-search-faces takes a number of faces from 0 to 999999999, not '-1'")
  fqm_cli_case(edge_length_zero "${FQM_PLATE}|out.off|--edge-length|0" 1 "--edge-length takes a positive finite number, not '0'")
  fqm_cli_case(tagging_x "${FQM_PLATE}|out.off|--tagging|x" 1 "--tagging takes 0 or 1 \\(0 to 2\\^k - 1 with k cornered loops\\), not 'x'")
  fqm_cli_case(tagging_2 "${FQM_PLATE}|out.off|--tagging|2" 2 "tagging must be in \\[0, 2\\) for 1 cornered loop\\(s\\), not 2")
  fqm_cli_case(quads_nan "${FQM_PLATE}|out.off|--quads|nan" 1 "--quads takes a positive finite number, not 'nan'")
  fqm_cli_case(unwritable_output "${FQM_PLATE}|/nonexistent-dir/out.off" 1 "cannot write /nonexistent-dir/out.off")
  fqm_cli_case(help "--help" 0 "Exit status: 0 a quad mesh that passes the output contract")
  # Gmsh and VTK (issue 14): a .msh triangle mesh in, .msh (4.1, 2.2) and .vtu out
  fqm_cli_case(gmsh_in_msh_out "${FQM_TEST_DATA}/gmsh_plate_with_hole_4_1.msh|cli_plate.msh" 0 "output: +cli_plate.msh")
  fqm_cli_case(msh22_out "${FQM_PLATE}|cli_plate22.msh|--msh22" 0 "output: +cli_plate22.msh")
  fqm_cli_case(vtu_out "${FQM_PLATE}|cli_plate.vtu" 0 "output: +cli_plate.vtu")
  # The smoothing post-pass (issue 16): on by default, its before/after line in the summary and
  # its object in the JSON report; --no-smoothing turns it off and says so.
  set(FQM_NUM "-?[0-9.]+(e[-+][0-9]+)?")
  fqm_cli_case(smoothing_summary "${FQM_PLATE}|cli_smoothed.off" 0
    "smoothing: +edge CV ${FQM_NUM} -> ${FQM_NUM}, min SJ ${FQM_NUM} -> ${FQM_NUM}, mean SJ ${FQM_NUM} -> ${FQM_NUM}, max aspect ${FQM_NUM} -> ${FQM_NUM} \\([0-9]+ sweeps, [0-9]+ moves rejected, ${FQM_NUM} s\\)")
  fqm_cli_case(no_smoothing "${FQM_PLATE}|cli_unsmoothed.off|--no-smoothing" 0 "smoothing: +off")
  # the taggings one after the other (parallel_taggings(false)): the same run, tested for equality
  # by test_entry_points (parallel_taggings_give_the_sequential_output)
  fqm_cli_case(sequential "${FQM_PLATE}|cli_sequential.off|--sequential" 0 "kept: +tagging [01].*output contract: passed")
  add_test(NAME cli_smoothing_json
           COMMAND ${FQM_CHECK_RUN} "-DARGS=${FQM_PLATE}|cli_smoothed_json.off|--report|cli_smoothing.json" -DEXPECT_RC=0
                   -DEXPECT_FILE=cli_smoothing.json
                   "-DEXPECT_FILE_REGEX=\"smoothing\": {\"ran\": true, \"sweeps\": [1-9][0-9]*, .*\"edge_length_variation\": \\[${FQM_NUM}, ${FQM_NUM}\\], \"min_scaled_jacobian\": \\[${FQM_NUM}, ${FQM_NUM}\\]"
                   -P ${FQM_CHECK_RUN_SCRIPT})
  add_test(NAME cli_no_smoothing_json
           COMMAND ${FQM_CHECK_RUN} "-DARGS=${FQM_PLATE}|cli_unsmoothed_json.off|--no-smoothing|--report|cli_no_smoothing.json"
                   -DEXPECT_RC=0 -DEXPECT_FILE=cli_no_smoothing.json "-DEXPECT_FILE_REGEX=\"smoothing\": {\"ran\": false, \"sweeps\": 0,"
                   -P ${FQM_CHECK_RUN_SCRIPT})
  set_tests_properties(cli_smoothing_json cli_no_smoothing_json PROPERTIES LABELS fast TIMEOUT 60)
  # The progress line (the entry points' visitor): on stderr once the run has lasted a second,
  # a line per stage when stderr is not a terminal; --quiet turns it off. 40000 quads on the
  # plate take about 6 s (the first line at 3 s), 20000 about 3 s: long enough to print.
  # (check_run.cmake matches stdout followed by stderr)
  set(FQM_PROGRESS_LINE "\\[ *[0-9]+\\.[0-9] s\\] ")
  add_test(NAME cli_progress
           COMMAND ${FQM_CHECK_RUN} "-DARGS=${FQM_PLATE}|cli_progress.off|--quads|40000" -DEXPECT_RC=0
                   "-DEXPECT_REGEX=output: +cli_progress.off.*${FQM_PROGRESS_LINE}tagging [01]: [a-z]"
                   -P ${FQM_CHECK_RUN_SCRIPT})
  add_test(NAME cli_quiet
           COMMAND ${FQM_CHECK_RUN} "-DARGS=${FQM_PLATE}|cli_quiet.off|--quads|20000|--quiet" -DEXPECT_RC=0
                   "-DEXPECT_REGEX=output: +cli_quiet.off" "-DEXPECT_NO_REGEX=${FQM_PROGRESS_LINE}"
                   -P ${FQM_CHECK_RUN_SCRIPT})
  set_tests_properties(cli_progress cli_quiet PROPERTIES LABELS fast TIMEOUT 60)
  set_tests_properties(${FQM_CLI_TESTS} PROPERTIES LABELS fast)
endif()
