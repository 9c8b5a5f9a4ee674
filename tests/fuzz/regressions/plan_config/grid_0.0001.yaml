directions: grid:0.0001
