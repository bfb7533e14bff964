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

#ifdef FIX_CLASS
// clang-format off
FixStyle(sphgran/cyclic,FixSPHGranCyclic);
// clang-format on
#else

#ifndef LMP_FIX_SPHGRAN_CYCLIC_H
#define LMP_FIX_SPHGRAN_CYCLIC_H

#include "fix.h"

namespace SPHGRAN {
struct CyclicProtocol;
}

namespace LAMMPS_NS {

// The compress / hold / expand / hold waveform as global values that walls
// (fix sphgran/wall) or moving regions of a DEM deck read as f_ID[n].
class FixSPHGranCyclic : public Fix {
 public:
  FixSPHGranCyclic(class LAMMPS *, int, char **);
  ~FixSPHGranCyclic() override;

  int setmask() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void init() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  SPHGRAN::CyclicProtocol *protocol;
  double start_time;    // simulation time at which the first cycle starts
  // from a restart file: the protocol's time at a step (LAMMPS' own clock
  // restarts from the last run's start when a file was written mid-run)
  int restored;
  double restored_elapsed, restored_step;

  double elapsed() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
