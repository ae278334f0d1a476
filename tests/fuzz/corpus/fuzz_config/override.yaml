--set gp.kernels=[SEARD]
study: y
