/* -*- c++ -*- ----------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
   The 2D cubic spline kernel, Eq. 10 of Tayeb, Mao & Zhang, IMECE2016-67553.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_KERNEL_H
#define LMP_SPHGRAN_KERNEL_H

#include <cmath>

namespace SPHGRAN {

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
      alpha_d(15.0 / (7.0 * M_PI * smoothing_length * smoothing_length))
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
inline void evaluate_pairs(int n, const double *__restrict r_squared,
                           const double *__restrict inv_h, const double *__restrict alpha_d,
                           double *__restrict w, double *__restrict dw_over_r)
{
  for (int p = 0; p < n; p++)
    cubic_spline_2d(std::sqrt(r_squared[p]), inv_h[p], alpha_d[p], w[p], dw_over_r[p]);
}

}    // namespace SPHGRAN

#endif
