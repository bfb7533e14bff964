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
ComputeStyle(sphgran/contact/local,ComputeSPHGranContactLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_CONTACT_LOCAL_H
#define LMP_COMPUTE_SPHGRAN_CONTACT_LOCAL_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

// One row per pair of touching disks: the SPH particle-pair forces of
// fix sphgran/contact summed over the contact, its point and branch vector.
class ComputeSPHGranContactLocal : public Compute {
 public:
  ComputeSPHGranContactLocal(class LAMMPS *, int, char **);
  ~ComputeSPHGranContactLocal() override;

  void init() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  std::string fix_id;
  class FixSPHGranContact *contact;
  int nmax_rows;
  double **rows;
};

}    // namespace LAMMPS_NS

#endif
#endif
