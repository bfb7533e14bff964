/* ----------------------------------------------------------------------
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

#include "compute_sphgran_coord.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_sphgran_contact.h"
#include "fix_sphgran_wall.h"
#include "input.h"
#include "modify.h"
#include "sphgran_coordination.h"
#include "sphgran_gather.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID group sphgran/coord contact-fix-ID [rattler N]
   compute ID group sphgran/coord pairs c_ID [rattler N]
------------------------------------------------------------------------- */

ComputeSPHGranCoord::ComputeSPHGranCoord(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), contact(nullptr), pairs(nullptr), wall(nullptr), pairs_mode(0),
    min_contacts(3), wall_variable(-1)
{
  const char *usage = "use 'compute ID all sphgran/coord <ID of fix sphgran/contact> [rattler N] "
                      "[walls <ID of fix sphgran/wall>]' or 'compute ID all sphgran/coord pairs "
                      "c_<ID of compute property/local patom1 patom2 cutoff radius> [rattler N] "
                      "[walls v_<atom-style variable>]'";
  int iarg = 4;
  if (narg >= 5 && strcmp(arg[3], "pairs") == 0) {
    if (strncmp(arg[4], "c_", 2) != 0)
      error->all(FLERR, "Compute sphgran/coord pairs needs c_<compute ID>, not {}", arg[4]);
    source_id = arg[4] + 2;
    pairs_mode = 1;
    iarg = 5;
  } else if (narg >= 4) {
    source_id = arg[3];
  } else {
    error->all(FLERR, "Illegal compute sphgran/coord command: {}", usage);
  }
  while (iarg < narg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Compute sphgran/coord keyword {} needs a value: {}", arg[iarg], usage);
    if (strcmp(arg[iarg], "rattler") == 0) {
      min_contacts = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (min_contacts < 1) error->all(FLERR, "Compute sphgran/coord: rattler N must be >= 1");
    } else if (strcmp(arg[iarg], "walls") == 0) {
      wall_id = arg[iarg + 1];
      if (pairs_mode && strncmp(arg[iarg + 1], "v_", 2) != 0)
        error->all(FLERR,
                   "Compute sphgran/coord pairs: walls needs v_<name>, an atom-style "
                   "variable with the number of wall contacts of each atom");
      if (!pairs_mode && strncmp(arg[iarg + 1], "v_", 2) == 0)
        error->all(FLERR,
                   "Compute sphgran/coord: walls needs the ID of a fix sphgran/wall for "
                   "SPH disks (v_name is for pairs)");
    } else {
      error->all(FLERR, "Unknown compute sphgran/coord keyword: {} (expected rattler or walls)",
                 arg[iarg]);
    }
    iarg += 2;
  }
  vector_flag = 1;
  size_vector = 5;
  extvector = 0;
  vector = new double[5];
}

ComputeSPHGranCoord::~ComputeSPHGranCoord()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranCoord::init()
{
  if (pairs_mode) {
    pairs = modify->get_compute_by_id(source_id);
    if (!pairs || !pairs->local_flag || pairs->size_local_cols < 2)
      error->all(FLERR,
                 "Compute sphgran/coord: {} is not a local compute with two columns of "
                 "atom IDs (compute property/local patom1 patom2 cutoff radius)",
                 source_id);
  } else {
    contact = dynamic_cast<FixSPHGranContact *>(modify->get_fix_by_id(source_id));
    if (!contact)
      error->all(FLERR, "Compute sphgran/coord: {} is not the ID of a fix sphgran/contact",
                 source_id);
  }
  if (wall_id.empty()) return;
  if (pairs_mode) {
    wall_variable = input->variable->find(wall_id.c_str() + 2);
    if (wall_variable < 0 || !input->variable->atomstyle(wall_variable))
      error->all(FLERR, "Compute sphgran/coord: {} is not an atom-style variable", wall_id);
  } else {
    wall = dynamic_cast<FixSPHGranWall *>(modify->get_fix_by_id(wall_id));
    if (!wall)
      error->all(FLERR, "Compute sphgran/coord: {} is not the ID of a fix sphgran/wall", wall_id);
  }
}

/* ----------------------------------------------------------------------
   wall contacts per disk ID (index up to max_id), on rank 0
------------------------------------------------------------------------- */

