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
   Mean coordination number with rattlers removed (isostatic counting:
   a rattler has fewer than d+1 = 3 contacts in 2D, removed iteratively).
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_COORDINATION_H
#define LMP_SPHGRAN_COORDINATION_H

#include <utility>
#include <vector>

namespace SPHGRAN {

struct Coordination {
  double mean = 0.0, mean_without_rattlers = 0.0, rattler_fraction = 0.0, contacts = 0.0;
  double wall_contacts = 0.0;
};

// contacts: pairs of disk indices in [0, ndisks), each contact once;
// wall_contacts: per disk, the walls it touches (empty: no walls). A wall
// is a fixed body: its contacts hold a disk (they count toward the
// min_contacts of the rattler test) and are never removed. Z counts every
// contact, disk-disk or disk-wall, as one constraint: Z = 2 x contacts /
// disks, which is 2d = 4 for an isostatic frictionless packing in 2D with
// or without walls.
inline Coordination coordination(int ndisks, const std::vector<std::pair<int, int>> &contacts,
                                 const std::vector<int> &wall_contacts, int min_contacts)
{
  Coordination c;
  if (ndisks == 0) return c;
  std::vector<int> degree(ndisks, 0);
  if (!wall_contacts.empty()) degree = wall_contacts;
  int walls = 0;
  for (int d = 0; d < ndisks; d++) walls += degree[d];
  for (const auto &p : contacts) {
    degree[p.first]++;
    degree[p.second]++;
  }
  c.contacts = (double) contacts.size();
  c.wall_contacts = walls;
  c.mean = 2.0 * (contacts.size() + walls) / ndisks;

  std::vector<char> rattler(ndisks, 0);
  bool changed = true;
  while (changed) {
    changed = false;
    for (int d = 0; d < ndisks; d++)
      if (!rattler[d] && degree[d] < min_contacts) {
        rattler[d] = 1;
        changed = true;
        for (const auto &p : contacts) {
          if (p.first == d && !rattler[p.second]) degree[p.second]--;
          if (p.second == d && !rattler[p.first]) degree[p.first]--;
        }
      }
  }
  int remaining = 0, remaining_contacts = 0;
  for (int d = 0; d < ndisks; d++)
    if (!rattler[d]) {
      remaining++;
      if (!wall_contacts.empty()) remaining_contacts += wall_contacts[d];
    }
  for (const auto &p : contacts) remaining_contacts += !rattler[p.first] && !rattler[p.second];
  c.rattler_fraction = 1.0 - (double) remaining / ndisks;
  c.mean_without_rattlers = remaining ? 2.0 * remaining_contacts / remaining : 0.0;
  return c;
}

}    // namespace SPHGRAN

#endif
