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
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(sphgran,AtomVecSPHGran);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_SPHGRAN_H
#define LMP_ATOM_VEC_SPHGRAN_H

#include "atom_vec.h"

namespace LAMMPS_NS {

// Per-atom state of an SPH particle in an elastic disk. LAMMPS registers a
// fixed set of per-atom names; this style reuses them as follows:
//   molecule          disk identity
//   rmass             particle mass
//   rho, drho         density and its rate (Eq. 7)
//   esph, desph       specific internal energy and its rate (Eq. 15)
//   vest              velocity estimate at the force evaluation (x, y, z)
//   smd_stress[3]     deviatoric stress s_xx, s_yy, s_xy (Eq. 4-5)
//   smd_data_9[3]     its Jaumann rate ds_xx, ds_yy, ds_xy (Eq. 5)
class AtomVecSPHGran : public AtomVec {
 public:
  enum { XX = 0, YY = 1, XY = 2 };

  AtomVecSPHGran(class LAMMPS *);

  void init() override;
  void grow_pointers() override;
  void force_clear(int, size_t) override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  int property_atom(const std::string &) override;
  void pack_property_atom(int, double *, int, int) override;

 private:
  double *rho, *drho, *esph, *desph;
  double **vest, **v, **deviatoric_stress, **deviatoric_stress_rate;
};

}    // namespace LAMMPS_NS

#endif
#endif
