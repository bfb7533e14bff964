#!/usr/bin/env python3
"""The Brazilian test's static equilibrium with the pair style's linearised
operator, outside LAMMPS: what the centre particle's disagreement with its
neighbours comes from, and what cures it or not.

The disk of tools/make_disk.py (rings, --poles orientation by default, or the
plain rings turned as the deck once did), the corrected gradient of
pair_style sphgran/elastic (c_ij = B_i^-1 grad_i W_ij; the updated and the
total Lagrangian forms share it at small strain), plane-strain Hooke with the
EOS bulk modulus rho0 c^2 and G, the forces of the corrected momentum
equation f_i = sum_j V_i V_j (sigma_i c_ij - sigma_j c_ji); two forces F/2 on
the two top particles and on the two bottom ones. It solves K u = f and
prints the centre particle's stresses against the two-point closed form at
the centre, and its first ring's mean against the same mean of the exact
field (tools/brazilian.py, disk_stress; examples/brazilian/README.md).

Variants (each a candidate cure):
  --volumes annulus   each particle's volume its ring's annulus share (the
                      centre pi dp^2 / 4, the others pi dp^2 / 3) instead of
                      the template's equal shares
  --hexagonal-core K  the inner K rings on the hexagons of a hexagonal
                      lattice (6k particles on the hexagon of radius k dp),
                      the outer ones circles
  --quadratic         the weights of gradient quadratic (lagrangian total)
  --uniform-stress    the weights corrected, c_ij + W_ij (a_i + M_i D_ji),
                      so that a uniform stress is an equilibrium at every
                      interior particle (sum_j V_j (c_ij - c_ji) = 0) and
                      the gradient stays exact for linear fields
  --hourglass ALPHA   hourglass control: a pair stiffness alpha G V_i V_j W_ij / r^2
                      on the part of the pair's stretch that the gradient at the
                      particles does not explain, delta_i = e_ij . (u_j - u_i -
                      (grad u)_i X_ij); --hourglass-order 0: Ganzenmueller's
                      central force (delta_i + delta_j) / 2 along e_ij, 1: the
                      energy sum_i sum_j (...) delta_i^2 / 2 (linearised, the pair
                      style's option hourglass ALPHA with lagrangian total), 2: the energy with
                      delta from the quadratic fit's prediction of u_j - u_i
  --spread DEGREES    the load spread over the rim particles within DEGREES of
                      each pole (weights cos^2), against the closed form of
                      that load (the superposition of its forces' Flamant fields)
  --h-ratio H_OVER_DP the smoothing length over the spacing (1.5, the decks')
  --relaxed REACH     the interior particles (all but the centre and the rim)
                      moved to rest under a soft repulsion of range REACH dp
                      (1.2 to 1.4) from a perturbed start inside the rim: no
                      rings near the centre, no seam between a hexagonal core
                      and the rings (the first ring is then the centre's six
                      nearest particles)
  --equilibrium-penalty ALPHA
                      a penalty on the residual of the equilibrium equations at
                      every particle but the rim's, alpha h^2 / (2 M) sum_i V_i
                      |r_i|^2 with r_i = mu lap u + (lambda + mu) grad div u from
                      the quadratic fit's second derivatives and M = lambda + 2 mu
                      (Beissel & Belytschko's stabilised nodal integration, 1996):
                      zero for every solution of elasticity, so it does not bias
                      the smooth field as hourglass control does, and it sees the
                      odd-even mode the first derivatives miss
  --divergence-form   the momentum equation at the particles whose kernel lies
                      inside the disk as the corrected gradient of the stress,
                      f_i = V_i sum_j V_j (sigma_j - sigma_i) c_ij (zero for a
                      uniform stress and exact for a linear one, but not
                      conservative), the pair style's elsewhere
  --fem               not SPH: linear triangles on the Delaunay triangulation of the
                      same particles, the same loads, each node's stress the area-
                      weighted mean of its triangles', against the closed form of
                      the polygon through the rim particles (radius rings dp, not
                      R: the triangles end there): what a standard discretisation
                      with these nodes gives
  --lattice-modes     not the disk: a patch of a regular hexagonal lattice (radius
                      10.5 dp, the decks' h = 1.5 dp) and the strain the corrected
                      gradient reads at its particles whose kernel lies inside it
                      for the three modes whose displacement alternates between
                      rows of the lattice (wave vectors half a reciprocal vector,
                      k . x_ij a multiple of pi for every pair), against that of
                      a uniform stretch: whether a regular lattice escapes the
                      collocated gradient's zero-energy modes
  --ring-modes        per ring: the radial displacement's mean and cos 2 theta
                      parts, and the tangential one's sin 2 theta part, over
                      r and over the closed form's centre strain (a linear
                      field reads 1 on every ring): where the operator departs

Usage: brazilian_static_model.py [--particles 61 127] [--plain] [--volumes annulus]
                                 [--hexagonal-core 2] [--uniform-stress]
                                 [--hourglass 5 --hourglass-order 0] [--spread 30]
                                 [--ring-modes] [--relaxed 1.2] [--equilibrium-penalty 0.3]
                                 [--fem] [--divergence-form] [--lattice-modes]
"""
import argparse
import math

