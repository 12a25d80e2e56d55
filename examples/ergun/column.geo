// A square column [0, W] × [0, W] × [0, H] meshed with tetrahedra of size h (Ergun's fixed
// bed and the minimum-fluidization ramp, examples/ergun).
//   ./mesh.sh                                  (W = 0.04 m, H = 0.1 m, h = 0.0025 m)
//   ./mesh.sh -setnumber h 0.002 -o fine.msh
// Physical groups: "inlet" (z = 0), "outlet" (z = H), "walls" (the four sides), "fluid".
DefineConstant[ W = {0.04, Name "column width"}, H = {0.1, Name "column height"},
                h = {0.0025, Name "element size"} ];
Point(1) = {0, 0, 0, h}; Point(2) = {W, 0, 0, h}; Point(3) = {W, W, 0, h}; Point(4) = {0, W, 0, h};
Point(5) = {0, 0, H, h}; Point(6) = {W, 0, H, h}; Point(7) = {W, W, H, h}; Point(8) = {0, W, H, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Line(9) = {1, 5}; Line(10) = {2, 6}; Line(11) = {3, 7}; Line(12) = {4, 8};
Curve Loop(1) = {1, 2, 3, 4};     Plane Surface(1) = {1};   // z = 0
Curve Loop(2) = {5, 6, 7, 8};     Plane Surface(2) = {2};   // z = H
Curve Loop(3) = {1, 10, -5, -9};  Plane Surface(3) = {3};   // y = 0
Curve Loop(4) = {3, 12, -7, -11}; Plane Surface(4) = {4};   // y = W
Curve Loop(5) = {4, 9, -8, -12};  Plane Surface(5) = {5};   // x = 0
Curve Loop(6) = {2, 11, -6, -10}; Plane Surface(6) = {6};   // x = W
Surface Loop(1) = {1, 2, 3, 4, 5, 6};
Volume(1) = {1};
Physical Surface("inlet") = {1};
Physical Surface("outlet") = {2};
Physical Surface("walls") = {3, 4, 5, 6};
Physical Volume("fluid") = {1};
