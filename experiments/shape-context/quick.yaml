# A few minutes on 2 cores: every training set and model, 20 training and 10 test images per
# class (the defaults), the default SVM grid.
study: shape-context
seed: 2011
