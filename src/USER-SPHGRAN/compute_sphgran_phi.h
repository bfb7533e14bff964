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
ComputeStyle(sphgran/phi,ComputeSPHGranPhi);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_PHI_H
#define LMP_COMPUTE_SPHGRAN_PHI_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

// Packing fraction of the disks in the container spanned by the walls: from
// the nominal disk areas and from the deformed SPH volumes.
class ComputeSPHGranPhi : public Compute {
 public:
  ComputeSPHGranPhi(class LAMMPS *, int, char **);
  ~ComputeSPHGranPhi() override;

  void init() override;
  void compute_vector() override;

 private:
  std::string wall_id;
  class FixSPHGranWall *wall;
  class PairSPHGranElastic *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
