#!/usr/bin/env python3
"""An independent implementation of common/random.hpp's specification (splitmix64, the 53-bit uniform,
Marsaglia's polar normal with the atanh-series logarithm), written from the header's comments, not from
random.cpp. Python floats are IEEE-754 doubles with +, -, *, / and sqrt correctly rounded, so this prints
the exact bits the C++ must produce; tests/common/random_test.cpp holds its output as literals.
Run: python3 tests/common/random_reference.py"""
import math

M = 2**64
GOLDEN = 0x9E3779B97F4A7C15


def finalize(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) % M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) % M
    return z ^ (z >> 31)


class SplitMix:
    def __init__(self, seed):
        self.s = seed % M

    def word(self):
        self.s = (self.s + GOLDEN) % M
        return finalize(self.s)


def log_series(x):
    m, e = math.frexp(x)
    if m < 0.70710678118654752440:
        m *= 2.0
        e -= 1
    t = (m - 1.0) / (m + 1.0)
    t2 = t * t
    p = 1.0 / 23.0
    for k in range(10, 0, -1):  # 1/21 ... 1/3
        p = p * t2 + 1.0 / (2 * k + 1)
    log_m = 2.0 * t + 2.0 * t * (t2 * p)
    hi, lo = 6.93147180369123816490e-01, 1.90821492927058770002e-10
    return e * hi + (e * lo + log_m)


def normals(seed, n):
    g, out = SplitMix(seed), []
    while len(out) < n:
        while True:
            u = (g.word() >> 11) * 2.0**-52 - 1.0
            v = (g.word() >> 11) * 2.0**-52 - 1.0
            s = u * u + v * v
            if 0.0 < s < 1.0:
                break
        f = math.sqrt(-2.0 * log_series(s) / s)
        out += [u * f, v * f]
    return out[:n]


if __name__ == "__main__":
    g = SplitMix(42)
    print("uniform, seed 42:", ", ".join(((g.word() >> 11) * 2.0**-53).hex() for _ in range(4)))
    print("normal, seed 42:", ", ".join(x.hex() for x in normals(42, 8)))
    print("log:", ", ".join(log_series(x).hex() for x in (0.1, 0.5, 0.75, 1e-300, 3.0, 123456.789)))
