# ranking score: Ferrari-Canny epsilon (Panda, antipodal)
gripper: panda
sampler: antipodal
score: epsilon
samples: 200
top: 20
