// The thesis' Sierpinski pyramid (fig18), written by hand in OpenSCAD: a cube trimmed
// by four half-spaces, recursing five ways. An independent computation for the tests.
depth = 2;
module leaf() { intersection() {
  translate([-1, 0, -1]) cube([2, 1, 2]);
  // POV-Ray plane { n, d } is the half-space n.p <= d (n normalised): x - y <= ... etc.
  polyhedron(points = [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1], [0, 1, 0]],
             faces = [[0, 1, 2, 3], [4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3]]); } }
module sierpinski(s, c, n) {
  if (n > 0) {
    sierpinski(s / 2, c + s / 2 * [0, 1, 0], n - 1);
    sierpinski(s / 2, c - s / 2 * [1, 0, 1], n - 1);
    sierpinski(s / 2, c - s / 2 * [1, 0, -1], n - 1);
    sierpinski(s / 2, c - s / 2 * [-1, 0, 1], n - 1);
    sierpinski(s / 2, c - s / 2 * [-1, 0, -1], n - 1);
  } else {
    translate(c) scale(s * 1.5) leaf();
  }
}
scale([0.8, 1, 0.8]) sierpinski(4, [0, 0.5, 0], depth);
