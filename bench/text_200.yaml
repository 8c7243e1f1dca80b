# bench/breadth.py: 200 characters of text in POV-Ray's Times Roman, extruded, to STL.
objects:
  - text:
      text: "The quick brown fox jumps over the lazy dog; pack my box with five dozen liquor jugs. How vexingly quick daft zebras jump! Sphinx of black quartz, judge my vow. Waltz, bad nymph, for quick jigs vex. 1"
      font: timrom.ttf
      size: 10
      depth: 2