std::vector<int> ComputeSPHGranCoord::gather_wall_contacts(tagint max_id)
{
  std::vector<int> count;
  if (wall) {
    const auto touching = wall->touching_disks();
    if (comm->me == 0) {
      count.assign(max_id + 1, 0);
      for (const auto &t : touching)
        if (t.first <= max_id) count[t.first]++;
    }
    return count;
  }
  // DEM: an atom-style variable counts each atom's wall contacts
  std::vector<double> value(std::max(atom->nlocal, 1), 0.0);
  input->variable->compute_atom(wall_variable, igroup, value.data(), 1, 0);
  std::vector<int> local(max_id + 1, 0);
  count.assign(max_id + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && atom->tag[i] <= max_id)
      local[atom->tag[i]] = (int) std::lround(value[i]);
  MPI_Reduce(local.data(), count.data(), (int) max_id + 1, MPI_INT, MPI_SUM, 0, world);
  return count;
}

/* ----------------------------------------------------------------------
   the touching pairs of the local compute, each once, on rank 0
------------------------------------------------------------------------- */

void ComputeSPHGranCoord::gather_pair_rows(std::vector<std::pair<tagint, tagint>> &touching)
{
  if (pairs->invoked_local != update->ntimestep) pairs->compute_local();
  std::vector<double> mine;
  mine.reserve(2 * pairs->size_local_rows);
  for (int r = 0; r < pairs->size_local_rows; r++) {
    const double a = pairs->array_local[r][0], b = pairs->array_local[r][1];
    mine.push_back(std::min(a, b));
    mine.push_back(std::max(a, b));
  }
  const auto all = SPHGRAN::gather_on_root(mine, MPI_DOUBLE, world);
  if (comm->me != 0) return;
  for (size_t r = 0; r + 1 < all.size(); r += 2)
    touching.emplace_back((tagint) all[r], (tagint) all[r + 1]);
  // with newton off a pair across ranks is listed by both
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
}

/* ----------------------------------------------------------------------
   1: Z = 2 x contacts (disk-disk and disk-wall) / disks, 2: the same
   without rattlers, 3: rattler fraction, 4: disk-disk contacts, 5:
   disk-wall contacts. Disks are the molecule IDs in use
   (SPH) or the atoms of the group (pairs).
------------------------------------------------------------------------- */

void ComputeSPHGranCoord::compute_vector()
{
  invoked_vector = update->ntimestep;
  std::vector<std::pair<tagint, tagint>> touching;
  if (pairs_mode) {
    gather_pair_rows(touching);
  } else {
    for (const auto &c : contact->disk_contacts()) touching.emplace_back(c.a, c.b);
  }

  const tagint *disk_of = pairs_mode ? atom->tag : atom->molecule;
  tagint local_max = 0, max_id = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) local_max = std::max(local_max, disk_of[i]);
  MPI_Allreduce(&local_max, &max_id, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  std::vector<int> present_local(max_id + 1, 0), present(max_id + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) present_local[disk_of[i]] = 1;
  MPI_Allreduce(present_local.data(), present.data(), (int) max_id + 1, MPI_INT, MPI_MAX, world);

  std::vector<int> walls_of;
  if (!wall_id.empty()) walls_of = gather_wall_contacts(max_id);

  if (comm->me == 0) {
    std::vector<int> index(max_id + 1, -1), wall_contacts;
    int ndisks = 0;
    for (tagint d = 1; d <= max_id; d++)
      if (present[d]) {
        index[d] = ndisks++;
        if (!walls_of.empty()) wall_contacts.push_back(walls_of[d]);
      }
    std::vector<std::pair<int, int>> within;
    within.reserve(touching.size());
    for (const auto &c : touching)
      if (c.first <= max_id && c.second <= max_id && index[c.first] >= 0 && index[c.second] >= 0)
        within.emplace_back(index[c.first], index[c.second]);
    const auto z = SPHGRAN::coordination(ndisks, within, wall_contacts, min_contacts);
    vector[0] = z.mean;
    vector[1] = z.mean_without_rattlers;
    vector[2] = z.rattler_fraction;
    vector[3] = z.contacts;
    vector[4] = z.wall_contacts;
  }
  MPI_Bcast(vector, 5, MPI_DOUBLE, 0, world);
}