import numpy as np

from brazilian import RADIUS, disk_stress, spline_shape

RHO0, SOUND, SHEAR = 11340.0, 1190.0, 5.6e9


def ring_disk(rings, poles, hexagonal_core=0):
    spacing = RADIUS / (rings + 0.5)
    points = [(0.0, 0.0)]
    for k in range(1, rings + 1):
        if k <= hexagonal_core:
            corners = [k * spacing * np.array([math.cos(math.pi * m / 3), math.sin(math.pi * m / 3)])
                       for m in range(7)]
            points += [tuple(corners[m] + (corners[m + 1] - corners[m]) * i / k)
                       for m in range(6) for i in range(k)]
            continue
        offset = math.radians(90.0 - 30.0 / k) if poles else 0.0
        points += [(k * spacing * math.cos(offset + 2 * math.pi * j / (6 * k)),
                    k * spacing * math.sin(offset + 2 * math.pi * j / (6 * k))) for j in range(6 * k)]
    points = np.array(points)
    if not poles:    # the deck's old turn: two rim particles under each wall
        step = 60.0 / rings
        turn = math.radians((90.0 - step / 2) % step)
        rotation = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
        points = points @ rotation.T
    return points, spacing


def relaxed_interior(points, spacing, rings, reach, steps=4000, seed=0):
    """the particles between the centre and the rim moved to rest under the
    repulsion (1 - r / (reach dp)) between all pairs, from the rings
    perturbed by 0.05 dp, kept within (rings - 0.6) dp of the centre"""
    x = points.copy()
    radius = np.hypot(x[:, 0], x[:, 1])
    free = (radius > 0.5 * spacing) & (radius < (rings - 0.1) * spacing)
    x[free] += 0.05 * spacing * np.random.default_rng(seed).standard_normal((free.sum(), 2))
    cutoff, limit = reach * spacing, (rings - 0.6) * spacing
    for _ in range(steps):
        d = x[:, None, :] - x[None, :, :]
        r = np.hypot(d[..., 0], d[..., 1]) + np.eye(len(x))
        push = np.where(r < cutoff, 1.0 - r / cutoff, 0.0)
        np.fill_diagonal(push, 0.0)
        x[free] += 0.02 * spacing * (push[..., None] * d / r[..., None]).sum(axis=1)[free]
        radius = np.hypot(x[:, 0], x[:, 1])
        outside = free & (radius > limit)
        x[outside] *= (limit / radius[outside])[:, None]
    return x


def kernel(h):
    alpha = 15.0 / (7.0 * math.pi * h * h)

    def w(r):
        return alpha * float(spline_shape(r / h))

    def dw(r):
        q = r / h
        return alpha / h * (-2 * q + 1.5 * q * q) if q < 1 else (-0.5 * alpha / h * (2 - q) ** 2 if q < 2 else 0.0)
    return w, dw


