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
ComputeStyle(sphgran/psi6,ComputeSPHGranPsi6);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_PSI6_H
#define LMP_COMPUTE_SPHGRAN_PSI6_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

// Bond-orientational order psi_6 of the disk centres (sphgran_order.h).
class ComputeSPHGranPsi6 : public Compute {
 public:
  ComputeSPHGranPsi6(class LAMMPS *, int, char **);
  ~ComputeSPHGranPsi6() override;

  void init() override;
  void compute_vector() override;

 private:
  std::string fix_id;
  class FixSPHGranContact *contact;
  class PairSPHGranElastic *pair;
  double cutoff_factor;
};

}    // namespace LAMMPS_NS

#endif
#endif
