# ranking score: the exact minimum disturbance-force radius (Panda, antipodal)
gripper: panda
sampler: antipodal
score: min_radius
samples: 200
top: 20
