# The demo can standing on a table (z = 0 of W) with a wall 5 mm from its side (README's tour).
frame: W
object: {mesh: can.obj, pose: [0, 0, 0, 1, 0, 0, 0]}
obstacles:
  - {box: [0.02, 0.4, 0.3], pose: [0.048, 0, 0.15, 1, 0, 0, 0]}
support: {plane: [0, 0, 1, 0]}
