// The thesis' fig04 part, written by hand in OpenSCAD from ../shared/thesis/fig04.pov:
// an independent computation of the same CSG for the volume test.
$fn = 32;
module box(a, b) { translate([min(a[0], b[0]), min(a[1], b[1]), min(a[2], b[2])])
  cube([abs(b[0] - a[0]), abs(b[1] - a[1]), abs(b[2] - a[2])]); }
module cyl_y(base, h, r) { translate(base) rotate([-90, 0, 0]) cylinder(h = h, r = r); }
module basicObject() { box([20, 20, -10], [10, 10, -20]); }
module createB() { union() {
  basicObject();
  cyl_y([19.5, 10, -12.5], 10, 2.5);
  translate([0, 0, -5]) cyl_y([19.5, 10, -12.5], 10, 2.5); } }
module neu() { intersection() {
  createB();
  translate([8, 15, -15]) rotate([0, 90, 0]) cylinder(h = 14, r = 6); } }
module slot() { union() {
  box([19, 21, -12], [12, 9, -14]);
  cyl_y([19, 9, -13], 12, 1); } }
difference() {
  neu();
  box([22, -20, -10], [8, 10.5, -20]);
  box([22, 19.5, -10], [8, 30.5, -20]);
  box([22, 13, -8], [12, 12, -22]);
  box([22, 21, -22], [9, 9, -19.5]);
  box([22, 21, -10.5], [9, 9, -9.5]);
  box([23, 18, -12], [9, 16, -18]);
  translate([0, -4, 0]) box([23, 18, -12], [9, 16, -18]);
  translate([0, -2, 0]) box([23, 18, -18], [9, 16, -15]);
  translate([0, -0.5, 0]) box([23, 18, -9], [9, 16, -18]);
  box([23, 18, -9], [12, 16, -21]);
  translate([0, -3.9, 0]) box([23, 18, -9], [12, 16, -21]);
  translate([0, -2, 0]) box([23, 18, -9], [18, 16, -21]);
  translate([0, 0, 0.5]) slot();
  translate([0, 0, -4.5]) slot();
}
