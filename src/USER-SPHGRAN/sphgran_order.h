/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the USER-SPHGRAN developers
   USER-SPHGRAN: SPH disks for granular packings (2D).
   Bond-orientational order psi_6 of disk centres (Nelson & Halperin), so
   that a crystallised packing is not mistaken for a jammed one.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_ORDER_H
#define LMP_SPHGRAN_ORDER_H

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <vector>

namespace SPHGRAN {

struct BondOrder {
  double global = 0.0;        // |(1/N) sum_j psi_6(j)|: 1 for one hexagonal crystal
  double local_mean = 0.0;    // (1/N) sum_j |psi_6(j)|: 1 for hexagonal grains of any orientation
  int counted = 0;            // disks with at least one neighbour
};

// psi_6(j) = (1/n_j) sum_k exp(6 i theta_jk) over the neighbours k of disk j,
// those closer than cutoff_factor (r_j + r_k). The sweep along x visits only
// pairs within the largest cutoff of each other.
inline BondOrder bond_order_psi6(const std::vector<double> &x, const std::vector<double> &y,
                                 const std::vector<double> &radius, double cutoff_factor)
{
  const int n = (int) x.size();
  BondOrder order;
  if (n == 0) return order;
  std::vector<int> by_x(n);
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(), [&x](int a, int b) {
    return x[a] < x[b];
  });
  const double reach = 2.0 * cutoff_factor * *std::max_element(radius.begin(), radius.end());

  std::vector<std::complex<double>> sum(n, 0.0);
  std::vector<int> neighbours(n, 0);
  for (int a = 0; a < n; a++) {
    const int j = by_x[a];
    for (int b = a + 1; b < n; b++) {
      const int k = by_x[b];
      const double dx = x[k] - x[j];
      if (dx > reach) break;
      const double dy = y[k] - y[j];
      const double cut = cutoff_factor * (radius[j] + radius[k]);
      const double r2 = dx * dx + dy * dy;
      if (r2 >= cut * cut || r2 == 0.0) continue;
      // exp(6 i theta) without trigonometry: the sixth power of the unit bond
      const std::complex<double> unit = std::complex<double>(dx, dy) / std::sqrt(r2);
      const std::complex<double> u2 = unit * unit;
      const std::complex<double> u6 = u2 * u2 * u2;
      sum[j] += u6;
      sum[k] += u6;    // the reversed bond turns by pi: (-u)^6 = u^6
      neighbours[j]++;
      neighbours[k]++;
    }
  }
  std::complex<double> total = 0.0;
  double local = 0.0;
  for (int j = 0; j < n; j++) {
    if (neighbours[j] == 0) continue;
    const std::complex<double> psi = sum[j] / (double) neighbours[j];
    total += psi;
    local += std::abs(psi);
    order.counted++;
  }
  order.global = std::abs(total) / n;
  order.local_mean = local / n;
  return order;
}

}    // namespace SPHGRAN

#endif
