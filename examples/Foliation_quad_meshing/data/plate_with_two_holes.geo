// A 4 x 2 plate with a 1 x 1 rectangular hole (4 reflex corners) and a round hole of radius 0.3
// (a corner-free loop): corners on two loops, Q = -2. Meshed by Gmsh (unstructured):
// gmsh -2 plate_with_two_holes.geo -format msh22 (foliation_quad_mesher reads the .msh as is;
// plate_with_two_holes.off holds the same triangles)
h = 0.1;
Point(1) = {0, 0, 0, h}; Point(2) = {4, 0, 0, h}; Point(3) = {4, 2, 0, h}; Point(4) = {0, 2, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Point(5) = {1, 0.5, 0, h}; Point(6) = {2, 0.5, 0, h}; Point(7) = {2, 1.5, 0, h}; Point(8) = {1, 1.5, 0, h};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Point(9) = {3, 1, 0, h}; Point(10) = {3.3, 1, 0, h}; Point(11) = {3, 1.3, 0, h}; Point(12) = {2.7, 1, 0, h};
Point(13) = {3, 0.7, 0, h};
Circle(9) = {10, 9, 11}; Circle(10) = {11, 9, 12}; Circle(11) = {12, 9, 13}; Circle(12) = {13, 9, 10};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Curve Loop(3) = {9, 10, 11, 12};
Plane Surface(1) = {1, 2, 3};
