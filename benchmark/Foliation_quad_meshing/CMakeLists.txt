# Benchmarks (not tests): built with -DFQM_BUILD_BENCHMARKS=ON.
# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(benchmark_harmonic_map benchmark_harmonic_map.cpp)
target_include_directories(benchmark_harmonic_map PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../test/Foliation_quad_meshing/include)
target_link_libraries(benchmark_harmonic_map PRIVATE CGAL::Foliation_quad_meshing)
add_executable(benchmark_star_weights benchmark_star_weights.cpp)
target_include_directories(benchmark_star_weights PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../test/Foliation_quad_meshing/include)
target_link_libraries(benchmark_star_weights PRIVATE CGAL::Foliation_quad_meshing)
add_executable(benchmark_pipeline benchmark_pipeline.cpp)
target_include_directories(benchmark_pipeline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../test/Foliation_quad_meshing/include)
target_link_libraries(benchmark_pipeline PRIVATE CGAL::Foliation_quad_meshing)
add_executable(benchmark_smoothing benchmark_smoothing.cpp)
target_include_directories(benchmark_smoothing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../test/Foliation_quad_meshing/include)
target_link_libraries(benchmark_smoothing PRIVATE CGAL::Foliation_quad_meshing)
