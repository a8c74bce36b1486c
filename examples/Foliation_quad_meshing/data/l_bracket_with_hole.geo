// An L bracket (2 x 2, arms 1 wide; 5 convex corners and 1 reflex) with a round hole of radius
// 0.25 in its lower arm (a corner-free loop: Q = -2), meshed by Gmsh (unstructured):
// gmsh -2 l_bracket_with_hole.geo -format msh22 (foliation_quad_mesher reads the .msh as is;
// l_bracket_with_hole.off holds the same triangles)
h = 0.08;
Point(1) = {0, 0, 0, h}; Point(2) = {2, 0, 0, h}; Point(3) = {2, 1, 0, h}; Point(4) = {1, 1, 0, h};
Point(5) = {1, 2, 0, h}; Point(6) = {0, 2, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Point(7) = {1.5, 0.5, 0, h}; Point(8) = {1.75, 0.5, 0, h}; Point(9) = {1.5, 0.75, 0, h};
Point(10) = {1.25, 0.5, 0, h}; Point(11) = {1.5, 0.25, 0, h};
Circle(7) = {8, 7, 9}; Circle(8) = {9, 7, 10}; Circle(9) = {10, 7, 11}; Circle(10) = {11, 7, 8};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Curve Loop(2) = {7, 8, 9, 10};
Plane Surface(1) = {1, 2};
