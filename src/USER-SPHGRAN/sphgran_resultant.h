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
   The round-disk resultant (fix sphgran/contact resultant centres, a
   reading beyond the paper): each contact's loads on a disk along one
   line through the disk's centre of mass.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_RESULTANT_H
#define LMP_SPHGRAN_RESULTANT_H

#include "sphgran_contact.h"

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace SPHGRAN {

// The machinery of resultant centres: the physics, PatchMoments and
// centred_load, is in sphgran_contact.h.

// One step's loads of every contact of this rank (disk `on` from `partner`:
// another disk's ID, or a wall's index as -1 - k), each contact's direction,
// and its moments summed over all ranks, whose segments share a contact's
// loads: a contact's loads may be made on several ranks. Collective (apply).
class CentredResultants {
 public:
  void clear()
  {
    loads.clear();
    contacts.clear();
  }
  // a contact's loads on `on` from `partner`, along `direction`: its index for add
  int begin(std::int64_t on, std::int64_t partner, const Vec2 &direction)
  {
    contacts.push_back({on, partner, direction, PatchMoments()});
    return (int) contacts.size() - 1;
  }
  // a load of contact `contact`: force on atom at offset from on's centre of mass
  void add(int contact, int atom, const Vec2 &offset, const Vec2 &force)
  {
    loads.push_back({atom, contact, offset, force});
    contacts[contact].moments.add(force, offset, contacts[contact].direction);
  }
  // the loads, centred with the moments of all ranks, through add_force(atom, fx, fy)
  template <class AddForce> void apply(MPI_Comm world, AddForce &&add_force)
  {
    const std::vector<Contact> &summed = sum_over_ranks(world);
    totals.resize(contacts.size());
    for (size_t c = 0; c < contacts.size(); c++)
      totals[c] = std::lower_bound(summed.begin(), summed.end(), contacts[c], by_key)->moments;
    for (const Load &l : loads) {
      const Vec2 load =
          centred_load(l.force, l.offset, contacts[l.contact].direction, totals[l.contact]);
      add_force(l.atom, load.x, load.y);
    }
  }

 private:
  struct Load {
    int atom, contact;
    Vec2 offset, force;
  };
  struct Contact {
    std::int64_t on, partner;
    Vec2 direction;
    PatchMoments moments;
  };
  static bool by_key(const Contact &a, const Contact &b)
  {
    return a.on != b.on ? a.on < b.on : a.partner < b.partner;
  }
  std::vector<Load> loads;
  std::vector<Contact> contacts;
  std::vector<Contact> merged;
  std::vector<PatchMoments> totals;
  std::vector<double> mine, all;
  std::vector<int> counts, offsets;    // per rank, for the all-gather

  // every rank's (on, partner, moments), summed per contact, sorted by key
  std::vector<Contact> &sum_over_ranks(MPI_Comm world)
  {
    constexpr int WIDTH = 5;
    mine.clear();
    for (const Contact &c : contacts)
      mine.insert(
          mine.end(),
          {(double) c.on, (double) c.partner, c.moments.along, c.moments.first, c.moments.second});
    int nprocs;
    MPI_Comm_size(world, &nprocs);
    const int nmine = (int) mine.size();
    counts.resize(nprocs);
    offsets.resize(nprocs);
    MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
    int total = 0;
    for (int p = 0; p < nprocs; p++) {
      offsets[p] = total;
      total += counts[p];
    }
    all.resize(std::max(total, 1));
    MPI_Allgatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                   MPI_DOUBLE, world);
    merged.clear();
    for (int r = 0; r < total; r += WIDTH) {
      PatchMoments m;
      m.along = all[r + 2];
      m.first = all[r + 3];
      m.second = all[r + 4];
      merged.push_back({(std::int64_t) all[r], (std::int64_t) all[r + 1], {0.0, 0.0}, m});
    }
    // the same order on every rank (rank order within a key), so the sums agree
    std::stable_sort(merged.begin(), merged.end(), by_key);
    size_t out = 0;
    for (size_t k = 0; k < merged.size(); k++) {
      if (out > 0 && !by_key(merged[out - 1], merged[k])) {
        PatchMoments &m = merged[out - 1].moments;
        m.along += merged[k].moments.along;
        m.first += merged[k].moments.first;
        m.second += merged[k].moments.second;
      } else {
        merged[out++] = merged[k];
      }
    }
    merged.resize(out);
    return merged;
  }
};

}    // namespace SPHGRAN

#endif
