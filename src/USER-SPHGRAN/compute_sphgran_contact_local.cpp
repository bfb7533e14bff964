/* ----------------------------------------------------------------------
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
    error->all(FLERR, "Illegal compute sphgran/contact/local command: use 'compute ID all "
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
   centroid of each disk (molecule) from unwrapped positions, on all ranks
------------------------------------------------------------------------- */

void ComputeSPHGranContactLocal::disk_centres(int ndisks, double *centres)
{
  std::vector<double> local(3 * (ndisks + 1), 0.0);
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    double unwrapped[3];
    domain->unmap(x[i], atom->image[i], unwrapped);
    const tagint disk = atom->molecule[i];
    local[3 * disk] += unwrapped[0];
    local[3 * disk + 1] += unwrapped[1];
    local[3 * disk + 2] += 1.0;
  }
  MPI_Allreduce(local.data(), centres, 3 * (ndisks + 1), MPI_DOUBLE, MPI_SUM, world);
  for (int d = 0; d <= ndisks; d++)
    if (centres[3 * d + 2] > 0.0) {
      centres[3 * d] /= centres[3 * d + 2];
      centres[3 * d + 1] /= centres[3 * d + 2];
    }
}

/* ----------------------------------------------------------------------
   all particle contacts go to rank 0, which sums them per disk pair; the
   force in a row is that on the disk of larger ID from the smaller one
------------------------------------------------------------------------- */

void ComputeSPHGranContactLocal::compute_local()
{
  invoked_local = update->ntimestep;
  const auto contacts = contact->disk_contacts();

  tagint ndisks_local = 0, ndisks = 0;
  for (int i = 0; i < atom->nlocal; i++) ndisks_local = std::max(ndisks_local, atom->molecule[i]);
  MPI_Allreduce(&ndisks_local, &ndisks, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  std::vector<double> centres(3 * (ndisks + 1));
  disk_centres((int) ndisks, centres.data());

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
    double branch[3] = {centres[3 * c.b] - centres[3 * c.a], centres[3 * c.b + 1] - centres[3 * c.a + 1],
                        0.0};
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
