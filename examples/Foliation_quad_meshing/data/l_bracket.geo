// An L bracket (2 x 2, arms 1 wide; 5 convex corners and 1 reflex, Q = 0), meshed by Gmsh
// (unstructured): gmsh -2 l_bracket.geo -format msh22 (foliation_quad_mesher reads the
// .msh as is; l_bracket.off holds the same triangles)
h = 0.08;
Point(1) = {0, 0, 0, h}; Point(2) = {2, 0, 0, h}; Point(3) = {2, 1, 0, h}; Point(4) = {1, 1, 0, h};
Point(5) = {1, 2, 0, h}; Point(6) = {0, 2, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
