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
   Output-time gathers: every rank's records, concatenated on rank 0.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_GATHER_H
#define LMP_SPHGRAN_GATHER_H

#include <mpi.h>

#include <algorithm>
#include <vector>

namespace SPHGRAN {

// The values of all ranks in rank order on rank 0 (empty elsewhere);
// collective. For records of several values, each rank sends whole records.
template <typename T>
std::vector<T> gather_on_root(const std::vector<T> &mine, MPI_Datatype type, MPI_Comm world)
{
  int me, nprocs;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  const int nmine = (int) mine.size();
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Gather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  if (me == 0)
    for (int p = 0; p < nprocs; p++) {
      offsets[p] = total;
      total += counts[p];
    }
  std::vector<T> all(std::max(total, 1));    // a valid buffer even when empty
  MPI_Gatherv(mine.data(), nmine, type, all.data(), counts.data(), offsets.data(), type, 0, world);
  all.resize(total);
  return all;
}

}    // namespace SPHGRAN

#endif
