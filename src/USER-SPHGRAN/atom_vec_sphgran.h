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

// Per-atom state of an SPH particle in an elastic disk: LAMMPS' own names
// where they mean the same (the SPH package's) and the package's own,
// with their true shapes, where not:
//   molecule          disk identity
//   rmass             particle mass
//   rho, drho         density and its rate (Eq. 7)
//   esph, desph       specific internal energy and its rate (Eq. 15)
//   vest              velocity estimate at the force evaluation (x, y, z)
//   d2_sphgran_stress[3]       deviatoric stress s_xx, s_yy, s_xy (Eq. 4-5)
//   d2_sphgran_stress_rate[3]  its Jaumann rate ds_xx, ds_yy, ds_xy (Eq. 5)
// The last two are custom per-atom arrays (Atom::add_custom, so that
// extract_atom, compute property/atom and dump custom know their names and
// sizes); this style grows, copies, migrates and restarts them itself,
// through AtomVec's per-atom "bonus" hooks (owned atoms only: the pair
// style communicates what ghosts need).
class AtomVecSPHGran : public AtomVec {
 public:
  enum { XX = 0, YY = 1, XY = 2 };
  static constexpr const char *STRESS = "sphgran_stress";
  static constexpr const char *STRESS_RATE = "sphgran_stress_rate";

  AtomVecSPHGran(class LAMMPS *);

  void init() override;
  void grow_pointers() override;
  void force_clear(int, size_t) override;
  void copy_bonus(int, int, int) override;
  int pack_exchange_bonus(int, double *) override;
  int unpack_exchange_bonus(int, double *) override;
  int size_restart_bonus() override;
  int pack_restart_bonus(int, double *) override;
  int unpack_restart_bonus(int, double *) override;
  double memory_usage_bonus() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  int property_atom(const std::string &) override;
  // the deviatoric stress and its rate of the owned atoms (xx, yy, xy);
  // valid until the arrays grow
  double **stress_array() const;
  double **stress_rate_array() const;
  void pack_property_atom(int, double *, int, int) override;

 private:
  double *rho, *drho, *esph, *desph;
  double **vest, **v, **deviatoric_stress, **deviatoric_stress_rate;
  int stress_index, stress_rate_index;    // in atom->darray

  int tensor_array(const char *);
  int pack_tensors(int, double *);
  int unpack_tensors(int, const double *);
};

}    // namespace LAMMPS_NS

#endif
#endif
