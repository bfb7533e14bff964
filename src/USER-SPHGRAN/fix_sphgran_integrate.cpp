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

#include "fix_sphgran_integrate.h"

#include "atom.h"
#include "atom_vec_sphgran.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_sphgran_elastic.h"
#include "sphgran_material.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPHGranIntegrate::FixSPHGranIntegrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), courant(0.3), check_every(10), runaway_ratio(0.5),
    stable_dt(0.0), warned(0), pair(nullptr), last_step(nullptr), carried(0),
    carried_signature(0.0), continuing(0), first_step(0), stepping(0)
{
  time_integrate = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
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
  FixSPHGranIntegrate::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixSPHGranIntegrate::~FixSPHGranIntegrate()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(last_step);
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
    error->all(FLERR,
               "Fix sphgran/integrate requires pair_style sphgran/elastic (alone or in "
               "pair_style hybrid)");
  if (modify->get_fix_by_style("^sphgran/integrate").size() > 1)
    error->all(FLERR,
               "Fix sphgran/integrate: use one of them; its group moves and every "
               "particle's density, stress and energy evolve");
  // another integrator on the same particles would move them twice a step
  for (const Fix *other : modify->get_fix_list()) {
    if (other == this || !other->time_integrate) continue;
    bigint local_shared = 0, shared = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & other->groupbit)) local_shared++;
    MPI_Allreduce(&local_shared, &shared, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (shared > 0)
      error->all(FLERR,
                 "Fix sphgran/integrate: fix {} ({}) also moves {} of its particles, which would "
                 "move twice a step; unfix it, or give the two fixes groups that do not overlap",
                 other->id, other->style, shared);
  }
  reset_dt();

  // a run that does not continue a last step: the force evaluation of the
  // setup sees the velocities as they are
  continuing = still_carried();
  if (continuing) return;
  double **v = atom->v, **vest = atom->vest;
  for (int i = 0; i < atom->nlocal; i++) {
    vest[i][0] = v[i][0];
    vest[i][1] = v[i][1];
    vest[i][2] = v[i][2];
  }
}

/* ----------------------------------------------------------------------
   the sum of |v_x| + |v_y| over all atoms: tells a run that continues the
   last step from one whose velocities were set anew (round-off apart, the
   order of the sum changes with the ranks' atoms)
------------------------------------------------------------------------- */

double FixSPHGranIntegrate::velocity_signature() const
{
  double **v = atom->v;
  double local = 0.0, all = 0.0;
  for (int i = 0; i < atom->nlocal; i++) local += std::fabs(v[i][0]) + std::fabs(v[i][1]);
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// vest and last_step are still those of the last step: during a run's
// steps always; between runs unless the velocities were set since
bool FixSPHGranIntegrate::still_carried() const
{
  if (stepping) return true;
  return carried &&
      std::fabs(velocity_signature() - carried_signature) <= 1.0e-10 * std::fabs(carried_signature);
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
  // a new run starts from the setup's forces; a continued one from its last
  // step's (the setup's see full-step velocities and end-of-step volumes)
  if (!continuing) keep_last_step();
  first_step = 1;
  stepping = 1;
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
  double **last = last_step;
  const int nlocal = atom->nlocal;
  if (first_step && continuing) {
    for (int i = 0; i < nlocal; i++) {
      f[i][0] = last[i][FORCE_X];
      f[i][1] = last[i][FORCE_Y];
      desph[i] = last[i][ENERGY_RATE];
    }
  }
  first_step = 0;

  // every particle's state evolves (a clamp outside the group carries
  // stress); only the group moves
  for (int i = 0; i < nlocal; i++) {
    esph[i] += dtf * desph[i];
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int d = 0; d < 2; d++) {
      v[i][d] += dtfm * f[i][d];
      vest[i][d] = v[i][d] + dtfm * f[i][d];
    }
  }
  // XSPH from the velocities the drift uses, so that the drift keeps the
  // angular momentum
  pair->compute_xsph_correction();
  double **xsph = pair->xsph_correction;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    x[i][0] += dtv * (v[i][0] + xsph[i][0]);
    x[i][1] += dtv * (v[i][1] + xsph[i][1]);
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
  keep_last_step();

  if (update->ntimestep % check_every == 0) check_state();
}

/* ---------------------------------------------------------------------- */

void FixSPHGranIntegrate::keep_last_step()
{
  double **f = atom->f;
  const double *desph = atom->desph;
  for (int i = 0; i < atom->nlocal; i++) {
    double *last = last_step[i];
    last[FORCE_X] = f[i][0];
    last[FORCE_Y] = f[i][1];
    last[ENERGY_RATE] = desph[i];
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHGranIntegrate::post_run()
{
  stepping = 0;
  carried = 1;
  carried_signature = velocity_signature();
}

/* ----------------------------------------------------------------------
   stop on non-finite or runaway states, and on a time step above the
   stable limit; warn once above the recommended one
------------------------------------------------------------------------- */

void FixSPHGranIntegrate::check_state()
{
  double **x = atom->x, **v = atom->v;
  double **stress =
      static_cast<AtomVecSPHGran *>(atom->avec)->stress_array();    // checked in init()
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
                     "Fix sphgran/integrate: time step {:.6g} s is above the recommended {:.6g} s "
                     "(cfl {} of the stable limit {:.6g} s) at step {}",
                     update->dt, courant * stable_dt, courant, stable_dt, update->ntimestep);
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

/* ----------------------------------------------------------------------
   restart files carry the last step's state (vest, an atom field, and
   last_step, per-atom fix data), whether it is still valid, and the
   velocities' signature
------------------------------------------------------------------------- */

void FixSPHGranIntegrate::write_restart(FILE *fp)
{
  const double list[2] = {still_carried() ? 1.0 : 0.0, velocity_signature()};
  if (comm->me == 0) {
    const int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixSPHGranIntegrate::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  carried = list[0] > 0.0;
  carried_signature = list[1];
}

/* ---------------------------------------------------------------------- */

double FixSPHGranIntegrate::memory_usage()
{
  return (double) NLAST * atom->nmax * sizeof(double);
}

void FixSPHGranIntegrate::grow_arrays(int nmax)
{
  memory->grow(last_step, nmax, NLAST, "sphgran/integrate:last_step");
}

void FixSPHGranIntegrate::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NLAST; k++) last_step[j][k] = last_step[i][k];
}

void FixSPHGranIntegrate::set_arrays(int i)
{
  for (int k = 0; k < NLAST; k++) last_step[i][k] = 0.0;
}

int FixSPHGranIntegrate::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NLAST; k++) buf[k] = last_step[i][k];
  return NLAST;
}

int FixSPHGranIntegrate::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NLAST; k++) last_step[nlocal][k] = buf[k];
  return NLAST;
}

int FixSPHGranIntegrate::pack_restart(int i, double *buf)
{
  buf[0] = NLAST + 1;    // LAMMPS' convention: the count, this value included
  for (int k = 0; k < NLAST; k++) buf[k + 1] = last_step[i][k];
  return NLAST + 1;
}

void FixSPHGranIntegrate::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  // files written before the drift computed its own XSPH velocity carry it
  // first: the last NLAST values are this layout's
  const int stored = static_cast<int>(extra[nlocal][m]) - 1;
  for (int k = 0; k < NLAST; k++) last_step[nlocal][k] = extra[nlocal][m + 1 + stored - NLAST + k];
}

int FixSPHGranIntegrate::maxsize_restart()
{
  return NLAST + 1;
}

int FixSPHGranIntegrate::size_restart(int /*nlocal*/)
{
  return NLAST + 1;
}
