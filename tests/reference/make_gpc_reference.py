#!/usr/bin/python3
"""Write tests/data/gpc_fixture.json: scikit-learn reference numbers for the
Laplace Gaussian-process classifier (Rasmussen & Williams alg. 3.1/3.2/5.1).

The fixture is deterministic (numpy RandomState(20111)) and is read by the
C++ GoogleTest of the hand-written GP classifier.  Run from anywhere:

    /usr/bin/python3 tests/reference/make_gpc_reference.py

Two cases are stored:

* ``fixed``: logistic likelihood, fixed kernel sf2 * exp(-|x-x'|^2/(2 ell^2))
  with sf2 = 2.25, ell = 2.0; the Laplace mode, the approximate log marginal
  likelihood, the predictive latent mean/variance and the class-+1
  probability at the test points.
* ``optimized``: the same data and start, hyperparameters learned by
  sklearn's L-BFGS-B maximisation of the log marginal likelihood.
"""
import json
import pathlib

import numpy as np
import sklearn
from scipy.linalg import solve
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process import _gpc
from sklearn.gaussian_process.kernels import RBF, ConstantKernel

SEED = 20111
N_TRAIN = 40
N_TEST = 25
N_FLIP = 4  # 10 % label noise
SF2 = 2.25
ELL = 2.0
BOUNDS = (1e-5, 1e5)
DATA_DIR = pathlib.Path(__file__).resolve().parents[1] / "data"
OUTPUT = DATA_DIR / "gpc_fixture.json"

NOTES = (
    "Kernel k(x,x') = sf2 * exp(-|x-x'|^2 / (2 ell^2)). scikit-learn "
    "parametrises the signal variance sf2 directly (ConstantKernel), the C++ "
    "side uses log(sf) with sf2 = sf^2 (sf is also given). Labels y are "
    "-1/+1; sklearn was fitted on (y+1)/2. latent_mode is sklearn's f_cached "
    "(mode after the last Newton step, convergence when the lml gain "
    "< 1e-10); latent_mean/latent_var are computed from pi_, W_sr_, L_ as in "
    "_BinaryGaussianProcessClassifierLaplace.predict_proba; predict_proba is "
    "P(y=+1) using the Williams & Barber 5-erf approximation with the stored "
    "lambdas/coefs. "
    "The optimized case comes from scipy L-BFGS-B on log-parameters with "
    "bounds [1e-5,1e5] on sf2 and ell; compare it with a loose tolerance."
)


def make_data(rng):
    """Return training inputs, -1/+1 labels (circle rule, 10 % flipped) and
    test inputs."""
    X = rng.uniform(0.0, 10.0, size=(N_TRAIN, 2))
    inside = (X[:, 0] - 5.0) ** 2 + (X[:, 1] - 5.0) ** 2 < 9.0
    y = np.where(inside, 1, -1)
    flip = rng.choice(N_TRAIN, size=N_FLIP, replace=False)
    y[flip] = -y[flip]
    Xs = rng.uniform(0.0, 10.0, size=(N_TEST, 2))
    return X, y, Xs


def fit_gpc(kernel, X, y, optimizer):
    """Fit sklearn's Laplace GP classifier on -1/+1 labels."""
    gpc = GaussianProcessClassifier(
        kernel, optimizer=optimizer, max_iter_predict=1000
    )
    return gpc.fit(X, (y > 0).astype(int))


def latent_predictive(gpc, Xs):
    """Predictive latent mean and variance, as computed inside sklearn's
    _BinaryGaussianProcessClassifierLaplace.predict_proba (GPML alg. 3.2,
    lines 4-6)."""
    est = gpc.base_estimator_
    K_star = est.kernel_(est.X_train_, Xs)
    mean = K_star.T @ (est.y_train_ - est.pi_)
    v = solve(est.L_, est.W_sr_[:, np.newaxis] * K_star)
    var = est.kernel_.diag(Xs) - np.einsum("ij,ij->j", v, v)
    return mean, var


def fixed_case(X, y, Xs):
    """Reference numbers for the fixed-hyperparameter kernel."""
    kernel = ConstantKernel(SF2, "fixed") * RBF(ELL, "fixed")
    gpc = fit_gpc(kernel, X, y, optimizer=None)
    mean, var = latent_predictive(gpc, Xs)
    return {
        "latent_mode": gpc.base_estimator_.f_cached.tolist(),
        "log_marginal_likelihood": float(gpc.log_marginal_likelihood_value_),
        "latent_mean": mean.tolist(),
        "latent_var": var.tolist(),
        "predict_proba": gpc.predict_proba(Xs)[:, 1].tolist(),
    }


def optimized_case(X, y):
    """Hyperparameters learned by sklearn's default optimizer from the same
    start as the fixed case."""
    kernel = ConstantKernel(SF2, BOUNDS) * RBF(ELL, BOUNDS)
    gpc = fit_gpc(kernel, X, y, optimizer="fmin_l_bfgs_b")
    learned = gpc.kernel_
    sf2 = float(learned.k1.constant_value)
    return {
        "start": {"sf2": SF2, "ell": ELL},
        "bounds": list(BOUNDS),
        "sf2": sf2,
        "sf": float(np.sqrt(sf2)),
        "ell": float(learned.k2.length_scale),
        "log_marginal_likelihood": float(gpc.log_marginal_likelihood_value_),
    }


def build_fixture():
    """Assemble the whole fixture as a JSON-serialisable dict."""
    X, y, Xs = make_data(np.random.RandomState(SEED))
    fixture = {
        "notes": NOTES,
        "sklearn_version": sklearn.__version__,
        "seed": SEED,
        "likelihood": "logistic",
        "kernel": {
            "type": "SE",
            "sf2": SF2,
            "sf": float(np.sqrt(SF2)),
            "ell": ELL,
        },
        "X": X.tolist(),
        "y": y.tolist(),
        "Xs": Xs.tolist(),
        "logistic_predictive_lambdas": _gpc.LAMBDAS.ravel().tolist(),
        "logistic_predictive_coefs": _gpc.COEFS.ravel().tolist(),
    }
    fixture.update(fixed_case(X, y, Xs))
    fixture["optimized"] = optimized_case(X, y)
    return fixture


def main():
    """Write the fixture file."""
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    OUTPUT.write_text(json.dumps(build_fixture(), indent=1) + "\n")
    print(f"wrote {OUTPUT}")


if __name__ == "__main__":
    main()
