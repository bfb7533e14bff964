/* -*- c++ -*- ----------------------------------------------------------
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

#ifdef FIX_CLASS
// clang-format off
FixStyle(sphgran/integrate,FixSPHGranIntegrate);
// clang-format on
#else

#ifndef LMP_FIX_SPHGRAN_INTEGRATE_H
#define LMP_FIX_SPHGRAN_INTEGRATE_H

#include "fix.h"

namespace LAMMPS_NS {

// Staggered leapfrog in kick-drift-kick form. v is kicked by half steps and
// x drifts with the XSPH velocity (Eq. 26), which the pair style sums from
// the kicked velocities the drift adds it to. The first-order fields rho and s
// advance a full step inside the force evaluation, with rates from the
// half-step velocity, as positions do; updating them with rates from
// full-step estimates (as fix sph does) makes an elastic body gain energy.
// e is kicked like v, with a rate from the predicted full-step velocity
// (vest = v_n+1/2 + dt a_n / 2), so that kinetic plus internal energy has
// no drift of first order in dt.
// A run continues as if it had not stopped (a second run command, or a
// restart file): the setup's force evaluation sees the full-step velocity
// and density, not the step's vest, half-step velocity and start-of-step
// volumes, so the last step's vest, force and energy rate are kept (per
// atom, and in restart files) and drive the first step,
// unless the velocities changed since (a velocity or set command).
class FixSPHGranIntegrate : public Fix {
 public:
  FixSPHGranIntegrate(class LAMMPS *, int, char **);
  ~FixSPHGranIntegrate() override;

  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void post_run() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int maxsize_restart() override;
  int size_restart(int) override;

 private:
  double dtv, dtf;
  double courant;          // the Courant number of the recommended time step
  int check_every;         // steps between the NaN / runaway / time-step checks
  double runaway_ratio;    // largest allowed |rho / rho0 - 1|
  double stable_dt;        // h_min / (c_P + |v|)_max of the last check
  int warned;
  class PairSPHGranElastic *pair;
  // per atom, of the last step: total force, energy rate
  enum { FORCE_X, FORCE_Y, ENERGY_RATE, NLAST };
  double **last_step;
  int carried;                 // vest and last_step are those of a last step
  double carried_signature;    // velocity_signature() at that step
  int continuing;              // this run continues that step
  int first_step;              // the next initial_integrate is the run's first
  int stepping;                // between a run's setup and its end

  void check_state();
  double velocity_signature() const;
  bool still_carried() const;
  void keep_last_step();
};

}    // namespace LAMMPS_NS

#endif
#endif
