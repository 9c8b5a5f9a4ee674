name: a
name: b
type: parallel_jaw