def neighbourhoods(points, h):
    """per particle: the separations x_j - x_i and distances of its neighbours within 2h"""
    for xi in points:
        d = points - xi
        r = np.hypot(d[:, 0], d[:, 1])
        near = np.where((r > 0) & (r < 2 * h))[0]
        yield near, d[near], r[near]


def corrected_weights(points, volumes, h):
    """per particle: its neighbours and c_ij = B_i^-1 grad_i W_ij"""
    _, dw = kernel(h)
    weights = []
    for near, d, r in neighbourhoods(points, h):
        grad = np.array([dw(x) / x for x in r])[:, None] * -d
        b = (volumes[near][:, None] * d).T @ grad
        weights.append((near, (np.linalg.inv(b) @ grad.T).T))
    return weights


def quadratic_fits(points, volumes, h):
    """per particle: its neighbours and the MLS fit's five rows (u_x, u_y, u_xx, u_xy, u_yy
    of a field from its values f_j - f_i)"""
    w, _ = kernel(h)
    fits = []
    for near, d, r in neighbourhoods(points, h):
        scaled = d / h
        basis = np.stack([scaled[:, 0], scaled[:, 1], scaled[:, 0] ** 2, scaled[:, 0] * scaled[:, 1],
                          scaled[:, 1] ** 2], axis=1)
        wij = np.array([w(x) for x in r])
        moments = (volumes[near][:, None] * wij[:, None] * basis).T @ basis
        rows = np.linalg.inv(moments) @ (basis * (volumes[near] * wij)[:, None]).T
        # derivatives: divide by h, h^2 (u_xx's coefficient is u_xx h^2 / 2)
        rows[:2] /= h
        rows[2:] /= h * h
        fits.append((near, rows))
    return fits


def quadratic_weights(points, volumes, h):
    """gradient quadratic's weights: c_ij = (first two rows of M_i^-1) p W_ij / h"""
    return [(near, (rows[:2] / volumes[near]).T) for near, rows in quadratic_fits(points, volumes, h)]


def uniform_stress_weights(points, volumes, h, weights):
    """the least-norm correction W_ij (a_i + M_i D_ji) that keeps the
    gradient exact for linear fields and makes sum_j V_j (c_ij - c_ji) zero
    at the particles whose support lies inside the disk"""
    w, _ = kernel(h)
    n = len(points)
    where = [{j: k for k, j in enumerate(near)} for near, _ in weights]
    rows, rhs = [], []
    for i, (near, c) in enumerate(weights):
        linear = np.zeros((4, 6 * n))
        moment = np.zeros((2, 2))
        for k, j in enumerate(near):
            d = points[j] - points[i]
            wij = w(np.hypot(*d))
            moment += volumes[j] * np.outer(d, c[k])
            for p in range(2):
                for q in range(2):
                    linear[2 * p + q, 6 * i + q] += volumes[j] * d[p] * wij
                    linear[2 * p + q, 6 * i + 2 + 2 * q: 6 * i + 4 + 2 * q] += volumes[j] * d[p] * wij * d
        rows.append(linear)
        rhs.append((np.eye(2) - moment).ravel())
        if np.hypot(*points[i]) + 2 * h > RADIUS:
            continue    # a free surface needs tractions to hold a uniform stress
        balance = np.zeros((2, 6 * n))
        residual = np.zeros(2)
        for k, j in enumerate(near):
            d = points[j] - points[i]
            wij = w(np.hypot(*d))
            residual += volumes[j] * (c[k] - weights[j][1][where[j][i]])
            for q in range(2):
                balance[q, 6 * i + q] += volumes[j] * wij
                balance[q, 6 * i + 2 + 2 * q: 6 * i + 4 + 2 * q] += volumes[j] * wij * d
                balance[q, 6 * j + q] -= volumes[j] * wij
                balance[q, 6 * j + 2 + 2 * q: 6 * j + 4 + 2 * q] += volumes[j] * wij * d
        rows.append(balance)
        rhs.append(-residual)
    x = np.linalg.lstsq(np.vstack(rows), np.concatenate(rhs), rcond=None)[0]
    fixed = []
    for i, (near, c) in enumerate(weights):
        c = c.copy()
        for k, j in enumerate(near):
            d = points[j] - points[i]
            c[k] += w(np.hypot(*d)) * (x[6 * i: 6 * i + 2] + x[6 * i + 2: 6 * i + 6].reshape(2, 2) @ d)
        fixed.append((near, c))
    return fixed


