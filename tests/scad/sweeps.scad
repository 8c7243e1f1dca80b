// The same sweeps as tests/test_sweeps.py's SWEEPS_YAML, for OpenSCAD (run with $fn = 48).
linear_extrude(height = 10, twist = 150, scale = [0.5, 1.5], slices = 12)
  difference() { square([6, 4], center = true); translate([1, 0]) circle(1); }
translate([20, 0, 0]) linear_extrude(height = 8, twist = -80)
  polygon([[0, 0], [5, 0], [5, 1], [1, 1], [1, 4], [0, 4]]);
translate([0, 20, 0]) rotate_extrude(angle = 135) translate([3, 0]) square([2, 3]);
translate([20, 20, 0]) rotate_extrude(angle = -200) translate([-6, 0]) circle(1.5);
translate([0, -20, 0]) linear_extrude(height = 3) offset(delta = 1, chamfer = true) square(4);
translate([20, -20, 0]) linear_extrude(height = 3) offset(delta = -0.5) offset(r = 1) square(4);
