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
   The 2D cubic spline kernel, Eq. 10 of Tayeb, Mao & Zhang, IMECE2016-67553.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_KERNEL_H
#define LMP_SPHGRAN_KERNEL_H

#include "lmptype.h"    // _noalias

#include <cmath>

namespace SPHGRAN {

// pi, as LAMMPS' MathConst::MY_PI (the physics headers stand without LAMMPS,
// and M_PI is not standard C++)
constexpr double PI = 3.14159265358979323846;

// max(u, 0), exact and without a branch, so that loops using it vectorise
inline double positive_part(double u)
{
  return 0.5 * (u + std::fabs(u));
}

// W and (dW/dr)/r of Eq. 10 at distance r > 0 for a kernel of 1/h and alpha_d,
// without branches, so that a loop over a particle's pairs vectorises: with
// t = max(2 - R, 0) and q = max(1 - R, 0), W = alpha_d (t^3 - 4 q^3) / 6 on
// the whole support.
inline void cubic_spline_2d(double r, double inv_h, double alpha_d, double &w, double &dw_over_r)
{
  const double R = r * inv_h;
  const double t = positive_part(2.0 - R);
  const double q = positive_part(1.0 - R);
  w = alpha_d * (t * t * t - 4.0 * q * q * q) * (1.0 / 6.0);
  dw_over_r = alpha_d * inv_h * (2.0 * q * q - 0.5 * t * t) / r;
}

// W(R, h) = alpha_d * {2/3 - R^2 + R^3/2 (R < 1); (2 - R)^3 / 6 (R < 2); 0}
// with R = r / h and alpha_d = 15 / (7 pi h^2) in 2D (Eq. 10). Support 2h.
struct CubicSpline2D {
  double h = 0.0, inv_h = 0.0, alpha_d = 0.0;

  CubicSpline2D() = default;
  explicit CubicSpline2D(double smoothing_length) :
      h(smoothing_length), inv_h(1.0 / smoothing_length),
      alpha_d(15.0 / (7.0 * PI * smoothing_length * smoothing_length))
  {
  }

  double support() const { return 2.0 * h; }

  double value(double r) const
  {
    const double R = r * inv_h;
    if (R < 1.0) return alpha_d * (2.0 / 3.0 - R * R + 0.5 * R * R * R);
    if (R < 2.0) {
      const double t = 2.0 - R;
      return alpha_d * t * t * t / 6.0;
    }
    return 0.0;
  }

  // dW/dr: the gradient with respect to x_i is dW/dr * (x_i - x_j) / r.
  double derivative(double r) const
  {
    const double R = r * inv_h;
    if (R < 1.0) return alpha_d * inv_h * (-2.0 * R + 1.5 * R * R);
    if (R < 2.0) {
      const double t = 2.0 - R;
      return -0.5 * alpha_d * inv_h * t * t;
    }
    return 0.0;
  }

