// T-junction of two circular tubes of equal diameter L (thesis §4.6, Fig. 4.9; Vigolo et al. 2014):
// the inlet branch along +y meets the main tube (axis x) at the origin; the two outlets are at
// x = ±branch_length. Lengths in units of L (nondimensional, L = 1).
// Physical groups: surfaces "inlet", "outlet_left" (x = −branch_length), "outlet_right"
// (x = +branch_length), "wall"; volume "fluid".
// Mesh: ./mesh.sh [-setnumber h 0.08] [-setnumber h_junction 0.04] [-o t_junction.msh]
// (default h = 0.15, h_junction = 0.075: 21,906 nodes, 105,123 tetrahedra)
SetFactory("OpenCASCADE");
L = 1.0;
// Defaults below; gmsh -setnumber NAME VALUE overrides them (DefineNumber would ignore it).
If (!Exists(branch_length)) branch_length = 10; EndIf  // each branch ≥ 10 L
If (!Exists(h)) h = 0.15; EndIf                    // element size far from the junction
If (!Exists(h_junction)) h_junction = 0.075; EndIf  // element size within 3 L of it

Cylinder(1) = {-branch_length, 0, 0, 2 * branch_length, 0, 0, L / 2};
Cylinder(2) = {0, -branch_length, 0, 0, branch_length, 0, L / 2};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

eps = 1e-3;
inlet() = Surface In BoundingBox{-L, -branch_length - eps, -L, L, -branch_length + eps, L};
left() = Surface In BoundingBox{-branch_length - eps, -L, -L, -branch_length + eps, L, L};
right() = Surface In BoundingBox{branch_length - eps, -L, -L, branch_length + eps, L, L};
all() = Boundary{ Volume{3}; };
walls() = all();
walls() -= inlet();
walls() -= left();
walls() -= right();

Physical Surface("inlet") = inlet();
Physical Surface("outlet_left") = left();
Physical Surface("outlet_right") = right();
Physical Surface("wall") = walls();
Physical Volume("fluid") = {3};

// Finer near the junction (the trap region is |x| ≤ 3 L).
Field[1] = Box;
Field[1].VIn = h_junction;
Field[1].VOut = h;
Field[1].XMin = -3 * L; Field[1].XMax = 3 * L;
Field[1].YMin = -3 * L; Field[1].YMax = L;
Field[1].ZMin = -L; Field[1].ZMax = L;
Field[1].Thickness = L;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
