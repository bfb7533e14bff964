/* ----------------------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
------------------------------------------------------------------------- */

#include "fix_sphgran_integrate.h"

#include "atom.h"
#include "atom_vec_sphgran.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair_sphgran_elastic.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPHGranIntegrate::FixSPHGranIntegrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), courant(0.3), check_every(10), runaway_ratio(0.5),
    stable_dt(0.0), warned(0), pair(nullptr)
{
  time_integrate = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;

  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix sphgran/integrate: keyword {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "cfl") == 0) {
      courant = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (courant <= 0.0 || courant > 1.0)
        error->all(FLERR, "Fix sphgran/integrate: cfl must be in (0, 1]");
    } else if (strcmp(arg[iarg], "check") == 0) {
      check_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (check_every < 1) error->all(FLERR, "Fix sphgran/integrate: check must be >= 1 step");
    } else if (strcmp(arg[iarg], "runaway") == 0) {
      runaway_ratio = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (runaway_ratio <= 0.0 || runaway_ratio >= 1.0)
        error->all(FLERR, "Fix sphgran/integrate: runaway must be in (0, 1)");
    } else {
      error->all(FLERR, "Unknown fix sphgran/integrate keyword: {} (expected cfl, check, runaway)",
                 arg[iarg]);
    }
    iarg += 2;
  }
}

/* ---------------------------------------------------------------------- */

int FixSPHGranIntegrate::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixSPHGranIntegrate::init()
{
  if (!dynamic_cast<AtomVecSPHGran *>(atom->avec))
    error->all(FLERR, "Fix sphgran/integrate requires atom_style sphgran");
  pair = dynamic_cast<PairSPHGranElastic *>(force->pair_match("^sphgran/elastic", 0));
  if (!pair)
    error->all(FLERR, "Fix sphgran/integrate requires pair_style sphgran/elastic (alone or in "
                      "pair_style hybrid)");
  if (modify->get_fix_by_style("^sphgran/integrate").size() > 1)
    error->all(FLERR, "Fix sphgran/integrate: use one of them; its group moves and every "
                      "particle's density, stress and energy evolve");
  reset_dt();

  // the force evaluation of the setup sees the velocities as they are
  double **v = atom->v, **vest = atom->vest;
  for (int i = 0; i < atom->nlocal; i++) {
    vest[i][0] = v[i][0];
    vest[i][1] = v[i][1];
    vest[i][2] = v[i][2];
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHGranIntegrate::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt;
}

/* ---------------------------------------------------------------------- */

void FixSPHGranIntegrate::setup(int /*vflag*/)
{
  check_state();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "fix sphgran/integrate: stable time step {:.4g} s (h_min / (c_P + |v|)_max), "
                   "recommended {:.4g} s (cfl {}), time step {:.4g} s\n",
                   stable_dt, courant * stable_dt, courant, update->dt);
}

/* ---------------------------------------------------------------------- */

void FixSPHGranIntegrate::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **vest = atom->vest;
  double *esph = atom->esph, *desph = atom->desph;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  double **xsph = pair->xsph_correction;
  const int nlocal = atom->nlocal;

  // every particle's state evolves (a clamp outside the group carries
  // stress); only the group moves
  for (int i = 0; i < nlocal; i++) {
    esph[i] += dtf * desph[i];
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int d = 0; d < 2; d++) {
      v[i][d] += dtfm * f[i][d];
      vest[i][d] = v[i][d] + dtfm * f[i][d];
      x[i][d] += dtv * (v[i][d] + xsph[i][d]);
    }
  }
  pair->advance_state_in_next_compute(dtv);
}

/* ---------------------------------------------------------------------- */

void FixSPHGranIntegrate::final_integrate()
{
  double **v = atom->v, **f = atom->f;
  double *esph = atom->esph, *desph = atom->desph;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    esph[i] += dtf * desph[i];
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
  }
  pair->advance_state_in_next_compute(0.0);

  if (update->ntimestep % check_every == 0) check_state();
}

/* ----------------------------------------------------------------------
   stop on non-finite or runaway states, and on a time step above the
   stable limit; warn once above the recommended one
------------------------------------------------------------------------- */

void FixSPHGranIntegrate::check_state()
{
  double **x = atom->x, **v = atom->v, **stress = atom->smd_stress;
  const double *rho = atom->rho, *esph = atom->esph;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;

  // [0] an atom with a non-finite state, [1] an atom with a runaway density
  tagint bad[2] = {0, 0}, all_bad[2];
  double fastest_speed = 0.0;
  for (int i = 0; i < nlocal; i++) {
    const double sum = x[i][0] + x[i][1] + v[i][0] + v[i][1] + rho[i] + esph[i] + stress[i][0] +
        stress[i][1] + stress[i][2];
    if (!std::isfinite(sum)) {
      bad[0] = std::max(bad[0], tag[i]);
      continue;
    }
    const double ratio = rho[i] / pair->material(type[i]).rho0 - 1.0;
    if (std::fabs(ratio) > runaway_ratio) bad[1] = std::max(bad[1], tag[i]);
    fastest_speed = std::max(fastest_speed, std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1]));
  }
  MPI_Allreduce(bad, all_bad, 2, MPI_LMP_TAGINT, MPI_MAX, world);
  if (all_bad[0])
    error->all(FLERR,
               "Fix sphgran/integrate: atom {} has a non-finite position, velocity, density, "
               "energy or stress at step {}; reduce the time step or check the input",
               all_bad[0], update->ntimestep);
  if (all_bad[1])
    error->all(FLERR,
               "Fix sphgran/integrate: runaway at step {}: the density of atom {} is more than "
               "{}% away from rho0; the time step is too large, or disks interpenetrate",
               update->ntimestep, all_bad[1], 100.0 * runaway_ratio);

  double local[2] = {pair->max_signal_speed, fastest_speed}, global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
  const double speed = global[0] + global[1];
  stable_dt = speed > 0.0 ? pair->min_smoothing_length() / speed : 0.0;
  if (stable_dt > 0.0 && update->dt > stable_dt)
    error->all(FLERR,
               "Fix sphgran/integrate: time step {:.4g} s is above the stable limit {:.4g} s "
               "(h_min / (c_P + |v|)_max at step {}); use 'timestep {:.3g}' or smaller",
               update->dt, stable_dt, update->ntimestep, courant * stable_dt);
  if (!warned && stable_dt > 0.0 && update->dt > courant * stable_dt) {
    warned = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix sphgran/integrate: time step {:.4g} s is above the recommended {:.4g} s "
                     "(cfl {} of the stable limit {:.4g} s)",
                     update->dt, courant * stable_dt, courant, stable_dt);
  }
}

/* ---------------------------------------------------------------------- */

double FixSPHGranIntegrate::compute_scalar()
{
  return stable_dt;
}

// 0: stable time step, 1: recommended time step, 2: Courant number of dt
double FixSPHGranIntegrate::compute_vector(int n)
{
  if (n == 0) return stable_dt;
  if (n == 1) return courant * stable_dt;
  return stable_dt > 0.0 ? update->dt / stable_dt : 0.0;
}

