// Copyright (c) 2026 The Foliation_quad_meshing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the benchmark programs share: the scalable input and the per-case peak memory.

#ifndef FQM_BENCHMARK_COMMON_H
#define FQM_BENCHMARK_COMMON_H

#include "fqm_test_meshes.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace fqm_benchmark {

inline const std::vector<fqm_test::Circle_hole>& three_holes()
{
  static const std::vector<fqm_test::Circle_hole> h = {{1.0, 1.0, 0.35}, {3.0, 1.1, 0.45}, {2.0, 0.5, 0.2}};
  return h;
}

// The 4 x 2 rectangle with three holes, with about `triangles` triangles (Mesh_2).
template <typename Mesh>
Mesh three_hole_plate(double triangles)
{
  double area = 8;
  for(const auto& h : three_holes()) area -= fqm_test::pi * h.r * h.r;
  const double size = std::sqrt(area / (0.19 * triangles)); // Mesh_2 gives about 0.19 size^2 per triangle
  return fqm_test::to_mesh<Mesh>(fqm_test::rectangle_with_holes(4, 2, three_holes(), size));
}

// Runs `f` in a child process and prints that process's peak memory (max RSS), so that each
// case is measured alone.
template <typename F>
void run_in_child_process(F f)
{
  std::fflush(stdout);
  const pid_t pid = fork();
  if(pid == 0) {
    f();
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  struct rusage ru;
  std::memset(&ru, 0, sizeof(ru));
  wait4(pid, &status, 0, &ru);
  std::printf("  peak memory (max RSS of the case's process, mesh generation included): %.0f MB\n", ru.ru_maxrss / 1024.);
}

} // namespace fqm_benchmark

#endif