  // Both at once, for the pair loops: W and (dW/dr)/r (see cubic_spline_2d)
  void evaluate(double r, double &w, double &dw_over_r) const
  {
    cubic_spline_2d(r, inv_h, alpha_d, w, dw_over_r);
  }
};

// cubic_spline_2d for n pairs, each with its kernel's 1/h and alpha_d: a loop
// without branches or aliasing that the compiler vectorises, so that the
// square roots and divisions of a particle's pairs run side by side instead
// of stalling the accumulation that needs them.
inline void evaluate_pairs(int n, const double *_noalias r_squared, const double *_noalias inv_h,
                           const double *_noalias alpha_d, double *_noalias w,
                           double *_noalias dw_over_r)
{
  for (int p = 0; p < n; p++)
    cubic_spline_2d(std::sqrt(r_squared[p]), inv_h[p], alpha_d[p], w[p], dw_over_r[p]);
}

// The colour (Eq. 37) that a half-plane of unit density filled with the
// kernel of Eq. 10 produces at distance z in front of its edge, and its
// slope: colour(q) = integral of W over the half-plane, q = z / h, and
// -d colour/dz = line_density(q) / h, where line_density is W integrated
// along a line at distance q h. colour(0) = 1/2, colour(q >= 2) = 0. This is
// the field of a flat rigid body (fix sphgran/wall) in the contact law of
// fix sphgran/contact normal colour. Tabulated once (4096 intervals over the
// support, Gauss-Legendre across each line, Simpson along the normal; colour
// interpolated as a cubic Hermite, line_density linearly).
class HalfPlaneColour2D {
 public:
  static const HalfPlaneColour2D &instance()
  {
    static const HalfPlaneColour2D table;
    return table;
  }
  // dimensionless: multiply line_density by 1/h for the slope in 1/length
  double colour(double q) const
  {
    // cubic Hermite with the slopes -line_density, so that colour and
    // line_density agree as function and derivative
    if (q <= 0.0) return colour_table[0];
    if (q >= 2.0) return 0.0;
    const double u = q / STEP;
    const int k = (int) u;
    const double t = u - k, t2 = t * t, t3 = t2 * t;
    return (2.0 * t3 - 3.0 * t2 + 1.0) * colour_table[k] -
        (t3 - 2.0 * t2 + t) * STEP * line_table[k] + (-2.0 * t3 + 3.0 * t2) * colour_table[k + 1] -
        (t3 - t2) * STEP * line_table[k + 1];
  }
  double line_density(double q) const { return interpolate(line_table, q); }

  // the kernel of Eq. 10 with h = 1, integrated along the line at distance q
  static double line_integral(double q)
  {
    // w(R) on the segments R < 1 and 1 < R < 2 of the line, where w is smooth
    static const double node[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                   -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                   0.7966664774136267,  0.9602898564975363};
    static const double weight[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                     0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                     0.2223810344533745, 0.1012285362903763};
    if (q >= 2.0) return 0.0;
    const double q2 = q * q;
    const double t_inner = q < 1.0 ? std::sqrt(1.0 - q2) : 0.0, t_outer = std::sqrt(4.0 - q2);
    const CubicSpline2D unit(1.0);
    double sum = 0.0;
    const double bounds[3] = {0.0, t_inner, t_outer};
    for (int s = 0; s < 2; s++) {
      const double half = 0.5 * (bounds[s + 1] - bounds[s]),
                   mid = 0.5 * (bounds[s + 1] + bounds[s]);
      if (half <= 0.0) continue;
      for (int k = 0; k < 8; k++) {
        const double t = mid + half * node[k];
        sum += half * weight[k] * unit.value(std::sqrt(q2 + t * t));
      }
    }
    return 2.0 * sum;    // both halves of the line
  }

 private:
  static constexpr int INTERVALS = 4096;
  static constexpr double STEP = 2.0 / INTERVALS;
  double colour_table[INTERVALS + 1], line_table[INTERVALS + 1];

  HalfPlaneColour2D()
  {
    for (int k = 0; k <= INTERVALS; k++) line_table[k] = line_integral(k * STEP);
    // colour(q) = integral of line_density from q to 2, Simpson on each
    // interval with its midpoint
    colour_table[INTERVALS] = 0.0;
    for (int k = INTERVALS - 1; k >= 0; k--) {
      const double mid = line_integral((k + 0.5) * STEP);
      colour_table[k] =
          colour_table[k + 1] + STEP / 6.0 * (line_table[k] + 4.0 * mid + line_table[k + 1]);
    }
  }

  static double interpolate(const double *table, double q)
  {
    if (q <= 0.0) return table[0];
    if (q >= 2.0) return 0.0;
    const double u = q / STEP;
    const int k = (int) u;
    const double frac = u - k;
    return table[k] + frac * (table[k + 1] - table[k]);
  }
};

}    // namespace SPHGRAN

#endif
