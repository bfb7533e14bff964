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

#include "compute_sphgran_phi.h"

#include "atom.h"
#include "error.h"
#include "fix_sphgran_wall.h"
#include "force.h"
#include "modify.h"
#include "pair_sphgran_elastic.h"
#include "sphgran_material.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
enum { PHI_NOMINAL = 0, PHI_SPH, AREA, NVALUES };
}

/* ----------------------------------------------------------------------
   compute ID group sphgran/phi wall-fix-ID
------------------------------------------------------------------------- */

ComputeSPHGranPhi::ComputeSPHGranPhi(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), wall(nullptr), pair(nullptr)
{
  if (narg != 4)
    error->all(FLERR,
               "Illegal compute sphgran/phi command: use 'compute ID group sphgran/phi "
               "<ID of fix sphgran/wall>'");
  wall_id = arg[3];
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

ComputeSPHGranPhi::~ComputeSPHGranPhi()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranPhi::init()
{
  wall = dynamic_cast<FixSPHGranWall *>(modify->get_fix_by_id(wall_id));
  if (!wall)
    error->all(FLERR, "Compute sphgran/phi: {} is not the ID of a fix sphgran/wall", wall_id);
  pair = dynamic_cast<PairSPHGranElastic *>(force->pair_match("^sphgran/elastic", 0));
  if (!pair)
    error->all(FLERR,
               "Compute sphgran/phi requires pair_style sphgran/elastic (for the "
               "reference densities of the disk materials)");
}

/* ----------------------------------------------------------------------
   1: sum of m/rho0 over the group per container area (the nominal disk
   areas: a template disk's particles share pi R^2 at rho0), 2: sum of
   m/rho (the deformed SPH volumes), 3: container area
------------------------------------------------------------------------- */

void ComputeSPHGranPhi::compute_vector()
{
  invoked_vector = update->ntimestep;
  const double *rmass = atom->rmass, *rho = atom->rho;
  const int *type = atom->type, *mask = atom->mask;
  double local[2] = {0.0, 0.0}, areas[2];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double rho0 = pair->material(type[i]).rho0;
    local[0] += rmass[i] / rho0;
    local[1] += rmass[i] / (rho[i] > 0.0 ? rho[i] : rho0);    // 0 before the first step means rho0
  }
  MPI_Allreduce(local, areas, 2, MPI_DOUBLE, MPI_SUM, world);
  const double container = wall->container_area();
  vector[PHI_NOMINAL] = areas[0] / container;
  vector[PHI_SPH] = areas[1] / container;
  vector[AREA] = container;
}
