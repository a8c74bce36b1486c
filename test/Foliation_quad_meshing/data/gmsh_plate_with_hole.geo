// A 3 x 2 plate with a hole of radius 0.45, meshed by Gmsh for the reader tests of test_io.
// gmsh -2 plate_with_hole.geo -format msh41 -o gmsh_plate_with_hole_4_1.msh (and msh22)
h = 0.15;
Point(1) = {0, 0, 0, h}; Point(2) = {3, 0, 0, h}; Point(3) = {3, 2, 0, h}; Point(4) = {0, 2, 0, h};
Point(5) = {1.5, 1, 0, h}; Point(6) = {1.95, 1, 0, h}; Point(7) = {1.05, 1, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6};
Plane Surface(1) = {1, 2};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Curve("hole") = {5, 6};
Physical Surface("plate") = {1};
