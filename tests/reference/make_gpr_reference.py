#!/usr/bin/python3
"""Reference numbers for tabletop's exact GP regression, from scikit-learn.

Writes tests/data/gpr_fixture.json: a 2D fixture (35 noisy samples of a smooth function) and,
for the kernel ConstantKernel(sf2) * RBF(ell) with fixed hyperparameters and noise variance
sigma_n^2 (sklearn's `alpha`), the log marginal likelihood, its gradient with respect to
log(sf2) and log(ell) (sklearn's `eval_gradient`), and the predictive mean and std at 20 test
points. Run with /usr/bin/python3 (Debian's python3-sklearn).
"""
import json
import pathlib

import numpy as np
import sklearn
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel

SF2, ELL, NOISE_STD = 1.7, 1.3, 0.1


def main():
    rng = np.random.RandomState(2011)
    x = rng.uniform(0.0, 5.0, size=(35, 2))
    y = np.sin(x[:, 0]) * np.cos(0.7 * x[:, 1]) + NOISE_STD * rng.standard_normal(35)
    xs = rng.uniform(-0.5, 5.5, size=(20, 2))
    kernel = ConstantKernel(SF2, "fixed") * RBF(ELL, "fixed")
    gpr = GaussianProcessRegressor(kernel, alpha=NOISE_STD**2, optimizer=None,
                                   normalize_y=False)
    gpr.fit(x, y)
    mean, std = gpr.predict(xs, return_std=True)
    free = ConstantKernel(SF2) * RBF(ELL)
    gpr_free = GaussianProcessRegressor(free, alpha=NOISE_STD**2, optimizer=None)
    gpr_free.fit(x, y)
    lml, grad = gpr_free.log_marginal_likelihood(gpr_free.kernel_.theta, eval_gradient=True)
    out = {
        "notes": ("sklearn's theta is [log sf2, log ell]; tabletop's is [log ell, log sf] with "
                  "sf2 = sf^2, so d/dlog sf = 2 d/dlog sf2. The noise is fixed here (sklearn's "
                  "alpha); predictive std is of the latent f (no noise added)."),
        "sklearn_version": sklearn.__version__,
        "kernel": {"type": "SE", "sf2": SF2, "ell": ELL},
        "noise_std": NOISE_STD,
        "X": x.tolist(), "y": y.tolist(), "Xs": xs.tolist(),
        "log_marginal_likelihood": float(gpr.log_marginal_likelihood_value_),
        "lml_gradient_log_sf2_log_ell": [float(grad[0]), float(grad[1])],
        "lml_at_gradient": float(lml),
        "mean": mean.tolist(), "std": std.tolist(),
    }
    path = pathlib.Path(__file__).resolve().parents[1] / "data" / "gpr_fixture.json"
    path.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
