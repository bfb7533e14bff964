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

#include "compute_sphgran_stress_atom.h"

#include "atom.h"
#include "atom_vec_sphgran.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_sphgran_elastic.h"
#include "sphgran_elastic.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
enum { SIGMA_XX = 0, SIGMA_YY, SIGMA_XY, PRESSURE, NCOLUMNS };
}

/* ----------------------------------------------------------------------
   compute ID group sphgran/stress/atom
------------------------------------------------------------------------- */

ComputeSPHGranStressAtom::ComputeSPHGranStressAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), stress(nullptr), pair(nullptr)
{
  if (narg != 3)
    error->all(FLERR,
               "Illegal compute sphgran/stress/atom command: it takes no arguments "
               "('compute ID group sphgran/stress/atom')");
  if (!dynamic_cast<AtomVecSPHGran *>(atom->avec))
    error->all(FLERR, "Compute sphgran/stress/atom requires atom_style sphgran");
  peratom_flag = 1;
  size_peratom_cols = NCOLUMNS;
}

ComputeSPHGranStressAtom::~ComputeSPHGranStressAtom()
{
  memory->destroy(stress);
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranStressAtom::init()
{
  pair = dynamic_cast<PairSPHGranElastic *>(force->pair_match("^sphgran/elastic", 0));
  if (!pair)
    error->all(FLERR,
               "Compute sphgran/stress/atom requires pair_style sphgran/elastic: the "
               "equation of state of each type is the pair style's");
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranStressAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(stress);
    memory->create(stress, nmax, NCOLUMNS, "sphgran/stress/atom:stress");
    array_atom = stress;
  }
  double **s = static_cast<AtomVecSPHGran *>(atom->avec)->stress_array();    // checked at creation
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    double *out = stress[i];
    if (!(mask[i] & groupbit)) {
      out[SIGMA_XX] = out[SIGMA_YY] = out[SIGMA_XY] = out[PRESSURE] = 0.0;
      continue;
    }
    const double p = pair->pressure(i);
    const SPHGRAN::Tensor2 sigma = SPHGRAN::total_stress(
        p, s[i][AtomVecSPHGran::XX], s[i][AtomVecSPHGran::YY], s[i][AtomVecSPHGran::XY]);
    out[SIGMA_XX] = sigma(0, 0);
    out[SIGMA_YY] = sigma(1, 1);
    out[SIGMA_XY] = sigma(0, 1);
    out[PRESSURE] = p;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSPHGranStressAtom::memory_usage()
{
  return (double) nmax * NCOLUMNS * sizeof(double);
}
