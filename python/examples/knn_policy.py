#!/usr/bin/env python3
"""A scikit-learn k-nearest-neighbours regressor as the peg-ring policy, beside the built-in ones.

It reads the contact_polar inputs of the C++ BLS policies (the tip lever's direction and size, from the
wrench and the tool's geometry: PolicyContext.map_inputs), starts from the calibration probes and refits on
every relabelled sample after each success. Then `harness compare` puts its Table II beside the committed
paper-regime result.

    PYTHONPATH=build/release/python python3 python/examples/knn_policy.py --out /tmp/knn
"""

import numpy as np
from sklearn.neighbors import KNeighborsRegressor

import example_run


class KnnPolicy:
    name = "knn"

    def __init__(self, neighbours=3):
        self.neighbours = neighbours

    def begin_run(self, context):
        self.context = context
        self.X, self.Y = np.empty((0, 5)), np.empty((0, 2))

    def features(self, wrenches):
        return np.array([self.context.map_inputs(w, "contact_polar") for w in wrenches])

    def refit(self):
        k = min(self.neighbours, len(self.X))
        self.model = KNeighborsRegressor(n_neighbors=k, weights="distance").fit(self.X, self.Y)

    def calibrate(self, wrenches, corrections):
        self.X, self.Y = self.features(wrenches), corrections
        self.refit()

    def predict(self, wrench):
        return self.model.predict(self.features([wrench]))[0]

    def update(self, wrenches, corrections):
        self.X = np.vstack([self.X, self.features(wrenches)])
        self.Y = np.vstack([self.Y, corrections])
        self.refit()


if __name__ == "__main__":
    example_run.main(KnnPolicy(), __doc__.splitlines()[0])
