/* -*- c++ -*- ----------------------------------------------------------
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
// x drifts with the XSPH velocity (Eq. 26). The first-order fields rho and s
// advance a full step inside the force evaluation, with rates from the
// half-step velocity, as positions do; updating them with rates from
// full-step estimates (as fix sph does) makes an elastic body gain energy.
// e is kicked like v, with a rate from the predicted full-step velocity
// (vest = v_n+1/2 + dt a_n / 2), so that kinetic plus internal energy has
// no drift of first order in dt.
class FixSPHGranIntegrate : public Fix {
 public:
  FixSPHGranIntegrate(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;

 private:
  double dtv, dtf;
  double courant;          // the Courant number of the recommended time step
  int check_every;         // steps between the NaN / runaway / time-step checks
  double runaway_ratio;    // largest allowed |rho / rho0 - 1|
  double stable_dt;        // h_min / (c_P + |v|)_max of the last check
  int warned;
  class PairSPHGranElastic *pair;

  void check_state();
};

}    // namespace LAMMPS_NS

#endif
#endif
