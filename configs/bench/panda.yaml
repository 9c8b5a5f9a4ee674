# parallel jaw vs hands: the Panda with its own sampler (antipodal)
gripper: panda
sampler: auto
samples: 150
top: 10
