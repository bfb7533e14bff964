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
ComputeStyle(sphgran/pressure,ComputeSPHGranPressure);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_PRESSURE_H
#define LMP_COMPUTE_SPHGRAN_PRESSURE_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

// Stress tensor and pressure of a packing two ways: from the wall forces
// (Eq. 44) and from the contact network between disks.
class ComputeSPHGranPressure : public Compute {
 public:
  ComputeSPHGranPressure(class LAMMPS *, int, char **);
  ~ComputeSPHGranPressure() override;

  void init() override;
  void compute_vector() override;

 private:
  std::string contact_id, wall_id;
  class FixSPHGranContact *contact;
  class FixSPHGranWall *wall;
};

}    // namespace LAMMPS_NS

#endif
#endif
