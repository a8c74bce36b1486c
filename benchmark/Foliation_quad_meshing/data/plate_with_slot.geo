// A 2 x 1 plate with a slot (a 0.8 x 0.3 hole with rounded ends) (benchmark of the smoothing pass).
// gmsh -2 plate_with_slot.geo -format stl -o plate_with_slot.stl
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 2, 1};
Rectangle(2) = {0.6, 0.35, 0, 0.8, 0.3, 0.149};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Mesh.CharacteristicLengthMax = 0.03;
