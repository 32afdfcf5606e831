#!/usr/bin/env python3
"""A small PyTorch MLP as the peg-ring policy, trained on the calibration probes and updated online.

Inputs: the contact_polar map of the C++ policies (PolicyContext.map_inputs). After each success the MLP
takes a few Adam steps on a replay of every sample seen so far (the calibration probes and the relabelled
attempts), so it learns online, one insertion at a time. Then `harness compare` puts its Table II beside the
committed paper-regime result.

    PYTHONPATH=build/release/python python3 python/examples/mlp_policy.py --out /tmp/mlp
"""

import numpy as np
import torch

import example_run

MM = 1e3  # the network works in millimetres: corrections of 1-5 mm are then of order one


class MlpPolicy:
    name = "mlp"

    def __init__(self, hidden=32, calibration_steps=300, update_steps=30, learning_rate=3e-3):
        self.hidden, self.calibration_steps, self.update_steps, self.lr = hidden, calibration_steps, update_steps, learning_rate

    def begin_run(self, context):
        torch.set_num_threads(1)  # one run per core: the batch's --jobs already uses them all
        torch.manual_seed(context.seed % (1 << 63))
        self.context = context
        self.net = torch.nn.Sequential(torch.nn.Linear(5, self.hidden), torch.nn.Tanh(),
                                       torch.nn.Linear(self.hidden, self.hidden), torch.nn.Tanh(),
                                       torch.nn.Linear(self.hidden, 2)).double()
        self.opt = torch.optim.Adam(self.net.parameters(), lr=self.lr)
        self.X, self.Y = torch.empty(0, 5, dtype=torch.float64), torch.empty(0, 2, dtype=torch.float64)

    def features(self, wrenches):
        return torch.from_numpy(np.array([self.context.map_inputs(w, "contact_polar") for w in wrenches]))

    def train(self, steps):
        for _ in range(steps):
            self.opt.zero_grad()
            loss = torch.mean((self.net(self.X) - self.Y) ** 2)
            loss.backward()
            self.opt.step()

    def calibrate(self, wrenches, corrections):
        self.X, self.Y = self.features(wrenches), torch.from_numpy(corrections * MM)
        self.train(self.calibration_steps)

    def predict(self, wrench):
        with torch.no_grad():
            return self.net(self.features([wrench]))[0].numpy() / MM

    def update(self, wrenches, corrections):
        self.X = torch.cat([self.X, self.features(wrenches)])
        self.Y = torch.cat([self.Y, torch.from_numpy(corrections * MM)])
        self.train(self.update_steps)


if __name__ == "__main__":
    example_run.main(MlpPolicy(), __doc__.splitlines()[0])
