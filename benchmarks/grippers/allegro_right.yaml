# URDF grippers beside the box Panda (benchmarks/README.md, "Real grippers"); run from the repository root
gripper: configs/grippers/allegro_right.yaml
samples: 2000
top: 20
seed: 0
