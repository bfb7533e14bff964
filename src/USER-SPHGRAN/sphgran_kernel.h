/* -*- c++ -*- ----------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
   The 2D cubic spline kernel, Eq. 10 of Tayeb, Mao & Zhang, IMECE2016-67553.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_KERNEL_H
#define LMP_SPHGRAN_KERNEL_H

#include <cmath>

namespace SPHGRAN {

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

  // Both at once, for the pair loops: W and (dW/dr)/r, without branches.
  // With t = max(2 - R, 0) and q = max(1 - R, 0), Eq. 10 is
  // W = alpha_d (t^3 - 4 q^3) / 6 on the whole support.
  void evaluate(double r, double &w, double &dw_over_r) const
  {
    const double R = r * inv_h;
    const double t = 2.0 - R > 0.0 ? 2.0 - R : 0.0;
    const double q = 1.0 - R > 0.0 ? 1.0 - R : 0.0;
    w = alpha_d * (t * t * t - 4.0 * q * q * q) * (1.0 / 6.0);
    dw_over_r = alpha_d * inv_h * (2.0 * q * q - 0.5 * t * t) / r;
  }
};

}    // namespace SPHGRAN

#endif
