// examples/schaefer_turek/channel_2d.geo extruded by one cell layer of depth `depth`, for
// OpenFOAM (a 2D case is one layer of cells with "empty" front and back patches).
// QUADS = 1 (default) recombines the triangles into quadrilaterals first (hexahedral cells,
// the cell shape finite volumes are most accurate on); QUADS = 0 keeps Riley's triangles
// (prisms). The sizes h_cylinder, h_wake, h_far, ramp_length are those of channel_2d.geo.
// Patches: inlet, outlet, walls, cylinder, frontAndBack; cell zone: fluid.
If (!Exists(QUADS)) QUADS = 1; EndIf
If (!Exists(depth)) depth = 0.01; EndIf
Include "channel_2d.geo";
Delete Physicals;
If (QUADS)
  Mesh.RecombinationAlgorithm = 1;  // Blossom: full quadrilateral pairing where possible
  // (channel_2d.geo's Frontal-Delaunay triangles, paired; gmsh 4.11 crashes with algorithm 8 here)
  Recombine Surface {1};
EndIf
// Extrude returns the top surface, the volume, then one surface per curve of surface 1, in the
// order of its curve loops: lines 1-4 (bottom wall, outlet, top wall, inlet), circles 5-8.
layer[] = Extrude {0, 0, depth} { Surface {1}; Layers {1}; Recombine; };
Physical Surface("frontAndBack") = {1, layer[0]};
Physical Volume("fluid") = {layer[1]};
Physical Surface("walls") = {layer[2], layer[4]};
Physical Surface("outlet") = {layer[3]};
Physical Surface("inlet") = {layer[5]};
Physical Surface("cylinder") = {layer[6], layer[7], layer[8], layer[9]};
