# parallel jaw vs hands: the 4-finger hand, multi_finger sampler
gripper: hand4
sampler: multi_finger
samples: 150
top: 10
