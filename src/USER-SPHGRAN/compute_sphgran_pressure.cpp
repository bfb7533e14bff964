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
   Equation numbers refer to Tayeb, Mao & Zhang, IMECE2016-67553.
------------------------------------------------------------------------- */

#include "compute_sphgran_pressure.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sphgran_contact.h"
#include "fix_sphgran_wall.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
enum {
  WALL_XX = 0,
  WALL_YY,
  WALL_XY,
  WALL_P,
  NET_XX,
  NET_YY,
  NET_XY,
  NET_P,
  KIN_XX,
  KIN_YY,
  KIN_XY,
  TOTAL_P,
  NVALUES
};
}

/* ----------------------------------------------------------------------
   compute ID all sphgran/pressure contact-fix-ID wall-fix-ID
------------------------------------------------------------------------- */

ComputeSPHGranPressure::ComputeSPHGranPressure(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), contact(nullptr), wall(nullptr)
{
  if (narg != 5)
    error->all(FLERR,
               "Illegal compute sphgran/pressure command: use 'compute ID all "
               "sphgran/pressure <ID of fix sphgran/contact> <ID of fix sphgran/wall>'");
  contact_id = arg[3];
  wall_id = arg[4];
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

ComputeSPHGranPressure::~ComputeSPHGranPressure()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranPressure::init()
{
  contact = dynamic_cast<FixSPHGranContact *>(modify->get_fix_by_id(contact_id));
  if (!contact)
    error->all(FLERR, "Compute sphgran/pressure: {} is not the ID of a fix sphgran/contact",
               contact_id);
  wall = dynamic_cast<FixSPHGranWall *>(modify->get_fix_by_id(wall_id));
  if (!wall)
    error->all(FLERR, "Compute sphgran/pressure: {} is not the ID of a fix sphgran/wall", wall_id);
}

/* ----------------------------------------------------------------------
   1-3: sigma_xx, sigma_yy, sigma_xy from the walls (Eq. 44), 4: their
   pressure; 5-8 the same from the contact network (Love-Weber):
   sigma_ab = (1/A) sum over disks d, sum over their contacts c of
   f_a (x_c - x_d)_b, symmetrised, with f the force on d. A disk-disk
   contact adds -f l (f on disk b, l = x_b - x_a) whatever its point; a
   disk-wall contact adds f (x_c - x_d), the wall's Eq. 44 term less the
   push times the disk centre. Stresses are tension positive; the
   pressures are minus half the trace (2D), compression positive. In static
   equilibrium the two agree exactly. 9-11: the kinetic stress
   -(1/A) sum_i m_i v_i v_i of the group's particles (disk motion and
   vibration: the momentum the walls also receive), 12: the pressure of
   network plus kinetic stress, which the wall pressure equals on time
   average in any stationary state (virial theorem), at rest or not.
------------------------------------------------------------------------- */

void ComputeSPHGranPressure::compute_vector()
{
  invoked_vector = update->ntimestep;
  double area;
  wall->boundary_stress(vector, area);
  vector[WALL_P] = -0.5 * (vector[WALL_XX] + vector[WALL_YY]);

  const auto &contacts = contact->disk_contacts();
  const auto &centres = contact->disk_centres();
  double network[3] = {0.0, 0.0, 0.0};
  for (const auto &c : contacts) {
    double l[3] = {centres[3 * c.b] - centres[3 * c.a], centres[3 * c.b + 1] - centres[3 * c.a + 1],
                   0.0};
    domain->minimum_image(l[0], l[1], l[2]);
    network[0] -= c.fx * l[0];
    network[1] -= c.fy * l[1];
    network[2] -= 0.5 * (c.fx * l[1] + c.fy * l[0]);
  }
  MPI_Bcast(network, 3, MPI_DOUBLE, 0, world);    // the contacts are on rank 0
  double wall_on_centres[3];
  wall->disk_centre_moments(centres, wall_on_centres);
  for (int k = 0; k < 3; k++)
    vector[NET_XX + k] = (network[k] - wall_on_centres[k]) / area + vector[WALL_XX + k];
  vector[NET_P] = -0.5 * (vector[NET_XX] + vector[NET_YY]);

  double local[3] = {0.0, 0.0, 0.0}, kinetic[3];
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double m = atom->rmass[i];
    local[0] += m * v[i][0] * v[i][0];
    local[1] += m * v[i][1] * v[i][1];
    local[2] += m * v[i][0] * v[i][1];
  }
  MPI_Allreduce(local, kinetic, 3, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < 3; k++) vector[KIN_XX + k] = -kinetic[k] / area;
  vector[TOTAL_P] = vector[NET_P] - 0.5 * (vector[KIN_XX] + vector[KIN_YY]);
}
