// A 2 x 1 plate with a round hole of radius 0.25 (benchmark of the smoothing pass, issue 16).
// gmsh -2 plate_with_round_hole.geo -format stl -o plate_with_round_hole.stl
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 2, 1};
Disk(2) = {0.7, 0.5, 0, 0.25};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Mesh.CharacteristicLengthMax = 0.03;
