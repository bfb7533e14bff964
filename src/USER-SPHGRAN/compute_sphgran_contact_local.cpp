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

#include "compute_sphgran_contact_local.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sphgran_contact.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

namespace {
enum { DISK_I = 0, DISK_J, FORCE_X, FORCE_Y, POINT_X, POINT_Y, BRANCH_X, BRANCH_Y, NCOLUMNS };
}    // namespace

/* ----------------------------------------------------------------------
   compute ID group sphgran/contact/local fix-ID
------------------------------------------------------------------------- */

ComputeSPHGranContactLocal::ComputeSPHGranContactLocal(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), contact(nullptr), nmax_rows(0), rows(nullptr)
{
  if (narg != 4)
    error->all(FLERR,
               "Illegal compute sphgran/contact/local command: use 'compute ID all "
               "sphgran/contact/local <ID of fix sphgran/contact>'");
  fix_id = arg[3];
  local_flag = 1;
  size_local_cols = NCOLUMNS;
}

ComputeSPHGranContactLocal::~ComputeSPHGranContactLocal()
{
  memory->destroy(rows);
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranContactLocal::init()
{
  contact = dynamic_cast<FixSPHGranContact *>(modify->get_fix_by_id(fix_id));
  if (!contact)
    error->all(FLERR, "Compute sphgran/contact/local: {} is not the ID of a fix sphgran/contact",
               fix_id);
}

/* ----------------------------------------------------------------------
   all particle contacts go to rank 0, which sums them per disk pair; the
   force in a row is that on the disk of larger ID from the smaller one
------------------------------------------------------------------------- */

void ComputeSPHGranContactLocal::compute_local()
{
  invoked_local = update->ntimestep;
  const auto &contacts = contact->disk_contacts();

  const auto &centres = contact->disk_centres();

  size_local_rows = 0;
  if ((int) contacts.size() > nmax_rows) {
    nmax_rows = (int) contacts.size();
    memory->destroy(rows);
    memory->create(rows, nmax_rows, NCOLUMNS, "sphgran/contact/local:rows");
  }
  for (const auto &c : contacts) {
    double *row = rows[size_local_rows++];
    row[DISK_I] = c.a;
    row[DISK_J] = c.b;
    row[FORCE_X] = c.fx;
    row[FORCE_Y] = c.fy;
    row[POINT_X] = c.x;
    row[POINT_Y] = c.y;
    double branch[3] = {centres[3 * c.b] - centres[3 * c.a],
                        centres[3 * c.b + 1] - centres[3 * c.a + 1], 0.0};
    domain->minimum_image(branch[0], branch[1], branch[2]);
    row[BRANCH_X] = branch[0];
    row[BRANCH_Y] = branch[1];
  }
  array_local = rows;
}

double ComputeSPHGranContactLocal::memory_usage()
{
  return (double) nmax_rows * NCOLUMNS * sizeof(double);
}
