study: x
gp:
  noise: 0.1
gp:
  noise: 0.2
