name: wide
type: parallel_jaw
pad_width: 1e20
