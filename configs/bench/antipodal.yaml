# antipodal vs contact_set: the same gripper and draws, only the sampler differs
gripper: panda
sampler: antipodal
samples: 150
top: 10
