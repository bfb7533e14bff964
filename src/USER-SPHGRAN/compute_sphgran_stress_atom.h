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

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sphgran/stress/atom,ComputeSPHGranStressAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_STRESS_ATOM_H
#define LMP_COMPUTE_SPHGRAN_STRESS_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// Per particle: the total Cauchy stress sigma = -p I + s (Eq. 4) and the
// pressure p of the equation of state (Eq. 27), from the particle's density,
// energy and deviatoric stress.
class ComputeSPHGranStressAtom : public Compute {
 public:
  ComputeSPHGranStressAtom(class LAMMPS *, int, char **);
  ~ComputeSPHGranStressAtom() override;

  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double **stress;
  class PairSPHGranElastic *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
