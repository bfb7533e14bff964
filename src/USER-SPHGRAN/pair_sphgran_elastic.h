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

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sphgran/elastic,PairSPHGranElastic);
// clang-format on
#else

#ifndef LMP_PAIR_SPHGRAN_ELASTIC_H
#define LMP_PAIR_SPHGRAN_ELASTIC_H

#include "pair.h"

#include <vector>

namespace SPHGRAN {
struct CubicSpline2D;
struct Material;
struct MieGrueneisen;
struct SurfaceMaterial;
}    // namespace SPHGRAN

namespace LAMMPS_NS {

// Elastic SPH inside each disk (Eq. 1-25 of IMECE2016-67553): continuity,
// momentum with artificial viscosity and artificial stress, energy, and the
// velocity gradient that drives the Jaumann stress rate. Particles of
// different molecules (disks) never interact here.
class PairSPHGranElastic : public Pair {
 public:
  PairSPHGranElastic(class LAMMPS *);
  ~PairSPHGranElastic() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // For fix sphgran/integrate: per local atom, the XSPH velocity correction
  // of Eq. 26 (x, y) that moves positions, from compute_xsph_correction(),
  // which the integrator calls between its kick and its drift (it
  // communicates the ghosts' velocities); and the largest signal speed of
  // the last evaluation on this rank.
  double **xsph_correction;
  void compute_xsph_correction();
  double max_signal_speed;
  double min_smoothing_length() const;
  // rho and s of every owned atom advance by dt in the next compute(), from
  // the rates of its first pass; dt = 0 evaluates the state as it is.
  void advance_state_in_next_compute(double dt) { state_dt = dt; }
  const SPHGRAN::Material &material(int type) const;
  // the pressure of the equation of state (Eq. 27) of owned atom i
  double pressure(int i) const;

  // For the contact styles. The colour function (Eq. 37) and its gradient
  // (Eq. 39 without the sign) of owned atoms, computed in the runs whose
  // fixes request it at their init().
  struct Colour {
    double value, gradient_x, gradient_y;
  };
  void request_colour() { colour_flag = 1; }
  const Colour &colour_of(int i) const { return colour[i]; }
  // of owned and ghost atoms after compute(): sound speed, density, volume
  double sound_speed(int i) const { return stress_terms[NSTRESS_RECORD * i + SOUND_SLOT]; }
  double density(int i) const { return stress_terms[NSTRESS_RECORD * i + DENSITY_SLOT]; }
  double volume(int i) const { return particles[i].volume; }
  // what the contact laws read of a surface point: a particle's state, or
  // that of the point at fraction t of the way from rim particle a to its
  // neighbour b, linear in t (a segment's points do not depend on which
  // of its ends owns it: a law that took the owner's state would push
  // harder on one side of every contact and spin the disks one way)
  SPHGRAN::SurfaceMaterial surface_material(int i) const;
  SPHGRAN::SurfaceMaterial surface_material(int a, int b, double t) const;
  const SPHGRAN::CubicSpline2D &kernel(int itype, int jtype) const;
  // the kernels of all type pairs, row-major with rows of ntypes + 1 (for
  // styles that look kernels up in their pair loops; fixed after init)
  const SPHGRAN::CubicSpline2D *kernel_table() const;
  double particle_spacing(int type) const { return spacing[type][type]; }
  // what the pair loops read of each owned and ghost atom, packed in one
  // cache line; after compute(): the positions, the velocity estimate
  // (vx, vy), volume, mass, density, disk and type of the step
  struct Particle {
    double x, y, vx, vy, volume, mass, rho;
    tagint molecule;
    int type;
  };
  const Particle &particle(int i) const { return particles[i]; }