def gradient_rows(n, i, near, c, volumes):
    """(du_x/dx, du_x/dy, du_y/dx, du_y/dy) at i as rows over u"""
    grad = np.zeros((4, 2 * n))
    for m, j in enumerate(near):
        for q in range(2):
            for p in range(2):
                grad[2 * q + p, 2 * j + q] += volumes[j] * c[m, p]
                grad[2 * q + p, 2 * i + q] -= volumes[j] * c[m, p]
    return grad


def discrepancy_row(n, i, j, d, grad):
    """delta = e . (u_j - u_i - (grad u) d) as a row over u, with e = d / |d|"""
    e = d / np.hypot(*d)
    a = np.zeros(2 * n)
    a[2 * j: 2 * j + 2] += e
    a[2 * i: 2 * i + 2] -= e
    return a - sum(e[q] * d[p] * grad[2 * q + p] for q in range(2) for p in range(2))


def hourglass_stiffness(points, volumes, weights, h, alpha, order=1):
    """a pair stiffness alpha G V_i V_j W_ij / r^2 on delta, the part of the
    pair's stretch that the field's fit at the particles does not explain:
    order 0, Ganzenmueller's central force (delta_i + delta_j) / 2 along e_ij
    (a non-symmetric stiffness); 1, the energy sum_i sum_j (...) delta_i^2 / 2;
    2, the same with delta from the quadratic fit's prediction of u_j - u_i"""
    w, _ = kernel(h)
    n = len(points)
    k = np.zeros((2 * n, 2 * n))
    grads = [gradient_rows(n, i, near, c, volumes) for i, (near, c) in enumerate(weights)]
    fits = quadratic_fits(points, volumes, h) if order == 2 else None
    for i, (near, _) in enumerate(weights):
        for j in near:
            d = points[j] - points[i]
            r = np.hypot(*d)
            stiffness = alpha * SHEAR * volumes[i] * volumes[j] * w(r) / r ** 2
            if order == 0:
                if j > i:    # each pair once: f_i = stiffness mean.u e, -f_i on j
                    mean = 0.5 * (discrepancy_row(n, i, j, d, grads[i]) + discrepancy_row(n, j, i, -d, grads[j]))
                    e = d / r
                    k[2 * i: 2 * i + 2] -= stiffness * np.outer(e, mean)
                    k[2 * j: 2 * j + 2] += stiffness * np.outer(e, mean)
                continue
            if order == 2:
                # the fit's prediction of u_j - u_i: gradient and half the Hessian along d
                near_fit, rows = fits[i]
                predict = np.array([d[0], d[1], d[0] ** 2, d[0] * d[1], d[1] ** 2]) @ rows
                a = discrepancy_row(n, i, j, d, np.zeros((4, 2 * n)))
                e = d / r
                for q in range(2):
                    a[2 * near_fit + q] -= e[q] * predict
                    a[2 * i + q] += e[q] * predict.sum()
            else:
                a = discrepancy_row(n, i, j, d, grads[i])
            k += stiffness * np.outer(a, a)
    return k


def plane_strain_hooke():
    """(sigma_xx, sigma_yy, sigma_xy) from (eps_xx, eps_yy, 2 eps_xy): the EOS
    bulk modulus rho0 c^2 and G"""
    lame = RHO0 * SOUND ** 2 - 2 * SHEAR / 3
    return np.array([[lame + 2 * SHEAR, lame, 0], [lame, lame + 2 * SHEAR, 0], [0, 0, SHEAR]])


