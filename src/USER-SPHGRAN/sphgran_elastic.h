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
