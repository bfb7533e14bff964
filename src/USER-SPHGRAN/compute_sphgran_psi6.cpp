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

#include "compute_sphgran_psi6.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_sphgran_contact.h"
#include "force.h"
#include "math_const.h"
#include "modify.h"
#include "pair_sphgran_elastic.h"
#include "sphgran_material.h"
#include "sphgran_order.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

namespace {
enum { GLOBAL = 0, LOCAL_MEAN, COUNTED, NVALUES };
}

/* ----------------------------------------------------------------------
   compute ID all sphgran/psi6 contact-fix-ID [cutoff f]
------------------------------------------------------------------------- */

ComputeSPHGranPsi6::ComputeSPHGranPsi6(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), contact(nullptr), pair(nullptr), cutoff_factor(1.4)
{
  if (narg != 4 && narg != 6)
    error->all(FLERR,
               "Illegal compute sphgran/psi6 command: use 'compute ID all sphgran/psi6 "
               "<ID of fix sphgran/contact> [cutoff <factor>]'");
  fix_id = arg[3];
  if (narg == 6) {
    if (strcmp(arg[4], "cutoff") != 0)
      error->all(FLERR, "Unknown compute sphgran/psi6 keyword: {} (expected cutoff)", arg[4]);
    cutoff_factor = utils::numeric(FLERR, arg[5], false, lmp);
    if (cutoff_factor <= 0.0)
      error->all(FLERR, "Compute sphgran/psi6: cutoff must be > 0 (a multiple of r_a + r_b)");
  }
  if (domain->xperiodic || domain->yperiodic)
    error->all(FLERR,
               "Compute sphgran/psi6 needs boundary f or s in x and y (a container of "
               "walls): it does not take periodic images of disks");
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

ComputeSPHGranPsi6::~ComputeSPHGranPsi6()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranPsi6::init()
{
  contact = dynamic_cast<FixSPHGranContact *>(modify->get_fix_by_id(fix_id));
  if (!contact)
    error->all(FLERR, "Compute sphgran/psi6: {} is not the ID of a fix sphgran/contact", fix_id);
  pair = dynamic_cast<PairSPHGranElastic *>(force->pair_match("^sphgran/elastic", 0));
  if (!pair) error->all(FLERR, "Compute sphgran/psi6 requires pair_style sphgran/elastic");
}

/* ----------------------------------------------------------------------
   1: |<psi_6>| over the disks, 2: <|psi_6|>, 3: disks with a neighbour.
   Disk radii from the nominal areas, sqrt(sum m/rho0 / pi); every rank
   evaluates the same sum on the same centres.
------------------------------------------------------------------------- */

void ComputeSPHGranPsi6::compute_vector()
{
  invoked_vector = update->ntimestep;
  const auto &centres = contact->disk_centres();
  const int slots = (int) centres.size() / 3;
  std::vector<double> local(slots, 0.0), area(slots, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->molecule[i]] += atom->rmass[i] / pair->material(atom->type[i]).rho0;
  MPI_Allreduce(local.data(), area.data(), slots, MPI_DOUBLE, MPI_SUM, world);

  std::vector<double> x, y, radius;
  for (int d = 0; d < slots; d++) {
    if (centres[3 * d + 2] == 0.0) continue;    // molecule ID not in use
    x.push_back(centres[3 * d]);
    y.push_back(centres[3 * d + 1]);
    radius.push_back(std::sqrt(area[d] / MathConst::MY_PI));
  }
  const auto order = SPHGRAN::bond_order_psi6(x, y, radius, cutoff_factor);
  vector[GLOBAL] = order.global;
  vector[LOCAL_MEAN] = order.local_mean;
  vector[COUNTED] = order.counted;
}