def elastic_operator(points, volumes, weights):
    """the strain operator (eps_xx, eps_yy, 2 eps_xy per particle from u), plane-strain
    Hooke with the EOS bulk modulus and G, and the stiffness sum_i V_i S_i^T C S_i"""
    n = len(points)
    hooke = plane_strain_hooke()
    strain = np.zeros((3 * n, 2 * n))
    for i, (near, c) in enumerate(weights):
        for k, j in enumerate(near):
            for column, sign in ((2 * j, 1.0), (2 * i, -1.0)):
                v = sign * volumes[j]
                strain[3 * i, column] += v * c[k, 0]
                strain[3 * i + 1, column + 1] += v * c[k, 1]
                strain[3 * i + 2, column] += v * c[k, 1]
                strain[3 * i + 2, column + 1] += v * c[k, 0]
    stiffness = sum(volumes[i] * strain[3 * i: 3 * i + 3].T @ hooke @ strain[3 * i: 3 * i + 3] for i in range(n))
    return strain, hooke, stiffness


def pole_loads(points, spacing, rings, spread):
    """vertical forces summing to 1 on the rim particles within `spread` degrees
    of each pole, weights cos^2(pi a / 2 spread) of the angle a from the pole
    (0: the two particles at each pole, F/2 each), and that load as
    brazilian.disk_stress takes it: (signed angle from the top pole, share)
    of each loaded particle of the top"""
    n = len(points)
    radius = np.hypot(points[:, 0], points[:, 1])
    from_pole = np.arctan2(np.abs(points[:, 0]), np.abs(points[:, 1]))
    rim = radius > radius.max() - 0.1 * spacing
    if spread > 0.0:
        share = np.where(rim & (from_pole < math.radians(spread)),
                         np.cos(0.5 * math.pi * from_pole / math.radians(spread)) ** 2, 0.0)
    else:
        share = np.where(rim & (from_pole < math.radians(30.0 / rings) + 1e-9), 1.0, 0.0)
    top = points[:, 1] > 0
    share = np.where(top, share / share[top].sum(), share / share[~top].sum())
    load = np.zeros(2 * n)
    load[1::2] = np.where(top, -share, share)
    loaded = np.where(top & (share > 0))[0]
    return load, [(math.atan2(points[k, 0], points[k, 1]), share[k]) for k in loaded]


def exact_readings(points, loads, radius=RADIUS):
    """the exact field of the load (brazilian.disk_stress, F = 1) at the
    centre and averaged over the centre's six nearest particles (the first
    ring), as the model reads its own: (sigma_xx, sigma_yy) of each"""
    ring = np.argsort(np.hypot(points[:, 0], points[:, 1]))[1:7]
    centre = disk_stress(np.zeros((1, 2)), 1.0, loads, radius)[0, :2]
    return centre, disk_stress(points[ring], 1.0, loads, radius)[:, :2].mean(axis=0)


def ring_modes(points, spacing, rings, u, hooke, exact):
    """per ring k: its mean radial displacement and the cos 2 theta parts of
    the radial and tangential ones, each over k dp and over what the closed
    form's centre strain gives (a linear field reads 1 on every ring)"""
    strain = np.linalg.solve(hooke[:2, :2], exact)
    mean, shear = 0.5 * (strain[0] + strain[1]), 0.5 * (strain[0] - strain[1])
    radius = np.hypot(points[:, 0], points[:, 1])
    theta = np.arctan2(points[:, 1], points[:, 0])
    u = u.reshape(-1, 2)
    u_r = u[:, 0] * np.cos(theta) + u[:, 1] * np.sin(theta)
    u_t = -u[:, 0] * np.sin(theta) + u[:, 1] * np.cos(theta)
    rows = []
    for k in range(1, rings + 1):
        ring = np.abs(radius - k * spacing) < 0.1 * spacing
        r = k * spacing
        rows.append((k, u_r[ring].mean() / (r * mean),
                     2 * (u_r[ring] * np.cos(2 * theta[ring])).mean() / (r * shear),
                     -2 * (u_t[ring] * np.sin(2 * theta[ring])).mean() / (r * shear)))
    return rows


