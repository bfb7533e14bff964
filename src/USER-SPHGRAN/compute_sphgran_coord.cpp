/* ----------------------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
------------------------------------------------------------------------- */

#include "compute_sphgran_coord.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_sphgran_contact.h"
#include "modify.h"
#include "sphgran_coordination.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID all sphgran/coord fix-ID [rattler N]
------------------------------------------------------------------------- */

ComputeSPHGranCoord::ComputeSPHGranCoord(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), contact(nullptr), min_contacts(3)
{
  if (narg != 4 && narg != 6)
    error->all(FLERR, "Illegal compute sphgran/coord command: use 'compute ID all sphgran/coord "
                      "<ID of fix sphgran/contact> [rattler N]'");
  fix_id = arg[3];
  if (narg == 6) {
    if (strcmp(arg[4], "rattler") != 0)
      error->all(FLERR, "Unknown compute sphgran/coord keyword: {} (expected rattler)", arg[4]);
    min_contacts = utils::inumeric(FLERR, arg[5], false, lmp);
    if (min_contacts < 1) error->all(FLERR, "Compute sphgran/coord: rattler N must be >= 1");
  }
  vector_flag = 1;
  size_vector = 4;
  extvector = 0;
  vector = new double[4];
}

ComputeSPHGranCoord::~ComputeSPHGranCoord()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeSPHGranCoord::init()
{
  contact = dynamic_cast<FixSPHGranContact *>(modify->get_fix_by_id(fix_id));
  if (!contact)
    error->all(FLERR, "Compute sphgran/coord: {} is not the ID of a fix sphgran/contact", fix_id);
}

/* ----------------------------------------------------------------------
   1: mean contacts per disk, 2: the same without rattlers, 3: rattler
   fraction, 4: number of disk contacts. Disks are the molecule IDs in use.
------------------------------------------------------------------------- */

void ComputeSPHGranCoord::compute_vector()
{
  invoked_vector = update->ntimestep;
  const auto contacts = contact->disk_contacts();

  tagint local_max = 0, max_id = 0;
  for (int i = 0; i < atom->nlocal; i++) local_max = std::max(local_max, atom->molecule[i]);
  MPI_Allreduce(&local_max, &max_id, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  std::vector<int> present_local(max_id + 1, 0), present(max_id + 1, 0);
  for (int i = 0; i < atom->nlocal; i++) present_local[atom->molecule[i]] = 1;
  MPI_Allreduce(present_local.data(), present.data(), (int) max_id + 1, MPI_INT, MPI_MAX, world);

  if (comm->me == 0) {
    std::vector<int> index(max_id + 1, -1);
    int ndisks = 0;
    for (tagint d = 1; d <= max_id; d++)
      if (present[d]) index[d] = ndisks++;
    std::vector<std::pair<int, int>> pairs;
    pairs.reserve(contacts.size());
    for (const auto &c : contacts) pairs.emplace_back(index[c.a], index[c.b]);
    const auto z = SPHGRAN::coordination(ndisks, pairs, min_contacts);
    vector[0] = z.mean;
    vector[1] = z.mean_without_rattlers;
    vector[2] = z.rattler_fraction;
    vector[3] = z.contacts;
  }
  MPI_Bcast(vector, 4, MPI_DOUBLE, 0, world);
}
