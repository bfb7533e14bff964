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
   Material constants and the Mie-Grueneisen equation of state,
   Eq. 27-32 of Tayeb, Mao & Zhang, IMECE2016-67553.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_MATERIAL_H
#define LMP_SPHGRAN_MATERIAL_H

#include <cmath>

namespace SPHGRAN {

struct Material {
  double rho0 = 0.0;     // reference density (kg/m^3)
  double c0 = 0.0;       // bulk sound speed c of Table 1 (m/s)
  double S = 0.0;        // Hugoniot slope (Eq. 31-32)
  double Gamma = 0.0;    // Grueneisen parameter (Eq. 27)
  double G = 0.0;        // shear modulus (Pa), Jaumann rate Eq. 5
  double E = 0.0;        // elastic modulus (Pa), contact stiffness Eq. 36

  double a0() const { return rho0 * c0 * c0; }                    // Eq. 30
  double b0() const { return a0() * (1.0 + 2.0 * (S - 1.0)); }    // Eq. 31
  // Eq. 32
  double c0_coeff() const { return a0() * (2.0 * (S - 1.0) + 3.0 * (S - 1.0) * (S - 1.0)); }
};

// The Mie-Grueneisen pressure, Eq. 27-29, with its isentropic sound speed.
// The coefficients are cached because the EOS runs once per particle per step.
struct MieGrueneisen {
  double rho0 = 0.0, inv_rho0 = 0.0, Gamma = 0.0, a0 = 0.0, b0 = 0.0, c0 = 0.0;

  MieGrueneisen() = default;
  explicit MieGrueneisen(const Material &m) :
      rho0(m.rho0), inv_rho0(1.0 / m.rho0), Gamma(m.Gamma), a0(m.a0()), b0(m.b0()), c0(m.c0_coeff())
  {
  }

  // p_H of Eq. 29: the cubic Hugoniot fit in compression, linear in tension.
  double hugoniot(double eta) const
  {
    return eta > 0.0 ? eta * (a0 + eta * (b0 + eta * c0)) : a0 * eta;
  }

  // dp_H / d(eta)
  double hugoniot_slope(double eta) const
  {
    return eta > 0.0 ? a0 + eta * (2.0 * b0 + 3.0 * eta * c0) : a0;
  }

  // Eq. 27 with eta = rho / rho0 - 1 (Eq. 28).
  double pressure(double rho, double e) const
  {
    const double eta = rho * inv_rho0 - 1.0;
    return (1.0 - 0.5 * Gamma * eta) * hugoniot(eta) + Gamma * rho * e;
  }

  // Eq. 27 and the isentropic sound speed squared, c^2 = dp/drho|_e +
  // (p / rho^2) dp/de|_rho, from one Hugoniot evaluation (the pair style needs
  // both for every particle every step). c^2 is floored at a small fraction of
  // the reference value: deep in tension the EOS can give c^2 <= 0, where the
  // scheme still needs a signal speed.
  void state(double rho, double e, double &p, double &c2) const
  {
    const double eta = rho * inv_rho0 - 1.0;
    const double ph = hugoniot(eta);
    p = (1.0 - 0.5 * Gamma * eta) * ph + Gamma * rho * e;
    const double dp_drho =
        ((1.0 - 0.5 * Gamma * eta) * hugoniot_slope(eta) - 0.5 * Gamma * ph) * inv_rho0 + Gamma * e;
    const double c2_isentropic = dp_drho + p * Gamma / rho;
    const double floor = 0.01 * a0 * inv_rho0;
    c2 = c2_isentropic > floor ? c2_isentropic : floor;
  }

  double sound_speed_squared(double rho, double e) const
  {
    double p, c2;
    state(rho, e, p, c2);
    return c2;
  }
};

// what the contact laws read of a surface point's material (a particle's,
// or interpolated along a rim segment): density, sound speed, volume, the
// elastic modulus E and particle spacing d of its type, and the type
struct SurfaceMaterial {
  double density, sound_speed, volume, modulus, spacing;
  int type;
};

}    // namespace SPHGRAN

#endif
