# The template study at its default scale (20 profiles of 100 cells, two camera heights).
study: example
seed: 2011
