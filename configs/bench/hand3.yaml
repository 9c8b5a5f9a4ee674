# parallel jaw vs hands: the 3-finger hand, multi_finger sampler
gripper: hand3
sampler: multi_finger
samples: 150
top: 10
