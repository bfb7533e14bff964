#!/usr/bin/env python3
"""Bending stiffness of the oscillating plate's particle lattice under the
velocity gradient of pair_style sphgran/elastic (gradient corrected).

Usage: plate_bending_model.py [N ...]   (particle rows across the thickness; default 10 20 40)

A column of a plate N particles thick (square lattice, spacing dp, h = 1.5 dp,
the cubic spline of Eq. 10) is given the velocity field of pure bending of a
plane-strain plate with free faces, v_x = -x y, v_y = (x^2 + nu' y^2) / 2 with
nu' = lambda / (lambda + 2 G) (so that sigma_yy = 0 and eps_xx = -y). Each
row's velocity gradient is estimated as the pair style does,
L = (sum_j V_j (v_j - v_i) (x) grad W_ij) B^-1, exact for linear fields but
not for this quadratic one where the neighbourhood is one-sided; and, for
comparison, by a quadratic-consistent kernel fit. Prints the top row's
eps_xx over the exact value and the plate's strain energy over the exact
one (both with the oscillating plate's E = 2 MPa, nu = 0.3975). A stiffness
ratio k gives a period longer by about k^(-1/2) - 1.
"""
import sys

import numpy as np

E, NU = 2e6, 0.3975
G = E / (2 * (1 + NU))
LAMBDA = E / (3 * (1 - 2 * NU)) - 2 * G / 3
NU_PLANE = LAMBDA / (LAMBDA + 2 * G)


def kernel(dx, dy, h):
    """W and grad W of the 2D cubic spline (Eq. 10) at separations (dx, dy)."""
    r = np.hypot(dx, dy)
    q = r / h
    alpha = 10.0 / (7.0 * np.pi * h * h)
    w = alpha * np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
    dw = alpha / h * np.where(q < 1, -3 * q + 2.25 * q**2, np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))
    return w, dw / r * dx, dw / r * dy


def velocity(x, y):
    return -x * y, 0.5 * (x * x + NU_PLANE * y * y)


def row_gradients(rows, quadratic):
    """Velocity gradient at x = 0 on each row, from a lattice of 13 columns."""
    dp, h = 1.0, 1.5
    x, y = np.meshgrid(np.arange(-6, 7) * dp, rows)
    x, y = x.ravel(), y.ravel()
    volume = dp * dp
    gradients = []
    for yi in rows:
        dx, dy = x, y - yi
        near = (np.hypot(dx, dy) < 2 * h) & (np.hypot(dx, dy) > 0)
        dx, dy = dx[near], dy[near]
        w, gx, gy = kernel(-dx, -dy, h)    # grad_i W_ij, x_i - x_j = (-dx, -dy)
        vx0, vy0 = velocity(0.0, yi)
        vx, vy = velocity(dx, yi + dy)
        dv = np.stack([vx - vx0, vy - vy0])
        if quadratic:
            basis = np.stack([dx, dy, dx * dx / 2, dx * dy, dy * dy / 2], 1) * np.sqrt(volume * w)[:, None]
            fit = np.linalg.lstsq(basis, (dv * np.sqrt(volume * w)).T, rcond=None)[0]
            gradients.append(fit[:2].T)
        else:
            grad = np.stack([gx, gy])
            b = np.stack([dx, dy]) @ (volume * grad).T
            gradients.append((dv @ (volume * grad).T) @ np.linalg.inv(b))
    return np.array(gradients)


def energy(gradients):
    strain = 0.5 * (gradients + gradients.transpose(0, 2, 1))
    trace = strain[:, 0, 0] + strain[:, 1, 1]
    return float(np.sum(LAMBDA * trace**2 + 2 * G * np.sum(strain * strain, axis=(1, 2))))


def main(argv):
    sizes = [int(a) for a in argv] or [10, 20, 40]
    print("rows  top eps_xx / exact (pair style, quadratic fit)  stiffness / exact (pair style, quadratic fit)"
          "  period change of the pair style's stiffness")
    for n in sizes:
        rows = (np.arange(n) + 0.5) - n / 2
        exact = np.zeros((n, 2, 2))
        exact[:, 0, 0], exact[:, 1, 1] = -rows, NU_PLANE * rows
        first, second = row_gradients(rows, False), row_gradients(rows, True)
        k1, k2 = energy(first) / energy(exact), energy(second) / energy(exact)
        print(f"{n:4d}  {first[-1, 0, 0] / -rows[-1]:.4f}, {second[-1, 0, 0] / -rows[-1]:.4f}"
              f"                              {k1:.4f}, {k2:.4f}                                  "
              f"{100 * (k1 ** -0.5 - 1):+.2f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
