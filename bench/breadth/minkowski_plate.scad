// bench/breadth.py: a plate with rounded edges, a Minkowski sum (no OpenSCAD example
// uses minkowski(); this is the classic use). CC0.
minkowski() {
  cube([40, 30, 4], center = true);
  sphere(r = 2);
}