def equilibrium_penalty_stiffness(points, volumes, h, hooke, spacing, rings, alpha):
    """alpha h^2 / M sum_i V_i R_i^T R_i over the particles inside the rim, R_i
    the rows of the residual mu lap u + (lambda + mu) grad div u at i"""
    n = len(points)
    lame, shear = hooke[0, 1], hooke[2, 2]
    modulus = lame + 2 * shear
    radius = np.hypot(points[:, 0], points[:, 1])
    k = np.zeros((2 * n, 2 * n))
    for i, (near, rows) in enumerate(quadratic_fits(points, volumes, h)):
        if radius[i] > (rings - 0.5) * spacing:
            continue    # the rim carries the loads: its residual is the load
        u_xx, u_xy, u_yy = 2 * rows[2], rows[3], 2 * rows[4]
        residual = np.zeros((2, 2 * n))
        for row, column, weight in ((0, 0, modulus * u_xx + shear * u_yy), (0, 1, (lame + shear) * u_xy),
                                    (1, 1, shear * u_xx + modulus * u_yy), (1, 0, (lame + shear) * u_xy)):
            residual[row, 2 * near + column] += weight
            residual[row, 2 * i + column] -= weight.sum()
        k += alpha * h * h / modulus * volumes[i] * residual.T @ residual
    return k


def lattice_mode_strains(h_ratio, radius=10.5):
    """the largest strain the corrected gradient reads at the particles of a
    hexagonal patch (spacing 1) whose kernel lies inside it, for unit
    displacements alternating between rows (the three M points of the
    Brillouin zone, each displacement direction), and for a uniform stretch of
    0.01 along x"""
    rows = math.sqrt(3) / 2
    points = np.array([(a + 0.5 * b, b * rows) for a in range(-13, 14) for b in range(-13, 14)
                       if (a + 0.5 * b) ** 2 + (b * rows) ** 2 < radius ** 2])
    n, h = len(points), h_ratio
    strain, _, _ = elastic_operator(points, np.full(n, rows), corrected_weights(points, np.full(n, rows), h))
    inner = np.hypot(points[:, 0], points[:, 1]) < radius - 2 * h - 0.5
    largest = []
    for wave in ((math.pi, -math.pi / math.sqrt(3)), (0.0, 2 * math.pi / math.sqrt(3)),
                 (math.pi, math.pi / math.sqrt(3))):
        for direction in (0, 1):
            u = np.zeros(2 * n)
            u[direction::2] = np.cos(points @ np.array(wave))
            largest.append(np.abs((strain @ u).reshape(n, 3)[inner]).max())
    u = np.zeros(2 * n)
    u[0::2] = 0.01 * points[:, 0]
    return largest, np.abs((strain @ u).reshape(n, 3)[inner]).max()