 protected:
  // switches and constants of the settings line
  int viscosity_flag, artificial_stress_flag, xsph_flag, corrected_gradient_flag;
  // momentum corrected: the angular-momentum-exact form (Bonet & Lok 1999);
  // artificial_stress_work: its work enters the energy equation
  int corrected_momentum_flag, artificial_stress_work_flag;
  // lagrangian total: kernels and pairs of the reference configuration;
  // gradient quadratic: its gradient fitted exact for quadratic fields
  int total_lagrangian_flag, quadratic_gradient_flag;
  double viscosity_alpha, viscosity_beta;
  double artificial_stress_epsilon, artificial_stress_exponent;
  double xsph_epsilon;
  // lagrangian total: hourglass control's alpha (0: off; sphgran_elastic.h)
  double hourglass_alpha;

  // per type: material and EOS; per type pair: kernel, spacing, 1 / W(dp, h)
  std::vector<SPHGRAN::Material> materials;
  std::vector<SPHGRAN::MieGrueneisen> eos;
  double **smoothing_length, **spacing;
  std::vector<SPHGRAN::CubicSpline2D> kernels;    // flattened (ntypes+1)^2
  std::vector<double> inv_w_spacing;              // flattened (ntypes+1)^2

  // per-atom scratch, grown with atom->nmax
  int nmax;
  double *gradient_sums;      // pass 1, gradient_stride per atom, reverse-communicated
  int gradient_stride;        // the records' length: the total form's are longer
  double *stress_terms;       // pass 2 inputs, NSTRESS per atom, forward-communicated
  double *hourglass_terms;    // hourglass control: F - I, A_i, B0^-1 per atom
  Particle *particles;
  // the pairs of the same disk within the kernel support, found in pass 1
  // and walked again in pass 2, so that pass 2 evaluates no kernels
  std::vector<int> pair_j;
  std::vector<double> pair_w, pair_dw_over_r;
  std::vector<double> pair_stress_factor;    // f_ij^n of Eq. 17, with the artificial stress
  std::vector<double> pair_fit_weights;      // gradient quadratic: c_ij and -c_ji per pair
  std::vector<double> pair_hourglass;        // hourglass: k_ij (delta_ij + delta_ji) / r0_ij
  std::vector<int> first_pair;               // per ilist entry, and one past the end
  // one particle's pairs, staged column by column so that the kernel and the
  // XSPH weights (pass 1) and the artificial viscosity (pass 2) are computed
  // by vectorised loops
  struct PairStage {
    std::vector<double> r_squared, inv_h, alpha_d, rho, xsph_weight, inv_w_spacing;
    std::vector<double> v_dot_x, h, mean_sound_speed, mean_density, viscosity;
    void resize(int n);
  } stage;

  // lagrangian total: per atom the reference position (x, y), the reference
  // volume and 1 once taken, in an internal fix STORE/ATOM (ghosts, restart)
  class FixStoreAtom *fix_reference;
  bigint reference_pairs;     // pairs of the reference, counted at a first build
  bigint reference_natoms;    // the atoms they were counted with
  void capture_reference();
  bool fit_ready;    // the quadratic fit of every atom is in fix_reference
  void compute_reference_fit();
  void check_reference_pairs(bigint found);
  void check_coincident_particles();
  [[gnu::cold]] void coincident_particles(int i, int j, bool reference_positions);

  int comm_stage;
  struct CommRecord {
    double *base;
    int stride, length;
  };
  CommRecord comm_record() const;
  double state_dt;
  int colour_flag;
  Colour *colour;
  // the layout of stress_terms that the accessors above rely on
  static constexpr int NSTRESS_RECORD = 10, SOUND_SLOT = 8, DENSITY_SLOT = 9;
  int ntypes_plus_one;    // row length of the flattened per-type-pair tables

  void allocate();
  void set_default_settings();
  void grow_scratch();
  template <bool ARTIFICIAL_CORRECTION, bool TOTAL, bool QUADRATIC> void compute_gradients();
  void compute_colour();
  void update_particles();
  void compute_hourglass();
  void add_hourglass_stress();
  void compute_forces(int, int);
  template <bool CORRECTED, bool TOTAL, bool QUADRATIC> void compute_pair_forces();
  void set_reference_density();
  void check_reference_volumes();
  void parse_coeff_values(int, int, char **, SPHGRAN::Material &, double &, double &);
};

}    // namespace LAMMPS_NS

#endif
#endif
