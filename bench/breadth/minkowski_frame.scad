// bench/breadth.py: a square frame (not convex) with rounded edges, a Minkowski sum.
// CC0.
minkowski() {
  difference() {
    cube([30, 30, 6], center = true);
    cube([20, 20, 10], center = true);
  }
  sphere(r = 1.5);
}