def fem_centre_errors(points, spacing, rings):
    """linear triangles on the particles (their Delaunay triangulation): the
    centre node's and the first ring's stresses against the closed form of
    the disk of radius rings dp (the polygon the triangles fill)"""
    import matplotlib.tri
    n = len(points)
    hooke = plane_strain_hooke()
    stiffness = np.zeros((2 * n, 2 * n))
    elements = []
    for corners in matplotlib.tri.Triangulation(points[:, 0], points[:, 1]).triangles:
        x = points[corners]
        signed = 0.5 * ((x[1, 0] - x[0, 0]) * (x[2, 1] - x[0, 1]) - (x[2, 0] - x[0, 0]) * (x[1, 1] - x[0, 1]))
        area = abs(signed)
        dn_dx = np.array([x[1, 1] - x[2, 1], x[2, 1] - x[0, 1], x[0, 1] - x[1, 1]]) / (2 * signed)
        dn_dy = np.array([x[2, 0] - x[1, 0], x[0, 0] - x[2, 0], x[1, 0] - x[0, 0]]) / (2 * signed)
        strain = np.zeros((3, 6))
        strain[0, 0::2], strain[1, 1::2] = dn_dx, dn_dy
        strain[2, 0::2], strain[2, 1::2] = dn_dy, dn_dx
        dofs = np.ravel([[2 * c, 2 * c + 1] for c in corners])
        stiffness[np.ix_(dofs, dofs)] += area * strain.T @ hooke @ strain
        elements.append((corners, dofs, strain, area))
    load, loads = pole_loads(points, spacing, rings, 0.0)
    u = np.linalg.lstsq(stiffness, load, rcond=None)[0]
    nodal, area_sum = np.zeros((n, 3)), np.zeros(n)
    for corners, dofs, strain, area in elements:
        nodal[corners] += area * (hooke @ strain @ u[dofs])
        area_sum[corners] += area
    nodal /= area_sum[:, None]
    centre, ring_mean = exact_readings(points, loads, rings * spacing)
    radius = np.hypot(points[:, 0], points[:, 1])
    ring = np.argsort(radius)[1:7]
    return nodal[np.argmin(radius), :2] / centre - 1, nodal[ring, :2].mean(axis=0) / ring_mean - 1


def divergence_stiffness(points, volumes, weights, strain, hooke, h):
    """-V_i (div sigma)_i with the divergence from the corrected gradient of the
    particles' stresses, sum_j V_j (sigma_j - sigma_i) c_ij, as rows over u"""
    n = len(points)
    divergence = np.zeros((2 * n, 3 * n))    # (sigma_xx, sigma_yy, sigma_xy) per particle
    for i, (near, c) in enumerate(weights):
        for k, j in enumerate(near):
            for column, sign in ((j, volumes[j]), (i, -volumes[j])):
                divergence[2 * i, 3 * column] += sign * c[k, 0]
                divergence[2 * i, 3 * column + 2] += sign * c[k, 1]
                divergence[2 * i + 1, 3 * column + 2] += sign * c[k, 0]
                divergence[2 * i + 1, 3 * column + 1] += sign * c[k, 1]
    stress = np.kron(np.eye(n), hooke) @ strain
    return -np.repeat(volumes, 2)[:, None] * (divergence @ stress)


