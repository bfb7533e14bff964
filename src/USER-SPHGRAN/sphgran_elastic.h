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
   The local pieces of elastic SPH in Tayeb, Mao & Zhang, IMECE2016-67553:
   the Jaumann stress rate (Eq. 5-6), Monaghan's artificial viscosity
   (Eq. 12-13) and the Gray-Monaghan artificial stress (Eq. 17-25).
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_ELASTIC_H
#define LMP_SPHGRAN_ELASTIC_H

#include "lmptype.h"    // _noalias

#include <Eigen/Dense>
#include <cmath>

namespace SPHGRAN {

using Tensor2 = Eigen::Matrix2d;

// Jaumann rate, Eq. 5-6: ds/dt = 2 G e' + W s - s W, where
// W = (L - L^T)/2 is the rotation rate (Eq. 6), L = grad v (L_ab = dv_a/dx_b).
// e' is the deviatoric strain rate of plane strain: the in-plane strain rate
// minus a third of its trace, since e_zz = 0 (reading: the paper is silent).
inline Tensor2 jaumann_stress_rate(const Tensor2 &deviatoric_stress,
                                   const Tensor2 &velocity_gradient, double shear_modulus)
{
  const Tensor2 strain_rate = 0.5 * (velocity_gradient + velocity_gradient.transpose());
  const Tensor2 rotation_rate = 0.5 * (velocity_gradient - velocity_gradient.transpose());
  const Tensor2 deviatoric_strain_rate =
      strain_rate - (strain_rate.trace() / 3.0) * Tensor2::Identity();
  return 2.0 * shear_modulus * deviatoric_strain_rate + rotation_rate * deviatoric_stress -
      deviatoric_stress * rotation_rate;
}

// Monaghan's artificial viscosity Pi_ij, Eq. 12-13, acting only on approach.
// v_dot_x = (v_i - v_j).(x_i - x_j); the 0.01 h^2 keeps mu finite as r -> 0.
// Receding pairs (v_dot_x >= 0) get mu = 0 without a branch, so that the
// loop below vectorises.
inline double artificial_viscosity(double v_dot_x, double r_squared, double h,
                                   double mean_sound_speed, double mean_density, double alpha,
                                   double beta)
{
  const double approach = 0.5 * (v_dot_x - std::fabs(v_dot_x));    // min(v_dot_x, 0)
  // mu = h approach / d; Pi = mu (-alpha c + beta mu) / rho, with one division
  const double d = r_squared + 0.01 * h * h;
  const double h_approach = h * approach;
  return h_approach * (-alpha * mean_sound_speed * d + beta * h_approach) / (d * d * mean_density);
}

// Pi_ij for n pairs at once (the pair loop stages them column by column)
inline void artificial_viscosity_pairs(int n, const double *_noalias v_dot_x,
                                       const double *_noalias r_squared, const double *_noalias h,
                                       const double *_noalias mean_sound_speed,
                                       const double *_noalias mean_density, double alpha,
                                       double beta, double *_noalias viscosity)
{
  for (int p = 0; p < n; p++)
    viscosity[p] = artificial_viscosity(v_dot_x[p], r_squared[p], h[p], mean_sound_speed[p],
                                        mean_density[p], alpha, beta);
}

// Gray-Monaghan artificial stress R_i, Eq. 18-25: in the principal frame of
// the total stress (angle theta of Eq. 21, principal values Eq. 24-25) each
// tensile principal stress gives R' = -epsilon sigma' / rho^2 (Eq. 22-23);
// R is R' rotated back to x, y (Eq. 18-20). Tension is positive.
inline Tensor2 artificial_stress(const Tensor2 &stress, double density, double epsilon)
{
  // cos 2theta and sin 2theta of Eq. 21 from the Mohr circle, without trigonometry
  const double half_difference = 0.5 * (stress(0, 0) - stress(1, 1));
  const double radius = std::sqrt(half_difference * half_difference + stress(0, 1) * stress(0, 1));
  const double inv_radius = radius > 0.0 ? 1.0 / radius : 0.0;
  const double cos2 = radius > 0.0 ? half_difference * inv_radius : 1.0;
  const double sin2 = stress(0, 1) * inv_radius;
  const double cc = 0.5 * (1.0 + cos2), ss = 0.5 * (1.0 - cos2), sc = 0.5 * sin2;
  const double principal_xx = cc * stress(0, 0) + 2.0 * sc * stress(0, 1) + ss * stress(1, 1);
  const double principal_yy = ss * stress(0, 0) - 2.0 * sc * stress(0, 1) + cc * stress(1, 1);
  const double scale = -epsilon / (density * density);
  const double r_xx = principal_xx > 0.0 ? scale * principal_xx : 0.0;
  const double r_yy = principal_yy > 0.0 ? scale * principal_yy : 0.0;
  Tensor2 r;
  r(0, 0) = r_xx * cc + r_yy * ss;
  r(1, 1) = r_xx * ss + r_yy * cc;
  r(0, 1) = r(1, 0) = (r_xx - r_yy) * sc;
  return r;
}

// Total Lagrangian SPH (Bonet & Lok 1999 in the reference configuration):
// F and its rate Fdot from the corrected reference-kernel sums, positions at
// the end of a step of dt and velocities of its midpoint. Since F is linear
// in the positions, F - dt/2 Fdot is F at the midpoint, and
// L = Fdot F_mid^-1 is the step's velocity gradient, centred in time.
inline Tensor2 midstep_velocity_gradient(const Tensor2 &deformation_gradient,
                                         const Tensor2 &deformation_rate, double dt)
{
  const Tensor2 midstep = deformation_gradient - (0.5 * dt) * deformation_rate;
  return deformation_rate * midstep.inverse();
}

// The momentum term of the total form, P B0^-1 with P = J sigma F^-T the
// first Piola-Kirchhoff stress: f_i = sum_j V0_i V0_j (P_i B0_i^-1 +
// P_j B0_j^-1) grad_0 W_ij is the transpose of the operator that gives
// Fdot, so the forces' power is -sum V sigma : L (energy), and since
// sum_j V0_j (x_j - x_i) (x) B0_i^-1 grad_0 W_ij = F_i, the couple of
// particle i is V0_i J (sigma - sigma^T) = 0 (angular momentum).
inline Tensor2 first_piola_term(const Tensor2 &stress, const Tensor2 &deformation_gradient,
                                const Tensor2 &inverse_reference_correction)
{
  const double jacobian = deformation_gradient.determinant();
  return jacobian * stress * deformation_gradient.inverse().transpose() *
      inverse_reference_correction;
}

// Quadratic-consistent gradient of the total form, a moving-least-squares
// fit in the reference configuration: with the basis P(D) = (Dx, Dy, Dx^2,
// Dx Dy, Dy^2) of D = (X_j - X_i) / h and the moments
// M_i = sum_j V0_j W_ij P P^T, the gradient of a field f is
// sum_j V0_j (f_j - f_i) c_ij with c_ij = (first two rows of M_i^-1) P W_ij / h,
// exact for fields up to quadratic (the bending of a plate, which the linear
// correction gets wrong at free faces, where the neighbourhood is one-sided).
// It reproduces linear fields, so sum_j V0_j (X_j - X_i) (x) c_ij = I: the
// couple and energy arguments of first_piola_term hold with c_ij for
// B0^-1 grad_0 W_ij.
constexpr int QUADRATIC_BASIS = 5;
constexpr int QUADRATIC_MOMENTS = 15;    // the upper triangle of M
constexpr int QUADRATIC_FIT = 2 * QUADRATIC_BASIS;
using QuadraticBasis = Eigen::Matrix<double, QUADRATIC_BASIS, 1>;

inline QuadraticBasis quadratic_basis(double dx, double dy)
{
  QuadraticBasis p;
  p << dx, dy, dx * dx, dx * dy, dy * dy;
  return p;
}

// adds V0_j W_ij P P^T to the upper triangle, row by row
inline void add_quadratic_moments(double *moments, const QuadraticBasis &p, double weight)
{
  int k = 0;
  for (int a = 0; a < QUADRATIC_BASIS; a++)
    for (int b = a; b < QUADRATIC_BASIS; b++) moments[k++] += weight * p(a) * p(b);
}

// the first two rows of M^-1, row by row; where M cannot be inverted (too
// few neighbours, or all on a line) the linear fit's rows instead, from the
// pseudo-inverse of M's upper-left 2 x 2 block (neighbours on a line give
// the gradient along it and none across; no neighbours, zeros)
inline void quadratic_fit_rows(const double *moments, double *rows)
{
  Eigen::Matrix<double, QUADRATIC_BASIS, QUADRATIC_BASIS> m;
  int k = 0;
  for (int a = 0; a < QUADRATIC_BASIS; a++)
    for (int b = a; b < QUADRATIC_BASIS; b++) m(a, b) = m(b, a) = moments[k++];
  for (int c = 0; c < QUADRATIC_FIT; c++) rows[c] = 0.0;
  Eigen::LLT<Eigen::Matrix<double, QUADRATIC_BASIS, QUADRATIC_BASIS>> full(m);
  if (full.info() == Eigen::Success && full.rcond() > 1.0e-10) {
    const Eigen::Matrix<double, QUADRATIC_BASIS, QUADRATIC_BASIS> inverse =
        full.solve(Eigen::Matrix<double, QUADRATIC_BASIS, QUADRATIC_BASIS>::Identity());
    for (int c = 0; c < QUADRATIC_BASIS; c++) {
      rows[c] = inverse(0, c);
      rows[QUADRATIC_BASIS + c] = inverse(1, c);
    }
    return;
  }
  const Eigen::Matrix2d linear = m.topLeftCorner<2, 2>();
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix2d> decomposition(linear);
  decomposition.setThreshold(1.0e-10);
  const Eigen::Matrix2d inverse = decomposition.pseudoInverse();
  rows[0] = inverse(0, 0);
  rows[1] = inverse(0, 1);
  rows[QUADRATIC_BASIS] = inverse(1, 0);
  rows[QUADRATIC_BASIS + 1] = inverse(1, 1);
}

// c_ij = rows P(D) W_ij / h, D = (X_j - X_i) / h
inline void quadratic_gradient_weight(const double *rows, double dx, double dy, double w_over_h,
                                      double &cx, double &cy)
{
  const QuadraticBasis p = quadratic_basis(dx, dy);
  double sx = 0.0, sy = 0.0;
  for (int c = 0; c < QUADRATIC_BASIS; c++) {
    sx += rows[c] * p(c);
    sy += rows[QUADRATIC_BASIS + c] * p(c);
  }
  cx = sx * w_over_h;
  cy = sy * w_over_h;
}

// Hourglass control of the total form (a reading beyond the paper, option
// hourglass of pair_style sphgran/elastic). A collocated gradient sees a
// displacement only through its differences over the kernel, with odd
// weights, so a displacement that alternates from row to row of a regular
// lattice reads no strain at all, and the rings of a disk have nearly such
// modes: they cost no elastic energy, so a loaded disk's stress alternates
// from particle to particle (the Brazilian disk's centre) and its energy
// depends on how its lattice sits under the load. The energy
//   E = sum_i sum_j k_ij delta_ij^2 / 2  (ordered pairs of one disk),
//   delta_ij = (|x_j - x_i|^2 - |F_i (X_j - X_i)|^2) / (2 |X_j - X_i|),
// the part of a pair's length that i's deformation gradient does not
// predict (to first order in the strain; a polynomial in the positions, so
// smooth everywhere), is zero for every homogeneous deformation (patch
// tests are untouched) and unchanged by rotations and translations (both
// momenta exact); k_ij = alpha G V0_i V0_j W0_ij / r0_ij^2 is the pair
// stiffness of Ganzenmueller's hourglass control (2015), whose central
// force is the r-derivative of E alone. Here the force is all of -grad E:
// the central part k_ij (delta_ij + delta_ji) (x_j - x_i) / r0_ij and,
// through F_i, dE/dF_i = -A_i with A_i = sum_j k_ij delta_ij y_ij (x)
// (X_j - X_i) / r0_ij, y_ij = F_i (X_j - X_i), which enters the momentum
// equation like a first Piola stress -A_i / V0_i.
// (from 1 / r0_ij, which the pair loop needs anyway: one division per pair)
inline double hourglass_pair_stiffness(double alpha, double shear_modulus, double volume_i,
                                       double volume_j, double reference_kernel,
                                       double inverse_reference_distance)
{
  return alpha * shear_modulus * volume_i * volume_j * reference_kernel *
      inverse_reference_distance * inverse_reference_distance;
}

// delta_ij for the reference separation X = X_j - X_i, the pair's
// displacement u = u_j - u_i and G = F_i - I, as
// (u - G X) . (2 X + u + G X) / (2 |X|), the same as the squared lengths'
// difference but formed from terms as small as the strain (the squared
// lengths cancel to the hourglass part, which round-off would swamp);
// predicted: y_ij = X + G X
inline double hourglass_discrepancy(const Tensor2 &displacement_gradient, double dX_x, double dX_y,
                                    double du_x, double du_y, double inverse_reference_length,
                                    Eigen::Vector2d &predicted)
{
  const Eigen::Vector2d separation(dX_x, dX_y), displacement(du_x, du_y);
  const Eigen::Vector2d stretch = displacement_gradient * separation;
  predicted = separation + stretch;
  return 0.5 * (displacement - stretch).dot(2.0 * separation + displacement + stretch) *
      inverse_reference_length;
}

// The highest frequency of a disk's linearised operator with hourglass
// control over that without, squared, bounded from above: the largest
// eigenvalues of the 61- and 127-particle disks' stiffness (h = 1.5 dp,
// tools/brazilian_static_model.py) rise by at most 1.041, 1.086, 1.269 and
// 2.268 times at alpha 1, 2, 5 and 10; this gives 1.05, 1.12, 1.45 and 2.4
inline double hourglass_signal_factor_squared(double alpha)
{
  return 1.0 + 0.04 * alpha + 0.01 * alpha * alpha;
}

// sigma : L, the stress power per unit volume, of sigma = s - p I (Eq. 4)
inline double stress_power(double pressure, const Tensor2 &deviatoric_stress,
                           const Tensor2 &velocity_gradient)
{
  const Tensor2 sigma = deviatoric_stress - pressure * Tensor2::Identity();
  return (sigma.array() * velocity_gradient.array()).sum();
}

// Total stress of Eq. 4, sigma = -p I + s, from the three stored deviatoric components.
inline Tensor2 total_stress(double pressure, double s_xx, double s_yy, double s_xy)
{
  Tensor2 sigma;
  sigma << s_xx - pressure, s_xy, s_xy, s_yy - pressure;
  return sigma;
}

// The fastest signal the scheme carries: the plane-strain P wave of the EOS
// bulk modulus (rho c^2) and the shear modulus, c_P^2 = c^2 + 4 G / (3 rho).
inline double signal_speed_squared(double bulk_sound_speed_squared, double shear_modulus,
                                   double density)
{
  return bulk_sound_speed_squared + 4.0 * shear_modulus / (3.0 * density);
}

inline double signal_speed(double bulk_sound_speed_squared, double shear_modulus, double density)
{
  return std::sqrt(signal_speed_squared(bulk_sound_speed_squared, shear_modulus, density));
}

}    // namespace SPHGRAN

#endif
