directions: grid:1e-300
