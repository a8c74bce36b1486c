// A U channel (3 x 2, slot 1 wide and 1 deep; 6 convex and 2 reflex corners, Q = 0), meshed by
// Gmsh (unstructured): gmsh -2 u_channel.geo -format msh22 (foliation_quad_mesher reads the
// .msh as is; u_channel.off holds the same triangles)
h = 0.1;
Point(1) = {0, 0, 0, h}; Point(2) = {3, 0, 0, h}; Point(3) = {3, 2, 0, h}; Point(4) = {2, 2, 0, h};
Point(5) = {2, 1, 0, h}; Point(6) = {1, 1, 0, h}; Point(7) = {1, 2, 0, h}; Point(8) = {0, 2, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8};
Plane Surface(1) = {1};
