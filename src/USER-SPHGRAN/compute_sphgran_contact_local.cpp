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
#include <map>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;

namespace {
enum { DISK_I = 0, DISK_J, FORCE_X, FORCE_Y, POINT_X, POINT_Y, BRANCH_X, BRANCH_Y, NCOLUMNS };
constexpr int NRECORD = 6;    // disk_i, disk_j, fx, fy, x, y of one particle contact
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
  const auto &particle_contacts = contact->particle_contacts();

  std::vector<double> mine;
  mine.reserve(NRECORD * particle_contacts.size());
  for (const auto &c : particle_contacts) {
    const bool swap = c.disk_i > c.disk_j;
    mine.insert(mine.end(), {(double) (swap ? c.disk_j : c.disk_i), (double) (swap ? c.disk_i : c.disk_j),
                             swap ? -c.fx : c.fx, swap ? -c.fy : c.fy, c.x, c.y});
  }
  const int nmine = (int) mine.size();
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Gather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  if (comm->me == 0)
    for (int p = 0; p < comm->nprocs; p++) {
      offsets[p] = total;
      total += counts[p];
    }
  std::vector<double> all(comm->me == 0 ? std::max(total, 1) : 1);
  MPI_Gatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
              MPI_DOUBLE, 0, world);

  tagint ndisks_local = 0, ndisks = 0;
  for (int i = 0; i < atom->nlocal; i++) ndisks_local = std::max(ndisks_local, atom->molecule[i]);
  MPI_Allreduce(&ndisks_local, &ndisks, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  std::vector<double> centres(3 * (ndisks + 1));
  disk_centres((int) ndisks, centres.data());

  size_local_rows = 0;
  if (comm->me != 0) return;

  // per disk pair: force, and the force-weighted sum of the contact points
  std::map<std::pair<tagint, tagint>, std::vector<double>> pairs;
  for (int r = 0; r < total; r += NRECORD) {
    const double *rec = &all[r];
    auto &sum = pairs[{(tagint) rec[0], (tagint) rec[1]}];
    if (sum.empty()) sum.assign(5, 0.0);
    const double weight = std::sqrt(rec[2] * rec[2] + rec[3] * rec[3]);
    sum[0] += rec[2];
    sum[1] += rec[3];
    sum[2] += weight * rec[4];
    sum[3] += weight * rec[5];
    sum[4] += weight;
  }
  if ((int) pairs.size() > nmax_rows) {
    nmax_rows = (int) pairs.size();
    memory->destroy(rows);
    memory->create(rows, nmax_rows, NCOLUMNS, "sphgran/contact/local:rows");
  }
  for (const auto &entry : pairs) {
    double *row = rows[size_local_rows++];
    const tagint a = entry.first.first, b = entry.first.second;
    const auto &sum = entry.second;
    row[DISK_I] = a;
    row[DISK_J] = b;
    row[FORCE_X] = sum[0];
    row[FORCE_Y] = sum[1];
    row[POINT_X] = sum[2] / sum[4];
    row[POINT_Y] = sum[3] / sum[4];
    double branch[3] = {centres[3 * b] - centres[3 * a], centres[3 * b + 1] - centres[3 * a + 1], 0.0};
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
