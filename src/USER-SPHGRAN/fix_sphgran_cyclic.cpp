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

#include "fix_sphgran_cyclic.h"

#include "comm.h"
#include "error.h"
#include "sphgran_protocol.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using SPHGRAN::CyclicProtocol;

/* ----------------------------------------------------------------------
   fix ID group sphgran/cyclic amplitude A speed u hold T cycles N [delay t]
------------------------------------------------------------------------- */

FixSPHGranCyclic::FixSPHGranCyclic(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), protocol(new CyclicProtocol), start_time(0.0), restored(0),
    restored_elapsed(0.0), restored_step(0.0)
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;

  bool have[4] = {false, false, false, false};
  double delay = 0.0;
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix sphgran/cyclic: keyword {} needs a value", arg[iarg]);
    const char *key = arg[iarg];
    if (strcmp(key, "amplitude") == 0) {
      protocol->amplitude = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      have[0] = true;
    } else if (strcmp(key, "speed") == 0) {
      protocol->speed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      have[1] = true;
    } else if (strcmp(key, "hold") == 0) {
      protocol->hold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      have[2] = true;
    } else if (strcmp(key, "cycles") == 0) {
      protocol->cycles = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      have[3] = true;
    } else if (strcmp(key, "delay") == 0) {
      delay = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    } else {
      error->all(FLERR,
                 "Unknown fix sphgran/cyclic keyword: {} (expected amplitude, speed, hold, "
                 "cycles, delay)",
                 key);
    }
    iarg += 2;
  }
  if (!(have[0] && have[1] && have[2] && have[3]))
    error->all(FLERR,
               "Fix sphgran/cyclic needs amplitude, speed, hold and cycles, e.g. "
               "'amplitude 0.02 speed 0.1 hold 1e-3 cycles 10'");
  if (protocol->amplitude <= 0.0 || protocol->speed <= 0.0)
    error->all(FLERR, "Fix sphgran/cyclic: amplitude and speed must be > 0");
  if (protocol->hold < 0.0 || delay < 0.0)
    error->all(FLERR, "Fix sphgran/cyclic: hold and delay must be >= 0");
  if (protocol->cycles < 1) error->all(FLERR, "Fix sphgran/cyclic: cycles must be >= 1");

  start_time = update->atime + (update->ntimestep - update->atimestep) * update->dt + delay;
}

/* ---------------------------------------------------------------------- */

FixSPHGranCyclic::~FixSPHGranCyclic()
{
  delete protocol;
}

/* ---------------------------------------------------------------------- */

int FixSPHGranCyclic::setmask()
{
  return 0;
}

/* ---------------------------------------------------------------------- */

double FixSPHGranCyclic::elapsed() const
{
  if (restored) return restored_elapsed + (update->ntimestep - restored_step) * update->dt;
  return update->atime + (update->ntimestep - update->atimestep) * update->dt - start_time;
}

/* ----------------------------------------------------------------------
   a restart file gives the protocol's time at its step; from the first run
   on, the clock is LAMMPS' (which, for a file written during a run, starts
   at the time of that run's start: update->init resets atimestep)
------------------------------------------------------------------------- */

void FixSPHGranCyclic::init()
{
  if (!restored) return;
  const double elapsed_now = elapsed();
  restored = 0;
  start_time = update->atime + (update->ntimestep - update->atimestep) * update->dt - elapsed_now;
}

// the inward wall travel
double FixSPHGranCyclic::compute_scalar()
{
  return protocol->at(elapsed()).displacement;
}

// 1: inward travel, 2: its rate, 3: cycle (from 1; cycles+1 when done),
// 4: stage (0 before, 1 compress, 2 hold, 3 expand, 4 hold, 5 done)
double FixSPHGranCyclic::compute_vector(int n)
{
  const auto state = protocol->at(elapsed());
  if (n == 0) return state.displacement;
  if (n == 1) return state.velocity;
  if (n == 2) return state.cycle;
  return state.stage;
}

/* ---------------------------------------------------------------------- */

void FixSPHGranCyclic::write_restart(FILE *fp)
{
  const double list[2] = {elapsed(), (double) update->ntimestep};
  if (comm->me == 0) {
    const int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixSPHGranCyclic::restart(char *buf)
{
  double list[2];
  memcpy(list, buf, sizeof(list));
  restored = 1;
  restored_elapsed = list[0];
  restored_step = list[1];
}
