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
ComputeStyle(sphgran/coord,ComputeSPHGranCoord);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_COORD_H
#define LMP_COMPUTE_SPHGRAN_COORD_H

#include "compute.h"

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

// Mean coordination number of the disks, with and without rattlers: the
// SPH disks (molecules) of fix sphgran/contact, or the atoms of a DEM run
// with the touching pairs of a local compute (compute property/local).
class ComputeSPHGranCoord : public Compute {
 public:
  ComputeSPHGranCoord(class LAMMPS *, int, char **);
  ~ComputeSPHGranCoord() override;

  void init() override;
  void compute_vector() override;

 private:
  std::string source_id, wall_id;
  class FixSPHGranContact *contact;    // SPH disks, or
  class Compute *pairs;                // rows of two atom IDs, one row per touching pair
  class FixSPHGranWall *wall;          // walls of SPH disks, or
  int pairs_mode, min_contacts;
  int wall_variable;    // an atom-style variable: wall contacts of a DEM atom

  void gather_pair_rows(std::vector<std::pair<tagint, tagint>> &touching);
  std::vector<int> gather_wall_contacts(tagint max_id);
};

}    // namespace LAMMPS_NS

#endif
#endif
