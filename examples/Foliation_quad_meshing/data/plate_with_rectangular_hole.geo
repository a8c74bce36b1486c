// A 4 x 3 plate with an off-centre 1.5 x 1 rectangular hole (4 convex and 4 reflex corners, Q = 0),
// meshed by Gmsh (unstructured): gmsh -2 plate_with_rectangular_hole.geo -format msh22 (foliation_quad_mesher reads the
// .msh as is; plate_with_rectangular_hole.off holds the same triangles)
h = 0.12;
Point(1) = {0, 0, 0, h}; Point(2) = {4, 0, 0, h}; Point(3) = {4, 3, 0, h}; Point(4) = {0, 3, 0, h};
Point(5) = {1, 1, 0, h}; Point(6) = {2.5, 1, 0, h}; Point(7) = {2.5, 2, 0, h}; Point(8) = {1, 2, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 8}; Line(6) = {8, 7}; Line(7) = {7, 6}; Line(8) = {6, 5};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