def centre_errors(points, spacing, volumes, weights, h=0.0, hourglass=0.0, hourglass_order=1,
                  rings=0, spread=0.0, modes=False, penalty=0.0, divergence=False):
    n = len(points)
    strain, hooke, stiffness = elastic_operator(points, volumes, weights)
    if divergence:
        inside = np.repeat(np.hypot(points[:, 0], points[:, 1]) + 2 * h < RADIUS * (1 - 1e-9), 2)
        stiffness = np.where(inside[:, None], divergence_stiffness(points, volumes, weights, strain, hooke, h),
                             stiffness)
    if hourglass > 0.0:
        stiffness += hourglass_stiffness(points, volumes, weights, h, hourglass, hourglass_order)
    if penalty > 0.0:
        stiffness += equilibrium_penalty_stiffness(points, volumes, h, hooke, spacing, rings, penalty)
    load, loads = pole_loads(points, spacing, rings, spread)
    exact, exact_ring = exact_readings(points, loads)
    u = np.linalg.lstsq(stiffness, load, rcond=None)[0]
    stress = (strain @ u).reshape(n, 3) @ hooke.T
    # the softest deformations the operator sees, past the 3 rigid motions
    # (singular values of the strain operator over its largest)
    singular = np.sort(np.linalg.svd(strain, compute_uv=False))
    softest = singular[3:6] / singular[-1]
    radius = np.hypot(points[:, 0], points[:, 1])
    ring = np.argsort(radius)[1:7]    # the centre's six nearest: the first ring
    return (stress[np.argmin(radius), :2] / exact - 1, stress[ring, :2].mean(axis=0) / exact_ring - 1,
            softest, ring_modes(points, spacing, rings, u, hooke, exact) if modes else [])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--particles", type=int, nargs="+", default=[61, 91, 127])
    parser.add_argument("--plain", action="store_true", help="the plain rings, turned (not --poles)")
    parser.add_argument("--volumes", choices=["equal", "annulus"], default="equal")
    parser.add_argument("--hexagonal-core", type=int, default=0, metavar="K")
    parser.add_argument("--quadratic", action="store_true")
    parser.add_argument("--uniform-stress", action="store_true")
    parser.add_argument("--hourglass", type=float, default=0.0, metavar="ALPHA")
    parser.add_argument("--hourglass-order", type=int, choices=[0, 1, 2], default=1)
    parser.add_argument("--spread", type=float, default=0.0, metavar="DEGREES")
    parser.add_argument("--ring-modes", action="store_true")
    parser.add_argument("--relaxed", type=float, default=0.0, metavar="REACH")
    parser.add_argument("--h-ratio", type=float, default=1.5, metavar="H_OVER_DP")
    parser.add_argument("--equilibrium-penalty", type=float, default=0.0, metavar="ALPHA")
    parser.add_argument("--divergence-form", action="store_true")
    parser.add_argument("--fem", action="store_true")
    parser.add_argument("--lattice-modes", action="store_true")
    args = parser.parse_args(argv)
    if args.lattice_modes:
        largest, stretch = lattice_mode_strains(args.h_ratio)
        print(f"hexagonal lattice, h = {args.h_ratio} dp: largest strain of the six row-alternating unit modes "
              + " ".join(f"{v:.1e}" for v in largest) + f"; of a uniform stretch 0.01: {stretch:.4f}")
        return 0
    print("particles  centre xx   centre yy   ring xx   ring yy   (against the exact field's same reading)"
          "   softest deformations")
    for n in args.particles:
        rings = round((math.sqrt(9 + 12 * (n - 1)) - 3) / 6)
        points, spacing = ring_disk(rings, not args.plain, args.hexagonal_core)
        if args.relaxed > 0.0:
            points = relaxed_interior(points, spacing, rings, args.relaxed)
        if args.fem:
            centre, ring = fem_centre_errors(points, spacing, rings)
            print(f"{n:9d}  {100 * centre[0]:+9.1f}%  {100 * centre[1]:+9.1f}%  {100 * ring[0]:+7.1f}%  "
                  f"{100 * ring[1]:+7.1f}%   (linear triangles)")
            continue
        volumes = np.full(len(points), math.pi * RADIUS ** 2 / len(points))
        if args.volumes == "annulus":
            volumes = np.full(len(points), math.pi * spacing ** 2 / 3)
            volumes[0] = math.pi * spacing ** 2 / 4
        h = args.h_ratio * spacing
        weights = (quadratic_weights if args.quadratic else corrected_weights)(points, volumes, h)
        if args.uniform_stress:
            weights = uniform_stress_weights(points, volumes, h, weights)
        centre, ring, softest, modes = centre_errors(points, spacing, volumes, weights, h, args.hourglass,
                                                     args.hourglass_order, rings, args.spread,
                                                     args.ring_modes, args.equilibrium_penalty,
                                                     args.divergence_form)
        print(f"{n:9d}  {100 * centre[0]:+9.1f}%  {100 * centre[1]:+9.1f}%  {100 * ring[0]:+7.1f}%  "
              f"{100 * ring[1]:+7.1f}%   " + " ".join(f"{v:.4f}" for v in softest))
        for k, breathing, radial, tangential in modes:
            print(f"           ring {k}: u_r mean {breathing:+.2f}, u_r cos 2theta {radial:+.2f}, "
                  f"u_t sin 2theta {tangential:+.2f} (of the closed form's centre strain)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
