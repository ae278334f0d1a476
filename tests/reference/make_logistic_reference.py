#!/usr/bin/python3
"""Reference numbers of tests/grasp/features_test.cpp (Logistic.MatchesScikitLearn):
scikit-learn's LogisticRegression (L2, newton-cholesky: converged to a gradient of 1e-16;
lbfgs stops some 2e-6 away) on the test's deterministic fixture."""
import numpy as np
import sklearn
from sklearn.linear_model import LogisticRegression

n, d = 40, 3
X = np.array([[np.sin(1.3 * i + 0.7 * j) + 0.1 * j for j in range(d)] for i in range(n)])
y = np.array([1 if X[i, 0] + 0.5 * X[i, 1] - 0.3 * X[i, 2] + 0.4 * np.sin(3.1 * i) > 0 else 0
              for i in range(n)])
print("scikit-learn", sklearn.__version__)
for C in (1.0, 0.1):
    m = LogisticRegression(C=C, solver="newton-cholesky", tol=1e-14,
                           max_iter=100000).fit(X, y)
    print(C, *[repr(v) for v in m.coef_[0]], repr(m.intercept_[0]),
          repr(m.predict_proba(X[:1])[0, 1]))
