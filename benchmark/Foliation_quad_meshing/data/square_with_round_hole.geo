// A unit square with a round hole of radius 0.2 at its centre (benchmark of the smoothing pass).
// gmsh -2 square_with_round_hole.geo -format stl -o square_with_round_hole.stl
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Disk(2) = {0.5, 0.5, 0, 0.2};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Mesh.CharacteristicLengthMax = 0.02;
