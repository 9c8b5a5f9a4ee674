threads: 10000
