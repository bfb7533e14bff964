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

#include "pair_sphgran_elastic.h"

#include "atom.h"
#include "atom_vec_sphgran.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "potential_file_reader.h"
#include "sphgran_elastic.h"
#include "sphgran_kernel.h"
#include "sphgran_material.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace SPHGRAN;

namespace {
// layout of the per-atom scratch arrays; pass 1 updates the first eight in
// pairs of adjacent entries, so the order matters
enum {
  GRAD_XX = 0,
  GRAD_XY,
  GRAD_YX,
  GRAD_YY,
  CORR_XX,
  CORR_XY,
  CORR_YY,
  DRHO,
  COLOUR,
  COLOUR_X,
  COLOUR_Y,
  ART_CORR_XX,    // the artificial stress's correction matrix (momentum corrected)
  ART_CORR_XY,
  ART_CORR_YY,
  DEF_XX,    // lagrangian total only (the updated form's records end here):
             // sum V0_j (u_j - u_i) (x) grad_0 W_ij, u = x - X, row by row
  DEF_XY,
  DEF_YX,
  DEF_YY,
  NGRADIENT
};
static_assert(GRAD_XY == GRAD_XX + 1 && GRAD_YY == GRAD_YX + 1 && CORR_XY == CORR_XX + 1 &&
                  DRHO == CORR_YY + 1 && ART_CORR_XY == ART_CORR_XX + 1 && DEF_XY == DEF_XX + 1 &&
                  DEF_YY == DEF_YX + 1,
              "pass 1 updates these in pairs");
// the columns of fix_reference's array: the reference position and volume,
// 1 once taken, and (gradient quadratic) 1 once fitted and the rows of the fit
enum {
  REF_X = 0,
  REF_Y,
  REF_VOLUME,
  REF_TAKEN,
  REF_FITTED,
  REF_FIT,
  NREFERENCE = REF_FIT + QUADRATIC_FIT
};
constexpr int NGRADIENT_UPDATED = DEF_XX;
static_assert(QUADRATIC_MOMENTS <= NGRADIENT, "the fit's moments are summed in gradient_sums");
const char *const reference_fix_id = "SPHGRAN_REFERENCE";

// two doubles in one SSE register (the vector extension of GCC, Clang and
// Intel's icpx): pass 1 updates its sums two at a time; other compilers get
// the same operations on a plain pair of doubles
#if defined(__GNUC__) && !defined(SPHGRAN_PORTABLE_DOUBLE2)
typedef double double2 __attribute__((vector_size(16)));
#else
struct double2 {
  double x[2];
  double operator[](int k) const { return x[k]; }
  double2 &operator+=(const double2 &b)
  {
    x[0] += b.x[0];
    x[1] += b.x[1];
    return *this;
  }
  double2 &operator-=(const double2 &b)
  {
    x[0] -= b.x[0];
    x[1] -= b.x[1];
    return *this;
  }
};
inline double2 operator+(double2 a, const double2 &b)
{
  return a += b;
}
inline double2 operator-(double2 a, const double2 &b)
{
  return a -= b;
}
inline double2 operator-(const double2 &a)
{
  return {{-a.x[0], -a.x[1]}};
}
inline double2 operator*(double s, const double2 &a)
{
  return {{s * a.x[0], s * a.x[1]}};
}
inline double2 operator*(const double2 &a, double s)
{
  return s * a;
}
inline double2 operator*(const double2 &a, const double2 &b)    // element by element
{
  return {{a.x[0] * b.x[0], a.x[1] * b.x[1]}};
}
#endif
inline double2 load2(const double *p)
{
  double2 v;
  memcpy(&v, p, sizeof(v));
  return v;
}
inline void add2(double *p, double2 v)
{
  const double2 sum = load2(p) + v;
  memcpy(p, &sum, sizeof(sum));
}
// 10 doubles per particle in pass 2, which reads the columns of each tensor
// as pairs: the stress term P (sigma / rho^2 of Eq. 16, or sigma B^-1 of the
// corrected form) and the artificial stress term (R of Eq. 16, or R Bf^-1)
// column by column
enum { P_XX = 0, P_YX, P_XY, P_YY, ART_XX, ART_YX, ART_XY, ART_YY, SOUND, DENSITY, NSTRESS };
static_assert(NSTRESS == 10 && SOUND == 8 && DENSITY == 9, "update the accessors in the header");

// f_ij^n of Eq. 16-17, f_ij = W_ij / W(dp)
inline double artificial_stress_factor(double w, double inv_w_spacing, double exponent,
                                       bool exponent_is_4)
{
  const double f = w * inv_w_spacing;
  if (exponent_is_4) {
    const double f2 = f * f;
    return f2 * f2;
  }
  return pow(f, exponent);
}
// what the pair style's communications carry: pass 1's sums (reverse),
// pass 2's inputs (forward), the drift's velocities (forward) and its XSPH
// sums (reverse), the reference fit (forward), and with hourglass control
// F - I (forward) and the sums A_i (reverse)
enum {
  STAGE_GRADIENTS,
  STAGE_STRESS,
  STAGE_DRIFT_VELOCITY,
  STAGE_XSPH,
  STAGE_REFERENCE,
  STAGE_DEFORMATION,
  STAGE_HOURGLASS
};
// the per-atom record of hourglass control, row by row: F - I (as the
// displacement sums give it, to the strain's own precision), A_i, B0^-1
enum { HG_DISPLACEMENT_GRADIENT = 0, HG_A = 4, HG_INVERSE_CORRECTION = 8, NHOURGLASS = 12 };
constexpr int NFLAGS = 8;     // switches in restart files
constexpr int NVALUES = 6;    // and numbers

const char *const material_keys[] = {"rho0", "c", "S", "Gamma", "G", "E"};
constexpr int NMATERIAL = 6;

double *material_field(Material &m, int index)
{
  double *fields[] = {&m.rho0, &m.c0, &m.S, &m.Gamma, &m.G, &m.E};
  return fields[index];
}
}    // namespace

/* ---------------------------------------------------------------------- */

PairSPHGranElastic::PairSPHGranElastic(LAMMPS *lmp) :
    Pair(lmp), xsph_correction(nullptr), max_signal_speed(0.0), smoothing_length(nullptr),
    spacing(nullptr), nmax(0), gradient_sums(nullptr), gradient_stride(NGRADIENT),
    stress_terms(nullptr), hourglass_terms(nullptr), particles(nullptr), fix_reference(nullptr),
    reference_pairs(-1), reference_natoms(0), comm_stage(STAGE_GRADIENTS), state_dt(0.0),
    colour_flag(0), colour(nullptr), ntypes_plus_one(0)
{
  restartinfo = 1;
  single_enable = 0;
  one_coeff = 0;
  comm_forward = std::max((int) NSTRESS, (int) NREFERENCE);
  comm_reverse = NGRADIENT;
  set_default_settings();
  fit_ready = false;
}

/* ----------------------------------------------------------------------
   the settings' defaults; each pair_style command starts from them (LAMMPS
   calls settings() again on the same instance when the style is repeated)
------------------------------------------------------------------------- */

void PairSPHGranElastic::set_default_settings()
{
  viscosity_flag = 1;
  viscosity_alpha = viscosity_beta = 1.0;
  artificial_stress_flag = 1;
  artificial_stress_epsilon = 0.3;
  artificial_stress_exponent = 4.0;
  xsph_flag = 1;
  xsph_epsilon = 0.5;
  corrected_gradient_flag = 1;
  corrected_momentum_flag = 1;
  artificial_stress_work_flag = 1;
  total_lagrangian_flag = 0;
  quadratic_gradient_flag = 0;
  hourglass_alpha = 0.0;
}

/* ---------------------------------------------------------------------- */

PairSPHGranElastic::~PairSPHGranElastic()
{
  memory->destroy(xsph_correction);
  memory->destroy(gradient_sums);
  memory->destroy(stress_terms);
  memory->destroy(hourglass_terms);
  memory->sfree(particles);
  memory->sfree(colour);
  if (fix_reference && modify->nfix) modify->delete_fix(reference_fix_id);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(smoothing_length);
    memory->destroy(spacing);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHGranElastic::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  ntypes_plus_one = n + 1;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(smoothing_length, n + 1, n + 1, "pair:smoothing_length");
  memory->create(spacing, n + 1, n + 1, "pair:spacing");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = 0;
      smoothing_length[i][j] = spacing[i][j] = 0.0;
    }
  materials.assign(n + 1, Material());
  eos.assign(n + 1, MieGrueneisen());
  kernels.assign((n + 1) * (n + 1), CubicSpline2D());
  inv_w_spacing.assign((n + 1) * (n + 1), 0.0);
}

/* ----------------------------------------------------------------------
   pair_style sphgran/elastic keyword values ...
------------------------------------------------------------------------- */

void PairSPHGranElastic::settings(int narg, char **arg)
{
  set_default_settings();
  int iarg = 0;
  bool momentum_given = false, artificial_stress_given = false, xsph_given = false;
  // a keyword followed by 'off' or by its numbers; returns the words used
  auto switchable = [&](const std::string &key, int &flag, std::initializer_list<double *> values) {
    const int nvalues = (int) values.size();
    if (iarg + 1 < narg && strcmp(arg[iarg + 1], "off") == 0) {
      flag = 0;
      return 2;
    }
    if (iarg + nvalues >= narg)
      error->all(FLERR, "Pair style sphgran/elastic: keyword {} needs 'off' or {} value(s)", key,
                 nvalues);
    flag = 1;
    int k = 1;
    for (double *value : values) *value = utils::numeric(FLERR, arg[iarg + k++], false, lmp);
    return nvalues + 1;
  };

  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "viscosity") {
      iarg += switchable(key, viscosity_flag, {&viscosity_alpha, &viscosity_beta});
      if (viscosity_flag && (viscosity_alpha < 0.0 || viscosity_beta < 0.0))
        error->all(FLERR, "Pair style sphgran/elastic: viscosity alpha and beta must be >= 0");
    } else if (key == "artificial_stress") {
      iarg += switchable(key, artificial_stress_flag,
                         {&artificial_stress_epsilon, &artificial_stress_exponent});
      artificial_stress_given = true;
      if (artificial_stress_flag &&
          (artificial_stress_epsilon <= 0.0 || artificial_stress_exponent <= 0.0))
        error->all(FLERR,
                   "Pair style sphgran/elastic: artificial_stress epsilon and n must be > 0 "
                   "(use 'artificial_stress off' to switch it off)");
    } else if (key == "xsph") {
      iarg += switchable(key, xsph_flag, {&xsph_epsilon});
      xsph_given = true;
      if (xsph_flag && (xsph_epsilon <= 0.0 || xsph_epsilon > 1.0))
        error->all(FLERR,
                   "Pair style sphgran/elastic: xsph epsilon must be in (0, 1] "
                   "(use 'xsph off' to switch it off)");
    } else if (key == "gradient") {
      if (iarg + 1 >= narg ||
          (strcmp(arg[iarg + 1], "corrected") && strcmp(arg[iarg + 1], "plain") &&
           strcmp(arg[iarg + 1], "quadratic")))
        error->all(FLERR,
                   "Pair style sphgran/elastic: gradient must be 'corrected', 'plain' or "
                   "'quadratic'");
      corrected_gradient_flag = strcmp(arg[iarg + 1], "plain") != 0;
      quadratic_gradient_flag = strcmp(arg[iarg + 1], "quadratic") == 0;
      iarg += 2;
    } else if (key == "momentum") {
      if (iarg + 1 >= narg ||
          (strcmp(arg[iarg + 1], "corrected") && strcmp(arg[iarg + 1], "paper")))
        error->all(FLERR, "Pair style sphgran/elastic: momentum must be 'corrected' or 'paper'");
      corrected_momentum_flag = strcmp(arg[iarg + 1], "corrected") == 0;
      momentum_given = true;
      iarg += 2;
    } else if (key == "artificial_stress_work") {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Pair style sphgran/elastic: artificial_stress_work needs yes or no");
      artificial_stress_work_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "lagrangian") {
      if (iarg + 1 >= narg || (strcmp(arg[iarg + 1], "updated") && strcmp(arg[iarg + 1], "total")))
        error->all(FLERR, "Pair style sphgran/elastic: lagrangian must be 'updated' or 'total'");
      total_lagrangian_flag = strcmp(arg[iarg + 1], "total") == 0;
      iarg += 2;
    } else if (key == "hourglass") {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Pair style sphgran/elastic: hourglass needs its alpha (0 is off)");
      hourglass_alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (hourglass_alpha < 0.0)
        error->all(FLERR, "Pair style sphgran/elastic: hourglass alpha must be >= 0 (0 is off)");
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Unknown pair style sphgran/elastic keyword: {} (expected viscosity, "
                 "artificial_stress, xsph, gradient, momentum, artificial_stress_work, "
                 "lagrangian or hourglass)",
                 key);
    }
  }
  if (hourglass_alpha > 0.0 && !total_lagrangian_flag)
    error->all(FLERR,
               "Pair style sphgran/elastic: hourglass compares each pair's length with what "
               "the deformation gradient F predicts, and only the total form has F: it needs "
               "'lagrangian total'");
  if (quadratic_gradient_flag && !total_lagrangian_flag)
    error->all(FLERR,
               "Pair style sphgran/elastic: gradient quadratic fits the reference "
               "configuration: it needs 'lagrangian total'");
  // the total form has no tensile instability to hold back: no artificial
  // stress unless asked for, and then it is an error; nor XSPH, which moves
  // particles off their velocities: the total form reads that as strain
  // (a spinning disk's rim lags and shears, unlike in the updated form,
  // whose strain comes from the velocities alone)
  if (total_lagrangian_flag) {
    if (xsph_given && xsph_flag)
      error->all(FLERR,
                 "Pair style sphgran/elastic: lagrangian total takes no XSPH (it moves particles "
                 "off their velocities, which the total form reads as strain): use 'xsph off' "
                 "or 'lagrangian updated'");
    xsph_flag = 0;
    if (artificial_stress_given && artificial_stress_flag)
      error->all(FLERR,
                 "Pair style sphgran/elastic: lagrangian total takes no artificial stress (its "
                 "kernels do not change, so there is no tensile instability to hold back): "
                 "use 'artificial_stress off' or 'lagrangian updated'");
    artificial_stress_flag = 0;
    if (!corrected_momentum_flag || !corrected_gradient_flag)
      error->all(FLERR,
                 "Pair style sphgran/elastic: lagrangian total is a corrected form: it takes "
                 "neither 'momentum paper' nor 'gradient plain'");
  }
  // the corrected form's angular momentum is exact through B, which only
  // the corrected gradient computes: the plain gradient goes with the
  // paper's form unless the corrected one is asked for
  if (!corrected_gradient_flag && !momentum_given) corrected_momentum_flag = 0;
  if (corrected_momentum_flag && !corrected_gradient_flag)
    error->all(FLERR,
               "Pair style sphgran/elastic: momentum corrected needs gradient corrected "
               "(use 'momentum paper' with 'gradient plain')");
}

/* ----------------------------------------------------------------------
   pair_coeff I J <material-file | inline> key value ...
   keys: h dp (required), rho0 c S Gamma G E (required inline; override a file)
------------------------------------------------------------------------- */

void PairSPHGranElastic::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR,
               "Incorrect args for pair coefficients: pair_coeff I J <material-file|inline> "
               "h <value> dp <value> [rho0 c S Gamma G E <value>]");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  Material material;
  double h = 0.0, dp = 0.0;
  parse_coeff_values(narg, 2, arg, material, h, dp);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      if (i != j) continue;
      materials[i] = material;
      eos[i] = MieGrueneisen(material);
      smoothing_length[i][i] = h;
      spacing[i][i] = dp;
      setflag[i][i] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR,
               "Pair style sphgran/elastic sets a material per atom type: use pair_coeff I I "
               "(or * *); pairs of two types mix h and dp arithmetically");
}

/* ---------------------------------------------------------------------- */

void PairSPHGranElastic::parse_coeff_values(int narg, int iarg, char **arg, Material &material,
                                            double &h, double &dp)
{
  bool have[NMATERIAL] = {false, false, false, false, false, false};
  const std::string source = arg[iarg++];

  if (source != "inline") {
    if (comm->me == 0) {
      try {
        PotentialFileReader reader(lmp, source, "sphgran/elastic material");
        char *line;
        while ((line = reader.next_line(2))) {
          ValueTokenizer values(line);
          const std::string key = values.next_string();
          const double value = values.next_double();
          bool known = false;
          for (int k = 0; k < NMATERIAL; k++)
            if (key == material_keys[k]) {
              *material_field(material, k) = value;
              have[k] = known = true;
            }
          if (!known)
            error->one(FLERR,
                       "Unknown key {} in material file {} (expected rho0, c, S, Gamma, G, E)", key,
                       source);
        }
      } catch (TokenizerException &e) {
        error->one(FLERR, "Error reading material file {}: {}", source, e.what());
      }
    }
    MPI_Bcast(&material, sizeof(Material), MPI_BYTE, 0, world);
    MPI_Bcast(have, NMATERIAL * sizeof(bool), MPI_BYTE, 0, world);
  }

  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "Pair_coeff sphgran/elastic: key {} has no value", key);
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    bool known = false;
    if (key == "h") {
      h = value;
      known = true;
    } else if (key == "dp") {
      dp = value;
      known = true;
    }
    for (int k = 0; k < NMATERIAL; k++)
      if (key == material_keys[k]) {
        *material_field(material, k) = value;
        have[k] = known = true;
      }
    if (!known)
      error->all(FLERR,
                 "Unknown pair_coeff sphgran/elastic key {} (expected h, dp, rho0, c, S, Gamma, "
                 "G, E)",
                 key);
    iarg += 2;
  }

  for (int k = 0; k < NMATERIAL; k++)
    if (!have[k])
      error->all(FLERR,
                 "Pair_coeff sphgran/elastic: material value {} is missing (give it in "
                 "the material file or as '{} <value>')",
                 material_keys[k], material_keys[k]);
  if (h <= 0.0 || dp <= 0.0)
    error->all(FLERR,
               "Pair_coeff sphgran/elastic: smoothing length h and particle spacing dp "
               "must be given and > 0 (the paper uses h = 1.5 dp)");
  // below dp a particle's own kernel value outweighs its neighbours': no
  // colour tells the rim from the inside, and the gradients see one ring
  if (h < dp)
    error->all(FLERR,
               "Pair_coeff sphgran/elastic: h {} is below dp {}: the kernel (support 2h) must "
               "reach well past each particle's neighbours at dp; use h >= dp (the paper uses "
               "h = 1.5 dp)",
               h, dp);
  if (material.rho0 <= 0.0 || material.c0 <= 0.0 || material.G < 0.0 || material.E <= 0.0 ||
      material.Gamma < 0.0 || material.S < 1.0)
    error->all(FLERR,
               "Pair_coeff sphgran/elastic: need rho0 > 0, c > 0, S >= 1, Gamma >= 0, "
               "G >= 0 and E > 0");
}

/* ---------------------------------------------------------------------- */

void PairSPHGranElastic::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Pair style sphgran/elastic is two-dimensional: use 'dimension 2'");
  if (!dynamic_cast<AtomVecSPHGran *>(atom->avec))
    error->all(FLERR, "Pair style sphgran/elastic requires atom_style sphgran");
  if (modify->get_fix_by_style("^sphgran/integrate").empty())
    error->all(FLERR,
               "Pair style sphgran/elastic needs fix sphgran/integrate to move its particles "
               "(it supplies the velocity estimate and the XSPH motion)");
  // the colour sums run only for a run whose fixes ask for them (their
  // init() comes after this one), so an unfixed contact stops them
  colour_flag = 0;

  // every particle must belong to a disk and have a mass
  const int nlocal = atom->nlocal;
  int bad_molecule = 0, bad_mass = 0;
  for (int i = 0; i < nlocal; i++) {
    if (atom->molecule[i] <= 0) bad_molecule++;
    if (atom->rmass[i] <= 0.0) bad_mass++;
  }
  int all_bad[2], bad[2] = {bad_molecule, bad_mass};
  MPI_Allreduce(bad, all_bad, 2, MPI_INT, MPI_SUM, world);
  if (all_bad[0])
    error->all(FLERR,
               "Pair style sphgran/elastic: {} particles have no molecule ID (0); each disk is a "
               "molecule: create disks with 'create_atoms ... mol' or set the IDs with 'set'",
               all_bad[0]);
  if (all_bad[1])
    error->all(FLERR,
               "Pair style sphgran/elastic: {} particles have zero mass; give the molecule "
               "template a Masses section or use 'set ... mass'",
               all_bad[1]);
  check_reference_volumes();

  // pass 1 takes the half-step velocities of ghosts
  comm->ghost_velocity = 1;
  set_reference_density();
  // the updated form's records end before F's sums
  gradient_stride = total_lagrangian_flag ? (int) NGRADIENT : NGRADIENT_UPDATED;
  if (total_lagrangian_flag) capture_reference();
  neighbor->add_request(this);
}

/* ----------------------------------------------------------------------
   lagrangian total: a particle's reference configuration is where it is,
   unwrapped, with volume m / rho, at the start of the first run that
   includes it; restart files carry it (the internal fix STORE/ATOM)
------------------------------------------------------------------------- */

void PairSPHGranElastic::capture_reference()
{
  fix_reference = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(reference_fix_id));
  if (!fix_reference)
    fix_reference = dynamic_cast<FixStoreAtom *>(modify->add_fix(
        fmt::format("{} all STORE/ATOM {} 0 1 1", reference_fix_id, (int) NREFERENCE)));
  fix_reference->restart_reset = 0;
  double **reference = fix_reference->astore;
  bigint taken = 0, all_taken = 0, unfitted = 0, all_unfitted = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (reference[i][REF_FITTED] == 0.0) unfitted++;
    if (reference[i][REF_TAKEN] != 0.0) continue;
    taken++;
    double unwrapped[3];
    domain->unmap(atom->x[i], atom->image[i], unwrapped);
    reference[i][REF_X] = unwrapped[0];
    reference[i][REF_Y] = unwrapped[1];
    reference[i][REF_VOLUME] = atom->rmass[i] / atom->rho[i];
    reference[i][REF_TAKEN] = 1.0;
  }
  // the first build counts the pairs of the reference, again when atoms came
  // or went (atoms moved between runs keep the count, and are checked)
  MPI_Allreduce(&taken, &all_taken, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&unfitted, &all_unfitted, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const bool atoms_changed = all_taken || atom->natoms != reference_natoms;
  if (atoms_changed) reference_pairs = -1;
  // the fits stay as long as the atoms do: fitted again, the moments'
  // sums in another order (a sort) would change them at round-off, which
  // the fit's conditioning amplifies (a run in two parts differed by 1e-10)
  // (a pair style made anew, as by read_restart, keeps the fits it finds)
  const bool atoms_went = reference_natoms > 0 && atom->natoms != reference_natoms;
  fit_ready = !all_taken && !atoms_went && all_unfitted == 0;
  reference_natoms = atom->natoms;
}

/* ----------------------------------------------------------------------
   gradient quadratic: the fit of each particle (quadratic_fit_rows) from
   its reference neighbourhood, at the first evaluation of a run (the
   reference does not change; atoms may have come since the last run); the
   ghosts get it now and at every later build with fix STORE/ATOM's borders
------------------------------------------------------------------------- */

void PairSPHGranElastic::compute_reference_fit()
{
  double **reference = fix_reference->astore;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nclear = newton_pair ? nlocal + atom->nghost : nlocal;
  const int ntp1 = atom->ntypes + 1;
  memset(gradient_sums, 0, sizeof(double) * gradient_stride * nclear);
  // the basis is scaled by each particle's own h
  auto own_inv_h = [&](int type) {
    return kernels[type * ntp1 + type].inv_h;
  };

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = atom->type[i];
    const double inv_h_i = own_inv_h(itype);
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (atom->molecule[j] != atom->molecule[i]) continue;
      const int jtype = atom->type[j];
      const double dx = reference[j][REF_X] - reference[i][REF_X];
      const double dy = reference[j][REF_Y] - reference[i][REF_Y];
      const double rsq = dx * dx + dy * dy;
      if (rsq >= cutsq[itype][jtype]) continue;
      const double w = kernels[itype * ntp1 + jtype].value(sqrt(rsq));
      add_quadratic_moments(gradient_sums + gradient_stride * i,
                            quadratic_basis(dx * inv_h_i, dy * inv_h_i),
                            reference[j][REF_VOLUME] * w);
      if (newton_pair || j < nlocal) {
        const double inv_h_j = own_inv_h(jtype);
        add_quadratic_moments(gradient_sums + gradient_stride * j,
                              quadratic_basis(-dx * inv_h_j, -dy * inv_h_j),
                              reference[i][REF_VOLUME] * w);
      }
    }
  }
  if (newton_pair) {
    comm_stage = STAGE_GRADIENTS;
    comm->reverse_comm(this);
  }
  for (int i = 0; i < nlocal; i++) {
    quadratic_fit_rows(gradient_sums + gradient_stride * i, reference[i] + REF_FIT);
    reference[i][REF_FITTED] = 1.0;
  }
  comm_stage = STAGE_REFERENCE;
  comm->forward_comm(this);
  fit_ready = true;
}

/* ----------------------------------------------------------------------
   lagrangian total: every pair of the reference must stay in the neighbor
   list, which is built from the current positions; lists only change at
   a build, so the count is checked there
------------------------------------------------------------------------- */

void PairSPHGranElastic::check_reference_pairs(bigint found)
{
  bigint all_found = 0;
  MPI_Allreduce(&found, &all_found, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (reference_pairs < 0) reference_pairs = all_found;
  if (all_found != reference_pairs)
    error->all(FLERR,
               "Pair style sphgran/elastic lagrangian total: {} of the {} reference pairs of the "
               "disks are no longer in the neighbor list (a disk was stretched by more than the "
               "neighbor skin): raise the skin with the neighbor command",
               reference_pairs - all_found, reference_pairs);
}

/* ----------------------------------------------------------------------
   two particles of one disk within 1e-6 of the kernel support of each
   other (a doubled create_atoms line; no load gets them there) have no
   direction between them: the kernel gradient is 0/0 or noise. Checked at
   each neighbor build (in the reference configuration with lagrangian
   total); between builds a collapse shows as a runaway instead.
------------------------------------------------------------------------- */

void PairSPHGranElastic::check_coincident_particles()
{
  double **x = atom->x;
  double **reference = total_lagrangian_flag ? fix_reference->astore : nullptr;
  const tagint *molecule = atom->molecule;
  const int *type = atom->type;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double xi = reference ? reference[i][REF_X] : x[i][0];
    const double yi = reference ? reference[i][REF_Y] : x[i][1];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] != molecule[i]) continue;
      const double dx = xi - (reference ? reference[j][REF_X] : x[j][0]);
      const double dy = yi - (reference ? reference[j][REF_Y] : x[j][1]);
      if (dx * dx + dy * dy < 1.0e-12 * cutsq[type[i]][type[j]])
        coincident_particles(i, j, reference != nullptr);
    }
  }
}

void PairSPHGranElastic::coincident_particles(int i, int j, bool reference_positions)
{
  error->one(FLERR,
             "Pair style sphgran/elastic: atoms {} and {} of disk {} sit at the same {}position "
             "({:.6g}, {:.6g}; within 1e-6 of the kernel support); check the create_atoms or "
             "read_data input{}",
             atom->tag[i], atom->tag[j], atom->molecule[i], reference_positions ? "reference " : "",
             atom->x[i][0], atom->x[i][1],
             reference_positions ? " (lagrangian total: the positions of the first run)" : "");
}

/* ----------------------------------------------------------------------
   particles created with rho = 0 start at their material's reference density
------------------------------------------------------------------------- */

void PairSPHGranElastic::set_reference_density()
{
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->rho[i] <= 0.0) atom->rho[i] = materials[atom->type[i]].rho0;
}

/* ----------------------------------------------------------------------
   a particle's volume m / rho0 is its share of its disk's area, about dp^2
   (0.87 dp^2 on a hexagonal lattice, 1.01-1.05 dp^2 on the rings of
   tools/make_disk.py, 0.79 dp^2 for the centre particle of its --volumes
   annulus); masses made for another density (a lead template
   with a steel rho0), or a dp that is not the template's, make every
   colour, volume and packing fraction wrong by their ratio, and the
   boundary detection fails
------------------------------------------------------------------------- */

void PairSPHGranElastic::check_reference_volumes()
{
  constexpr double LOWEST = 0.75, HIGHEST = 1.25;
  // this rank's particle farthest from 1 dp^2 (on a log scale), its ratio and type
  struct {
    double deviation;
    int rank;
  } worst = {0.0, comm->me}, all_worst;
  double message[2] = {1.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    const int type = atom->type[i];
    const double ratio =
        atom->rmass[i] / (materials[type].rho0 * particle_spacing(type) * particle_spacing(type));
    if (std::fabs(std::log(ratio)) > worst.deviation) {
      worst.deviation = std::fabs(std::log(ratio));
      message[0] = ratio;
      message[1] = type;
    }
  }
  // the rank with the worst particle tells the others its ratio and type
  MPI_Allreduce(&worst, &all_worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  MPI_Bcast(message, 2, MPI_DOUBLE, all_worst.rank, world);
  const double ratio = message[0];
  const int type = (int) message[1];
  if (ratio < LOWEST || ratio > HIGHEST)
    error->all(FLERR,
               "Pair style sphgran/elastic: particles of type {} have volumes m / rho0 = {:.4g} "
               "dp^2, outside {}-{} dp^2 (a disk's particles share its area): the molecule "
               "template was made for another density than rho0 {:.6g} or for another spacing "
               "than dp {:.6g}; make it with tools/make_disk.py --rho0 {:.6g}, set the masses "
               "('set type {} mass'), or give pair_coeff the template's dp",
               type, ratio, LOWEST, HIGHEST, materials[type].rho0, particle_spacing(type),
               materials[type].rho0, type);
}

/* ---------------------------------------------------------------------- */

double PairSPHGranElastic::init_one(int i, int j)
{
  if (!setflag[i][i] || !setflag[j][j])
    error->all(FLERR,
               "Pair style sphgran/elastic: no material for atom type {}; add pair_coeff "
               "{} {} <material> h <value> dp <value>",
               setflag[i][i] ? j : i, setflag[i][i] ? j : i, setflag[i][i] ? j : i);
  const double h = 0.5 * (smoothing_length[i][i] + smoothing_length[j][j]);
  const double dp = 0.5 * (spacing[i][i] + spacing[j][j]);
  smoothing_length[i][j] = smoothing_length[j][i] = h;
  spacing[i][j] = spacing[j][i] = dp;

  const int ntp1 = atom->ntypes + 1;
  const CubicSpline2D kernel(h);
  kernels[i * ntp1 + j] = kernels[j * ntp1 + i] = kernel;
  inv_w_spacing[i * ntp1 + j] = inv_w_spacing[j * ntp1 + i] = 1.0 / kernel.value(dp);    // Eq. 17
  return kernel.support();
}

/* ---------------------------------------------------------------------- */

double PairSPHGranElastic::pressure(int i) const
{
  return eos[atom->type[i]].pressure(atom->rho[i], atom->esph[i]);
}

/* ---------------------------------------------------------------------- */

double PairSPHGranElastic::min_smoothing_length() const
{
  double hmin = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    if (setflag[i][i] && (hmin == 0.0 || smoothing_length[i][i] < hmin))
      hmin = smoothing_length[i][i];
  return hmin;
}

/* ---------------------------------------------------------------------- */

void PairSPHGranElastic::grow_scratch()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->destroy(gradient_sums);
  memory->destroy(stress_terms);
  memory->destroy(hourglass_terms);
  memory->destroy(xsph_correction);
  memory->sfree(particles);
  particles = (Particle *) memory->smalloc(sizeof(Particle) * nmax, "sphgran/elastic:particles");
  memory->sfree(colour);
  colour = (Colour *) memory->smalloc(sizeof(Colour) * nmax, "sphgran/elastic:colour");
  memory->create(gradient_sums, nmax * NGRADIENT, "sphgran/elastic:gradient_sums");
  memory->create(stress_terms, nmax * NSTRESS, "sphgran/elastic:stress_terms");
  memory->create(hourglass_terms, nmax * NHOURGLASS, "sphgran/elastic:hourglass_terms");
  memory->create(xsph_correction, nmax, 2, "sphgran/elastic:xsph_correction");
}

/* ----------------------------------------------------------------------
   one SPH step: gradients (pass 1), per-particle constitutive update, forces
   and energy (pass 2); the stress and energy rates go to the atom arrays
------------------------------------------------------------------------- */

void PairSPHGranElastic::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_scratch();
  if (neighbor->ago == 0) check_coincident_particles();

  if (quadratic_gradient_flag) {
    if (!fit_ready) compute_reference_fit();
    compute_gradients<false, true, true>();
  } else if (total_lagrangian_flag)
    compute_gradients<false, true, false>();
  else if (corrected_momentum_flag && artificial_stress_flag)
    compute_gradients<true, false, false>();
  else
    compute_gradients<false, false, false>();
  if (force->newton_pair) {
    comm_stage = STAGE_GRADIENTS;
    comm->reverse_comm(this);
  }
  update_particles();
  if (hourglass_alpha > 0.0) {
    comm_stage = STAGE_DEFORMATION;
    comm->forward_comm(this);
    compute_hourglass();
    if (force->newton_pair) {
      comm_stage = STAGE_HOURGLASS;
      comm->reverse_comm(this);
    }
    add_hourglass_stress();
  }
  comm_stage = STAGE_STRESS;
  comm->forward_comm(this);
  compute_forces(eflag, vflag);

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   pass 1 over pairs of the same disk: continuity (Eq. 7), the velocity
   gradient sums and their correction matrix, the kernel values that the
   drift's XSPH sums read (compute_xsph_correction), the
   artificial stress factors f_ij^n (Eq. 17) that pass 2 reads, and with
   ARTIFICIAL_CORRECTION (momentum corrected) the artificial stress's
   correction matrix Bf_i = sum_j m_j f_ij^n (x_j - x_i) (x) grad_i W_ij
   that makes it couple-free (see compute_pair_forces).
   TOTAL (lagrangian total): the pairs, kernels and volumes are those of the
   reference configuration X: the sums are Fdot and F - I, each times
   B0 = sum_j V0_j (X_j - X_i) (x) grad_0 W_ij; with QUADRATIC (gradient
   quadratic) the weights are the fit's c_ij and c_ji instead, which need
   no B0 (quadratic_gradient_weight)
------------------------------------------------------------------------- */

template <bool ARTIFICIAL_CORRECTION, bool TOTAL, bool QUADRATIC>
void PairSPHGranElastic::compute_gradients()
{
  double **x = atom->x;
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const double *rho = atom->rho;
  const int *type = atom->type;
  const tagint *molecule = atom->molecule;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nclear = newton_pair ? nlocal + atom->nghost : nlocal;
  const int ntp1 = atom->ntypes + 1;
  const double n_exponent = artificial_stress_exponent;
  const bool exponent_is_4 = n_exponent == 4.0;
  double **reference = TOTAL ? fix_reference->astore : nullptr;
  bigint reference_pairs_twice = 0;    // a pair with a ghost counts once per rank without newton

  const int stride = gradient_stride;
  memset(gradient_sums, 0, sizeof(double) * stride * nclear);
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    particles[i] = {x[i][0],  x[i][1], v[i][0],     v[i][1], rmass[i] / rho[i],
                    rmass[i], rho[i],  molecule[i], type[i]};

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // room for every listed pair, so that the loop writes through a local pointer
  bigint listed = 0;
  int most_neighbours = 0;
  for (int ii = 0; ii < inum; ii++) {
    listed += numneigh[ilist[ii]];
    most_neighbours = std::max(most_neighbours, numneigh[ilist[ii]]);
  }
  if ((bigint) pair_j.size() < listed) {
    pair_j.resize(listed + listed / 8);
    pair_w.resize(pair_j.size());
    pair_dw_over_r.resize(pair_j.size());
    pair_stress_factor.resize(pair_j.size());
  }
  if (hourglass_alpha > 0.0 && pair_hourglass.size() < pair_j.size())
    pair_hourglass.resize(pair_j.size());
  if (QUADRATIC && (bigint) pair_fit_weights.size() < 4 * (bigint) pair_j.size())
    pair_fit_weights.resize(4 * pair_j.size());
  first_pair.resize(inum + 1);
  stage.resize(most_neighbours);
  int *j_out = pair_j.data();
  double *w_out = pair_w.data(), *dw_out = pair_dw_over_r.data();
  double *fn_out = pair_stress_factor.data();
  double *fit_out = QUADRATIC ? pair_fit_weights.data() : nullptr;
  double *stage_rsq = stage.r_squared.data(), *stage_inv_h = stage.inv_h.data();
  double *stage_alpha = stage.alpha_d.data();
  double *stage_inv_ws = stage.inv_w_spacing.data();
  int npairs = 0;

  for (int ii = 0; ii < inum; ii++) {
    first_pair[ii] = npairs;
    const int i = ilist[ii];
    const Particle &pi = particles[i];
    const double xi = pi.x, yi = pi.y, vxi = pi.vx, vyi = pi.vy;
    const double mi = pi.mass, vol_i = TOTAL ? reference[i][REF_VOLUME] : pi.volume;
    // the kernel's geometry: the current positions, or the reference ones
    const double kxi = TOTAL ? reference[i][REF_X] : xi, kyi = TOTAL ? reference[i][REF_Y] : yi;
    const double *fit_rows_i = QUADRATIC ? reference[i] + REF_FIT : nullptr;
    const double fit_inv_h_i = QUADRATIC ? kernels[pi.type * ntp1 + pi.type].inv_h : 0.0;
    const int itype = pi.type;
    const tagint moli = pi.molecule;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    // the pairs of the same disk within the support
    int n = 0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const Particle &pj = particles[j];
      if (pj.molecule != moli) continue;
      const int jtype = pj.type;
      const double dx = kxi - (TOTAL ? reference[j][REF_X] : pj.x);
      const double dy = kyi - (TOTAL ? reference[j][REF_Y] : pj.y);
      const double rsq = dx * dx + dy * dy;
      if (rsq >= cutsq[itype][jtype]) continue;
      if (TOTAL) reference_pairs_twice += (j < nlocal || newton_pair) ? 2 : 1;
      const int pair_index = itype * ntp1 + jtype;
      j_out[npairs + n] = j;
      stage_rsq[n] = rsq;
      stage_inv_h[n] = kernels[pair_index].inv_h;
      stage_alpha[n] = kernels[pair_index].alpha_d;
      stage_inv_ws[n] = inv_w_spacing[pair_index];
      n++;
    }
    double *w_i = w_out + npairs, *dw_i = dw_out + npairs, *fn_i = fn_out + npairs;
    const int *j_i = j_out + npairs;
    evaluate_pairs(n, stage_rsq, stage_inv_h, stage_alpha, w_i, dw_i);
    if (artificial_stress_flag)
      for (int p = 0; p < n; p++)
        fn_i[p] = artificial_stress_factor(w_i[p], stage_inv_ws[p], n_exponent, exponent_is_4);

    // i's sums stay in registers (the j updates below could alias them in
    // memory), two at a time: (v_j - v_i)_x grad W, (v_j - v_i)_y grad W,
    // (x_j - x_i)_x grad W, ((x_j - x_i)_y grad_y W, v_ij . grad W)
    const double2 position_i = {xi, yi}, velocity_i = {vxi, vyi};
    const double2 kernel_position_i = {kxi, kyi};
    const double2 volume_mass_i = {vol_i, mi};
    double2 grad_x_i = {0.0, 0.0}, grad_y_i = grad_x_i, corr_x_i = grad_x_i;
    double2 corr_yy_drho_i = grad_x_i;
    double2 art_corr_x_i = grad_x_i;    // Bf_i: (xx, xy), and yy
    double art_corr_yy_i = 0.0;
    double2 def_x_i = grad_x_i, def_y_i = grad_x_i;    // F's sums (TOTAL)
    for (int p = 0; p < n; p++) {
      const int j = j_i[p];
      const Particle &pj = particles[j];
      const double dw_over_r = dw_i[p];
      const double2 d = position_i - load2(&pj.x);
      const double2 dv = velocity_i - load2(&pj.vx);
      // the kernel's separation, and V_j (V0_j) and m_j
      const double2 dk = TOTAL ? kernel_position_i - load2(reference[j]) : d;
      const double2 volume_mass_j = TOTAL ? double2{reference[j][REF_VOLUME], pj.mass}
                                          : load2(&pj.volume);
      // grad_i W_ij; with QUADRATIC, i's weight c_ij, and j's -c_ji
      double2 g = dw_over_r * dk, g_j = g;
      if (QUADRATIC) {
        const double w_p = w_i[p];
        const double *rows_j = reference[j] + REF_FIT;
        quadratic_gradient_weight(fit_rows_i, -dk[0] * fit_inv_h_i, -dk[1] * fit_inv_h_i,
                                  w_p * fit_inv_h_i, g[0], g[1]);
        const double inv_h_j = kernels[pj.type * ntp1 + pj.type].inv_h;
        double cx, cy;
        quadratic_gradient_weight(rows_j, dk[0] * inv_h_j, dk[1] * inv_h_j, w_p * inv_h_j, cx, cy);
        g_j = double2{-cx, -cy};
        // pass 2 reads them back
        double *weights = fit_out + 4 * (npairs + p);
        memcpy(weights, &g, sizeof(g));
        memcpy(weights + 2, &g_j, sizeof(g_j));
      }
      const double v_dot_grad = dv[0] * g[0] + dv[1] * g[1];

      // (v_j - v_i) (x) grad_i W and (x_j - x_i) (x) grad_i W, the same for both sides
      const double2 grad_x = -dv[0] * g, grad_y = -dv[1] * g, corr_x = -dk[0] * g;
      const double2 corr_yy_drho = {-dk[1] * g[1], v_dot_grad};
      const double2 grad_x_j = QUADRATIC ? -dv[0] * g_j : grad_x;
      const double2 grad_y_j = QUADRATIC ? -dv[1] * g_j : grad_y;

      grad_x_i += volume_mass_j[0] * grad_x;
      grad_y_i += volume_mass_j[0] * grad_y;
      if (!QUADRATIC) {
        corr_x_i += volume_mass_j[0] * corr_x;
        corr_yy_drho_i += volume_mass_j * corr_yy_drho;
      }
      // F - I from the displacements u = x - X, (u_j - u_i) (x) grad_0 W: its
      // terms are as small as the strain, so the order of the sums (which a
      // sort or a rank count changes) perturbs J far less than sums of O(1)
      const double2 du = d - dk;
      const double2 def_x = -du[0] * g, def_y = -du[1] * g;
      const double2 def_x_j = QUADRATIC ? -du[0] * g_j : def_x;
      const double2 def_y_j = QUADRATIC ? -du[1] * g_j : def_y;
      if (TOTAL) {
        def_x_i += volume_mass_j[0] * def_x;
        def_y_i += volume_mass_j[0] * def_y;
      }
      // (x_j - x_i) (x) grad_i W = -(dW/dr / r) d (x) d, the same seen from j
      const double art_c = ARTIFICIAL_CORRECTION ? -fn_i[p] * dw_over_r : 0.0;
      if (ARTIFICIAL_CORRECTION) {
        art_corr_x_i += (volume_mass_j[1] * art_c * d[0]) * d;
        art_corr_yy_i += volume_mass_j[1] * art_c * d[1] * d[1];
      }

      if (newton_pair || j < nlocal) {
        double *sj = gradient_sums + stride * j;
        add2(sj + GRAD_XX, vol_i * grad_x_j);
        add2(sj + GRAD_YX, vol_i * grad_y_j);
        if (!QUADRATIC) {
          add2(sj + CORR_XX, vol_i * corr_x);
          add2(sj + CORR_YY, volume_mass_i * corr_yy_drho);
        }
        if (ARTIFICIAL_CORRECTION) {
          add2(sj + ART_CORR_XX, (mi * art_c * d[0]) * d);
          sj[ART_CORR_YY] += mi * art_c * d[1] * d[1];
        }
        if (TOTAL) {
          add2(sj + DEF_XX, vol_i * def_x_j);
          add2(sj + DEF_YX, vol_i * def_y_j);
        }
      }
    }
    double *sums_i = gradient_sums + stride * i;
    add2(sums_i + GRAD_XX, grad_x_i);
    add2(sums_i + GRAD_YX, grad_y_i);
    add2(sums_i + CORR_XX, corr_x_i);
    add2(sums_i + CORR_YY, corr_yy_drho_i);
    if (ARTIFICIAL_CORRECTION) {
      add2(sums_i + ART_CORR_XX, art_corr_x_i);
      sums_i[ART_CORR_YY] += art_corr_yy_i;
    }
    if (TOTAL) {
      add2(sums_i + DEF_XX, def_x_i);
      add2(sums_i + DEF_YX, def_y_i);
    }
    npairs += n;
  }
  first_pair[inum] = npairs;
  if (TOTAL && neighbor->ago == 0) check_reference_pairs(reference_pairs_twice / 2);
  if (colour_flag) compute_colour();
}

void PairSPHGranElastic::PairStage::resize(int n)
{
  if ((int) r_squared.size() >= n) return;
  for (auto *column : {&r_squared, &inv_h, &alpha_d, &inv_w_spacing, &v_dot_x, &h,
                       &mean_sound_speed, &mean_density, &viscosity})
    column->resize(n);
}

/* ----------------------------------------------------------------------
   colour function (Eq. 37) and its gradient (Eq. 39) from the pairs of
   pass 1; a loop of its own keeps pass 1's sums in registers
------------------------------------------------------------------------- */

void PairSPHGranElastic::compute_colour()
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int inum = list->inum;
  const int *ilist = list->ilist;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const Particle &pi = particles[i];
    double value = 0.0, gradient_x = 0.0, gradient_y = 0.0;
    for (int p = first_pair[ii]; p < first_pair[ii + 1]; p++) {
      const int j = pair_j[p];
      const Particle &pj = particles[j];
      const double w = pair_w[p], dw_over_r = pair_dw_over_r[p];
      const double gx = dw_over_r * (pi.x - pj.x), gy = dw_over_r * (pi.y - pj.y);
      value += pj.volume * w;
      gradient_x += pj.volume * gx;
      gradient_y += pj.volume * gy;
      if (newton_pair || j < nlocal) {
        double *sj = gradient_sums + gradient_stride * j;
        sj[COLOUR] += pi.volume * w;
        sj[COLOUR_X] -= pi.volume * gx;
        sj[COLOUR_Y] -= pi.volume * gy;
      }
    }
    double *si = gradient_sums + gradient_stride * i;
    si[COLOUR] += value;
    si[COLOUR_X] += gradient_x;
    si[COLOUR_Y] += gradient_y;
  }
}

/* ----------------------------------------------------------------------
   XSPH (Eq. 26) for the drift of fix sphgran/integrate, from the velocities
   the drift adds it to (owned atoms kicked, ghosts communicated) and the
   pairs and kernel values of the last evaluation (the positions have not
   moved since), with the densities that evaluation ended with:
     dv_i = epsilon sum_j m_j 2 W_ij / (rho_i + rho_j) (v_j - v_i).
   The weights are symmetric and both sides see the same velocities, so
   sum_i m_i dv_i = 0 and sum_i m_i dv_i x v_i = 0 pair by pair: the drift
   keeps both momenta exact (taken from the velocities of the last
   evaluation, it turned a spinning disk's angular momentum by 2e-6 in
   10,000 steps).
------------------------------------------------------------------------- */

void PairSPHGranElastic::compute_xsph_correction()
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nclear = newton_pair ? nlocal + atom->nghost : nlocal;
  if (nclear) memset(&xsph_correction[0][0], 0, sizeof(double) * 2 * nclear);
  if (!xsph_flag) return;

  comm_stage = STAGE_DRIFT_VELOCITY;
  comm->forward_comm(this);
  double **v = atom->v;
  // a local copy: the stores below could alias the member
  const double two_epsilon = 2.0 * xsph_epsilon;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double rho_i = stress_terms[NSTRESS * i + DENSITY], mi = particles[i].mass;
    const double2 velocity_i = load2(v[i]);
    double2 sum_i = {0.0, 0.0};
    for (int p = first_pair[ii]; p < first_pair[ii + 1]; p++) {
      const int j = pair_j[p];
      const double weight = two_epsilon * pair_w[p] / (rho_i + stress_terms[NSTRESS * j + DENSITY]);
      const double2 dv = load2(v[j]) - velocity_i;
      sum_i += (particles[j].mass * weight) * dv;
      if (newton_pair || j < nlocal) add2(xsph_correction[j], -(mi * weight) * dv);
    }
    add2(xsph_correction[i], sum_i);
  }
  if (newton_pair) {
    comm_stage = STAGE_XSPH;
    comm->reverse_comm(this);
  }
}

/* ----------------------------------------------------------------------
   per particle: velocity gradient, Jaumann rate (Eq. 5-6), EOS (Eq. 27-32),
   total stress (Eq. 4) and artificial stress (Eq. 18-25)
------------------------------------------------------------------------- */

void PairSPHGranElastic::update_particles()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  double *rho = atom->rho;
  double *esph = atom->esph;
  double *drho = atom->drho;
  const auto *avec = static_cast<AtomVecSPHGran *>(atom->avec);    // checked in init()
  double **stress = avec->stress_array();
  double **stress_rate = avec->stress_rate_array();
  double **reference = total_lagrangian_flag ? fix_reference->astore : nullptr;
  double fastest_squared = 0.0;

  for (int i = 0; i < nlocal; i++) {
    double *si = gradient_sums + gradient_stride * i;
    double *ti = stress_terms + NSTRESS * i;
    const Material &mat = materials[type[i]];

    Tensor2 velocity_gradient;
    velocity_gradient << si[GRAD_XX], si[GRAD_XY], si[GRAD_YX], si[GRAD_YY];
    // L = (sum V_j (v_j - v_i) (x) grad W) B^-1 is exact for linear velocity
    // fields, so rigid rotation gives no strain rate even at the surface;
    // a B too ill-conditioned to invert (a particle nearly alone) keeps
    // the plain sums; the quadratic fit's weights are corrected already
    Tensor2 inverse_correction = Tensor2::Identity();
    if (corrected_gradient_flag && !quadratic_gradient_flag) {
      Tensor2 correction;
      correction << si[CORR_XX], si[CORR_XY], si[CORR_XY], si[CORR_YY];
      if (correction.determinant() > 1.0e-6) inverse_correction = correction.inverse();
      velocity_gradient = velocity_gradient * inverse_correction;
    }
    // lagrangian total: the sums were Fdot and F - I (times B0); the density
    // follows from J = det F, rho = m / (J V0)
    Tensor2 deformation_gradient = Tensor2::Identity();
    Tensor2 displacement_gradient = Tensor2::Zero();
    if (total_lagrangian_flag) {
      Tensor2 displacement_sums;
      displacement_sums << si[DEF_XX], si[DEF_XY], si[DEF_YX], si[DEF_YY];
      displacement_gradient = displacement_sums * inverse_correction;
      deformation_gradient += displacement_gradient;
      const double jacobian = deformation_gradient.determinant();
      if (!(jacobian > 0.0))
        error->one(FLERR,
                   "Pair style sphgran/elastic lagrangian total: particle {} has turned inside "
                   "out (det F = {}); reduce the time step or the loading",
                   atom->tag[i], jacobian);
      velocity_gradient =
          midstep_velocity_gradient(deformation_gradient, velocity_gradient, state_dt);
      const double current_density = atom->rmass[i] / (jacobian * reference[i][REF_VOLUME]);
      // (an evaluation without a step takes the density of the configuration
      // as it is: atoms moved between runs)
      if (state_dt == 0.0) rho[i] = current_density;
      si[DRHO] = state_dt > 0.0 ? (current_density - rho[i]) / state_dt : 0.0;
    }

    double *s = stress[i];
    Tensor2 deviatoric;
    deviatoric << s[AtomVecSPHGran::XX], s[AtomVecSPHGran::XY], s[AtomVecSPHGran::XY],
        s[AtomVecSPHGran::YY];
    const Tensor2 rate = jaumann_stress_rate(deviatoric, velocity_gradient, mat.G);
    stress_rate[i][AtomVecSPHGran::XX] = rate(0, 0);
    stress_rate[i][AtomVecSPHGran::YY] = rate(1, 1);
    stress_rate[i][AtomVecSPHGran::XY] = rate(0, 1);
    // continuity: Eq. 7's sum, or -rho tr L with the corrected form's operator
    drho[i] = (corrected_momentum_flag && !total_lagrangian_flag)
        ? -rho[i] * velocity_gradient.trace()
        : si[DRHO];
    if (colour_flag) {
      // the colour function includes the particle itself (Eq. 37)
      const int self = type[i] * (atom->ntypes + 1) + type[i];
      colour[i].value = si[COLOUR] + particles[i].volume * kernels[self].value(0.0);
      colour[i].gradient_x = si[COLOUR_X];
      colour[i].gradient_y = si[COLOUR_Y];
    }
    if (state_dt > 0.0 && corrected_momentum_flag) {
      // energy of the corrected form, de/dt = sigma : L / rho, advanced with
      // rho and s by the same L and the midpoint of their update: the
      // internal energy then books the work the step's stress update stores
      // (a rate from the velocity estimate, like Eq. 15's, drifts: the
      // vibrating disk gained 15% over 31 periods)
      const MieGrueneisen &state = eos[type[i]];
      const double rho_new = rho[i] + state_dt * drho[i];
      // the end-of-step pressure at the start-of-step energy (explicit; the
      // Grueneisen term is a small part of p)
      const double mean_pressure =
          0.5 * (state.pressure(rho[i], esph[i]) + state.pressure(rho_new, esph[i]));
      const Tensor2 mean_deviatoric = deviatoric + (0.5 * state_dt) * rate;
      esph[i] += state_dt * stress_power(mean_pressure, mean_deviatoric, velocity_gradient) /
          (0.5 * (rho[i] + rho_new));
    }
    if (state_dt > 0.0) {
      rho[i] += state_dt * drho[i];
      s[AtomVecSPHGran::XX] += state_dt * rate(0, 0);
      s[AtomVecSPHGran::YY] += state_dt * rate(1, 1);
      s[AtomVecSPHGran::XY] += state_dt * rate(0, 1);
      deviatoric << s[AtomVecSPHGran::XX], s[AtomVecSPHGran::XY], s[AtomVecSPHGran::XY],
          s[AtomVecSPHGran::YY];
    }

    const MieGrueneisen &state = eos[type[i]];
    double pressure, sound2;
    state.state(rho[i], esph[i], pressure, sound2);
    const Tensor2 sigma =
        total_stress(pressure, deviatoric(0, 0), deviatoric(1, 1), deviatoric(0, 1));
    if (hourglass_alpha > 0.0) {
      double *hi = hourglass_terms + NHOURGLASS * i;
      for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
          hi[HG_DISPLACEMENT_GRADIENT + 2 * a + b] = displacement_gradient(a, b);
          hi[HG_INVERSE_CORRECTION + 2 * a + b] = inverse_correction(a, b);
        }
    }
    // the stress term of the momentum equation, column by column
    Tensor2 stress_term;
    if (total_lagrangian_flag)
      stress_term = first_piola_term(sigma, deformation_gradient, inverse_correction);
    else if (corrected_momentum_flag)
      stress_term = sigma * inverse_correction;
    else
      stress_term = sigma * (1.0 / (rho[i] * rho[i]));
    ti[P_XX] = stress_term(0, 0);
    ti[P_YX] = stress_term(1, 0);
    ti[P_XY] = stress_term(0, 1);
    ti[P_YY] = stress_term(1, 1);
    Tensor2 art = Tensor2::Zero();
    if (artificial_stress_flag) {
      art = artificial_stress(sigma, rho[i], artificial_stress_epsilon);
      if (corrected_momentum_flag) {
        // R Bf^-1 with Bf scaled to trace 2 (the identity on a full, regular
        // neighbourhood, where this is Eq. 16's R)
        Tensor2 correction;
        correction << si[ART_CORR_XX], si[ART_CORR_XY], si[ART_CORR_XY], si[ART_CORR_YY];
        const double trace = correction.trace();
        if (trace > 0.0) {
          correction *= 2.0 / trace;
          if (correction.determinant() > 1.0e-6) art = art * correction.inverse();
        }
      }
    }
    ti[ART_XX] = art(0, 0);
    ti[ART_YX] = art(1, 0);
    ti[ART_XY] = art(0, 1);
    ti[ART_YY] = art(1, 1);
    ti[SOUND] = sqrt(sound2);
    ti[DENSITY] = rho[i];
    fastest_squared = std::max(fastest_squared, signal_speed_squared(sound2, mat.G, rho[i]));
  }
  if (hourglass_alpha > 0.0) fastest_squared *= hourglass_signal_factor_squared(hourglass_alpha);
  max_signal_speed = sqrt(fastest_squared);
}

/* ----------------------------------------------------------------------
   hourglass control (lagrangian total; sphgran_elastic.h): per pair of
   pass 1, delta_ij and delta_ji from F_i - I, F_j - I (ghosts' forwarded)
   and the pair's displacement; A_i and A_j summed (ghosts' returned to their owners),
   the central part k_ij (delta_ij + delta_ji) kept for pass 2, the energy
   tallied
------------------------------------------------------------------------- */

void PairSPHGranElastic::compute_hourglass()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  double **reference = fix_reference->astore;
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < 4; c++) hourglass_terms[NHOURGLASS * i + HG_A + c] = 0.0;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const Particle &pi = particles[i];
    double *hi = hourglass_terms + NHOURGLASS * i;
    const Tensor2 displacement_i = Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(
        hi + HG_DISPLACEMENT_GRADIENT);
    const double shear_i = materials[pi.type].G, volume_i = reference[i][REF_VOLUME];
    const double kxi = reference[i][REF_X], kyi = reference[i][REF_Y];
    Tensor2 sums_i = Tensor2::Zero();
    for (int p = first_pair[ii]; p < first_pair[ii + 1]; p++) {
      const int j = pair_j[p];
      const Particle &pj = particles[j];
      double *hj = hourglass_terms + NHOURGLASS * j;
      const Tensor2 displacement_j = Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(
          hj + HG_DISPLACEMENT_GRADIENT);
      // X_j - X_i, its length, and u_j - u_i (as pass 1 forms it: the
      // discrepancy is a difference of small terms, not of squared lengths)
      const double dX = reference[j][REF_X] - kxi, dY = reference[j][REF_Y] - kyi;
      const double inverse_reference = 1.0 / std::sqrt(dX * dX + dY * dY);
      const double du_x = (pj.x - pi.x) - dX, du_y = (pj.y - pi.y) - dY;
      const double stiffness = hourglass_pair_stiffness(
          hourglass_alpha, 0.5 * (shear_i + materials[pj.type].G), volume_i,
          reference[j][REF_VOLUME], pair_w[p], inverse_reference);
      // y_ji (x) X_ji = (F_j (X_j - X_i)) (x) (X_j - X_i): both sides take +X_ij
      Eigen::Vector2d predicted_i, predicted_j;
      const double delta_i =
          hourglass_discrepancy(displacement_i, dX, dY, du_x, du_y, inverse_reference, predicted_i);
      const double delta_j =
          hourglass_discrepancy(displacement_j, dX, dY, du_x, du_y, inverse_reference, predicted_j);
      const double scale = stiffness * inverse_reference;
      // pass 2's central force per unit separation
      pair_hourglass[p] = scale * (delta_i + delta_j);
      const Eigen::Vector2d separation(dX, dY);
      sums_i += (scale * delta_i) * predicted_i * separation.transpose();
      if (newton_pair || j < nlocal) {
        const Tensor2 term = (scale * delta_j) * predicted_j * separation.transpose();
        hj[HG_A + 0] += term(0, 0);
        hj[HG_A + 1] += term(0, 1);
        hj[HG_A + 2] += term(1, 0);
        hj[HG_A + 3] += term(1, 1);
      }
      if (eflag_either)
        ev_tally(i, j, nlocal, newton_pair,
                 0.5 * stiffness * (delta_i * delta_i + delta_j * delta_j), 0.0, 0.0, 0.0, 0.0,
                 0.0);
    }
    hi[HG_A + 0] += sums_i(0, 0);
    hi[HG_A + 1] += sums_i(0, 1);
    hi[HG_A + 2] += sums_i(1, 0);
    hi[HG_A + 3] += sums_i(1, 1);
  }
}

/* ----------------------------------------------------------------------
   hourglass control's term through F: dE/dF_i = -A_i, a first Piola stress
   -A_i / V0_i, added to the momentum term P_i B0_i^-1 of update_particles
------------------------------------------------------------------------- */

void PairSPHGranElastic::add_hourglass_stress()
{
  double **reference = fix_reference->astore;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *hi = hourglass_terms + NHOURGLASS * i;
    const Tensor2 sums = Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(hi + HG_A);
    const Tensor2 inverse_correction =
        Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(hi + HG_INVERSE_CORRECTION);
    const Tensor2 term = sums * inverse_correction * (-1.0 / reference[i][REF_VOLUME]);
    double *ti = stress_terms + NSTRESS * i;
    ti[P_XX] += term(0, 0);
    ti[P_YX] += term(1, 0);
    ti[P_XY] += term(0, 1);
    ti[P_YY] += term(1, 1);
  }
}

/* ----------------------------------------------------------------------
   pass 2 over pairs of the same disk: momentum with artificial viscosity
   and artificial stress, energy
------------------------------------------------------------------------- */

void PairSPHGranElastic::compute_forces(int /*eflag*/, int /*vflag*/)
{
  // pass 2 reads the velocity estimate from the packed records
  double **vest = atom->vest;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) {
    particles[i].vx = vest[i][0];
    particles[i].vy = vest[i][1];
  }
  if (quadratic_gradient_flag)
    compute_pair_forces<true, true, true>();
  else if (total_lagrangian_flag)
    compute_pair_forces<true, true, false>();
  else if (corrected_momentum_flag)
    compute_pair_forces<true, false, false>();
  else
    compute_pair_forces<false, false, false>();
}

/* ----------------------------------------------------------------------
   CORRECTED false, the paper's Eq. 15-16:
     f_ij = m_i m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I
                     + (R_i + R_j) f_ij^n) grad_i W_ij,
     m_i de_i = -1/2 (v_i - v_j) . f_ij per pair and side, R's part only
     with artificial_stress_work yes (Eq. 15 leaves it out).
   CORRECTED true, Bonet & Lok (1999), with P_i = sigma_i B_i^-1 and
   Q_i = R_i Bf_i^-1 (Bf scaled to trace 2):
     f_ij = V_i V_j (P_i + P_j) grad_i W_ij - m_i m_j Pi_ij grad_i W_ij
            + m_i m_j f_ij^n (Q_i + Q_j) grad_i W_ij,
     m_i de_i = half the work of the viscosity and (when booked) of the
     artificial stress per pair and side; the stress's own sigma : L / rho
     is booked with the state update (update_particles).
   sum_j V_j (x_j - x_i) (x) B_i^-1 grad_i W_ij = I and
   sum_j m_j f_ij^n (x_j - x_i) (x) Bf_i^-1 grad_i W_ij = (tr Bf_i / 2) I,
   so with sigma and R symmetric neither term exerts a couple; the
   viscosity is central.
   TOTAL (lagrangian total), the same in the reference configuration:
     f_ij = V0_i V0_j (T_i + T_j) grad_0 W_ij - m_i m_j Pi_ij (dW0/dr / r0) (x_i - x_j),
   T = J sigma F^-T B0^-1 (first_piola_term); the viscosity keeps the
   reference kernel's magnitude and the current direction, so it stays
   central. QUADRATIC (gradient quadratic): T = P, and the stress's force is
   V0_i V0_j (P_i c_ij - P_j c_ji) with the fit's weights.
------------------------------------------------------------------------- */

template <bool CORRECTED, bool TOTAL, bool QUADRATIC> void PairSPHGranElastic::compute_pair_forces()
{
  double **f = atom->f;
  double *desph = atom->desph;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool book_artificial_work = artificial_stress_work_flag;
  double **reference = TOTAL ? fix_reference->astore : nullptr;
  const bool hourglass = hourglass_alpha > 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist;

  // pass 1 staged the largest neighbour count
  double *stage_v_dot_x = stage.v_dot_x.data(), *stage_rsq = stage.r_squared.data();
  double *stage_h = stage.h.data(), *stage_sound = stage.mean_sound_speed.data();
  double *stage_density = stage.mean_density.data(), *stage_viscosity = stage.viscosity.data();

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double *ti = stress_terms + NSTRESS * i;
    const Particle &pi = particles[i];
    const double xi = pi.x, yi = pi.y, vxi = pi.vx, vyi = pi.vy, mi = pi.mass;
    const double vol_i = TOTAL ? reference[i][REF_VOLUME] : pi.volume;
    const double2 position_i = {xi, yi}, velocity_i = {vxi, vyi};
    const double2 kernel_position_i = TOTAL ? load2(reference[i]) : position_i;
    const double *fit_weights_i = QUADRATIC ? pair_fit_weights.data() + 4 * first_pair[ii]
                                            : nullptr;
    // columns of P_i and of R_i
    const double2 stress_x_i = load2(ti + P_XX), stress_y_i = load2(ti + P_XY);
    const double2 art_x_i = load2(ti + ART_XX), art_y_i = load2(ti + ART_XY);
    double2 force_i = {0.0, 0.0};
    double dei = 0.0;
    const int itype = pi.type;
    const int *j_i = pair_j.data() + first_pair[ii];
    const double *fn_i = pair_stress_factor.data() + first_pair[ii];
    const double *dw_i = pair_dw_over_r.data() + first_pair[ii];
    const double *hourglass_i = hourglass ? pair_hourglass.data() + first_pair[ii] : nullptr;
    const int n = first_pair[ii + 1] - first_pair[ii];

    if (viscosity_flag) {
      for (int p = 0; p < n; p++) {
        const Particle &pj = particles[j_i[p]];
        const double *tj = stress_terms + NSTRESS * j_i[p];
        const double dx = xi - pj.x, dy = yi - pj.y;
        stage_v_dot_x[p] = (vxi - pj.vx) * dx + (vyi - pj.vy) * dy;
        stage_rsq[p] = dx * dx + dy * dy;
        stage_h[p] = kernels[itype * ntypes_plus_one + pj.type].h;
        stage_sound[p] = 0.5 * (ti[SOUND] + tj[SOUND]);
        stage_density[p] = 0.5 * (ti[DENSITY] + tj[DENSITY]);
      }
      artificial_viscosity_pairs(n, stage_v_dot_x, stage_rsq, stage_h, stage_sound, stage_density,
                                 viscosity_alpha, viscosity_beta, stage_viscosity);
    }

    for (int p = 0; p < n; p++) {
      const int j = j_i[p];
      const Particle &pj = particles[j];
      const double2 d = position_i - load2(&pj.x);
      const double2 dv = velocity_i - load2(&pj.vx);
      const double2 g = dw_i[p] * d;    // grad_i W_ij
      const double *tj = stress_terms + NSTRESS * j;
      const double mj = pj.mass;
      const double viscosity = viscosity_flag ? stage_viscosity[p] : 0.0;
      const double fn = artificial_stress_flag ? fn_i[p] : 0.0;

      if (CORRECTED) {
        const double2 dk = TOTAL ? kernel_position_i - load2(reference[j]) : d;
        const double vol_j = TOTAL ? reference[j][REF_VOLUME] : pj.volume;
        double2 p_g;
        if (QUADRATIC) {
          // P_i c_ij - P_j c_ji, with pass 1's c_ij and -c_ji
          const double2 c_i = load2(fit_weights_i + 4 * p), c_j = load2(fit_weights_i + 4 * p + 2);
          p_g = stress_x_i * c_i[0] + stress_y_i * c_i[1] + load2(tj + P_XX) * c_j[0] +
              load2(tj + P_XY) * c_j[1];
        } else {
          const double2 g_stress = TOTAL ? dw_i[p] * dk : g;
          p_g = (stress_x_i + load2(tj + P_XX)) * g_stress[0] +
              (stress_y_i + load2(tj + P_XY)) * g_stress[1];
        }
        const double2 art_g =
            (art_x_i + load2(tj + ART_XX)) * g[0] + (art_y_i + load2(tj + ART_XY)) * g[1];
        const double masses = mi * mj;
        const double2 viscous = (-masses * viscosity) * g;
        const double2 artificial = (masses * fn) * art_g;
        double2 force = (vol_i * vol_j) * p_g + viscous + artificial;
        // hourglass control's central part, -k_ij (delta_ij + delta_ji) (x_i - x_j) / r
        if (TOTAL && hourglass) force -= hourglass_i[p] * d;
        const double2 booked = book_artificial_work ? viscous + artificial : viscous;
        const double booked_work = dv[0] * booked[0] + dv[1] * booked[1];
        force_i += force;
        dei -= 0.5 * booked_work / mi;
        if (newton_pair || j < nlocal) {
          add2(f[j], -force);
          desph[j] -= 0.5 * booked_work / mj;
        }
        if (evflag)
          ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, force[0], force[1], 0.0, d[0], d[1],
                       0.0);
      } else {
        // columns of A = sigma_i / rho_i^2 + sigma_j / rho_j^2 - Pi_ij I   (Eq. 11)
        double2 column_x = stress_x_i + load2(tj + P_XX);
        double2 column_y = stress_y_i + load2(tj + P_XY);
        if (viscosity_flag) {
          const double2 viscosity_x = {viscosity, 0.0}, viscosity_y = {0.0, viscosity};
          column_x -= viscosity_x;
          column_y -= viscosity_y;
        }
        // artificial stress (R_i + R_j) f_ij^n, Eq. 16-17; its work is
        // Eq. 15's only when booked
        double2 a_g = column_x * g[0] + column_y * g[1];
        if (artificial_stress_flag) {
          column_x += (art_x_i + load2(tj + ART_XX)) * fn;
          column_y += (art_y_i + load2(tj + ART_XY)) * fn;
          if (book_artificial_work) a_g = column_x * g[0] + column_y * g[1];
        }
        // energy, Eq. 15: -1/2 m_j (A : (v_ij (x) grad_i W))
        const double work = dv[0] * a_g[0] + dv[1] * a_g[1];
        const double2 force = (mi * mj) * (column_x * g[0] + column_y * g[1]);
        force_i += force;
        dei -= 0.5 * mj * work;
        if (newton_pair || j < nlocal) {
          add2(f[j], -force);
          desph[j] -= 0.5 * mi * work;
        }
        if (evflag)
          ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, force[0], force[1], 0.0, d[0], d[1],
                       0.0);
      }
    }
    add2(f[i], force_i);
    desph[i] += dei;
  }
}

/* ----------------------------------------------------------------------
   accessors for the contact styles (pair_sphgran_elastic.h)
------------------------------------------------------------------------- */

const Material &PairSPHGranElastic::material(int type) const
{
  return materials[type];
}

const CubicSpline2D &PairSPHGranElastic::kernel(int itype, int jtype) const
{
  return kernels[itype * ntypes_plus_one + jtype];
}

const CubicSpline2D *PairSPHGranElastic::kernel_table() const
{
  return kernels.data();
}

SurfaceMaterial PairSPHGranElastic::surface_material(int i) const
{
  const int type = particles[i].type;
  return {density(i), sound_speed(i), volume(i), materials[type].E, particle_spacing(type), type};
}

SurfaceMaterial PairSPHGranElastic::surface_material(int a, int b, double t) const
{
  const int type = particles[a].type;
  return {(1.0 - t) * density(a) + t * density(b),
          (1.0 - t) * sound_speed(a) + t * sound_speed(b),
          (1.0 - t) * volume(a) + t * volume(b),
          materials[type].E,
          particle_spacing(type),
          type};
}

/* ---------------------------------------------------------------------- */

// the per-atom record that the current communication stage carries
PairSPHGranElastic::CommRecord PairSPHGranElastic::comm_record() const
{
  switch (comm_stage) {
    case STAGE_GRADIENTS:
      return {gradient_sums, gradient_stride, gradient_stride};
    case STAGE_STRESS:
      return {stress_terms, NSTRESS, NSTRESS};
    case STAGE_DRIFT_VELOCITY:
      return {atom->v ? &atom->v[0][0] : nullptr, 3, 2};
    case STAGE_REFERENCE:
      return {fix_reference->astore ? &fix_reference->astore[0][0] : nullptr, NREFERENCE,
              NREFERENCE};
    case STAGE_DEFORMATION:
      return {hourglass_terms + HG_DISPLACEMENT_GRADIENT, NHOURGLASS, 4};
    case STAGE_HOURGLASS:
      return {hourglass_terms + HG_A, NHOURGLASS, 4};
    default:
      return {xsph_correction ? &xsph_correction[0][0] : nullptr, 2, 2};
  }
}

int PairSPHGranElastic::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                          int * /*pbc*/)
{
  const CommRecord record = comm_record();
  int m = 0;
  for (int k = 0; k < n; k++) {
    const double *t = record.base + (bigint) record.stride * list_[k];
    for (int c = 0; c < record.length; c++) buf[m++] = t[c];
  }
  return m;
}

void PairSPHGranElastic::unpack_forward_comm(int n, int first, double *buf)
{
  const CommRecord record = comm_record();
  int m = 0;
  for (int i = first; i < first + n; i++) {
    double *t = record.base + (bigint) record.stride * i;
    for (int c = 0; c < record.length; c++) t[c] = buf[m++];
  }
}

int PairSPHGranElastic::pack_reverse_comm(int n, int first, double *buf)
{
  const CommRecord record = comm_record();
  int m = 0;
  for (int i = first; i < first + n; i++) {
    const double *s = record.base + (bigint) record.stride * i;
    for (int c = 0; c < record.length; c++) buf[m++] = s[c];
  }
  return m;
}

void PairSPHGranElastic::unpack_reverse_comm(int n, int *list_, double *buf)
{
  const CommRecord record = comm_record();
  int m = 0;
  for (int k = 0; k < n; k++) {
    double *s = record.base + (bigint) record.stride * list_[k];
    for (int c = 0; c < record.length; c++) s[c] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHGranElastic::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (!setflag[i][i]) continue;
    fwrite(&materials[i], sizeof(Material), 1, fp);
    fwrite(&smoothing_length[i][i], sizeof(double), 1, fp);
    fwrite(&spacing[i][i], sizeof(double), 1, fp);
  }
}

void PairSPHGranElastic::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (me == 0) utils::sfread(FLERR, &setflag[i][i], sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&setflag[i][i], 1, MPI_INT, 0, world);
    if (!setflag[i][i]) continue;
    if (me == 0) {
      utils::sfread(FLERR, &materials[i], sizeof(Material), 1, fp, nullptr, error);
      utils::sfread(FLERR, &smoothing_length[i][i], sizeof(double), 1, fp, nullptr, error);
      utils::sfread(FLERR, &spacing[i][i], sizeof(double), 1, fp, nullptr, error);
    }
    MPI_Bcast(&materials[i], sizeof(Material), MPI_BYTE, 0, world);
    MPI_Bcast(&smoothing_length[i][i], 1, MPI_DOUBLE, 0, world);
    MPI_Bcast(&spacing[i][i], 1, MPI_DOUBLE, 0, world);
    eos[i] = MieGrueneisen(materials[i]);
  }
}

void PairSPHGranElastic::write_restart_settings(FILE *fp)
{
  const int flags[NFLAGS] = {
      viscosity_flag,          artificial_stress_flag,  xsph_flag,
      corrected_gradient_flag, corrected_momentum_flag, artificial_stress_work_flag,
      total_lagrangian_flag,   quadratic_gradient_flag};
  const double values[NVALUES] = {
      viscosity_alpha, viscosity_beta, artificial_stress_epsilon, artificial_stress_exponent,
      xsph_epsilon,    hourglass_alpha};
  fwrite(flags, sizeof(int), NFLAGS, fp);
  fwrite(values, sizeof(double), NVALUES, fp);
}

void PairSPHGranElastic::read_restart_settings(FILE *fp)
{
  int flags[NFLAGS];
  double values[NVALUES];
  if (comm->me == 0) {
    utils::sfread(FLERR, flags, sizeof(int), NFLAGS, fp, nullptr, error);
    utils::sfread(FLERR, values, sizeof(double), NVALUES, fp, nullptr, error);
  }
  MPI_Bcast(flags, NFLAGS, MPI_INT, 0, world);
  MPI_Bcast(values, NVALUES, MPI_DOUBLE, 0, world);
  viscosity_flag = flags[0];
  artificial_stress_flag = flags[1];
  xsph_flag = flags[2];
  corrected_gradient_flag = flags[3];
  corrected_momentum_flag = flags[4];
  artificial_stress_work_flag = flags[5];
  total_lagrangian_flag = flags[6];
  quadratic_gradient_flag = flags[7];
  viscosity_alpha = values[0];
  viscosity_beta = values[1];
  artificial_stress_epsilon = values[2];
  artificial_stress_exponent = values[3];
  xsph_epsilon = values[4];
  hourglass_alpha = values[5];
}

/* ---------------------------------------------------------------------- */

void *PairSPHGranElastic::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "smoothing_length") == 0) return (void *) smoothing_length;
  if (strcmp(name, "spacing") == 0) return (void *) spacing;
  return nullptr;
}

double PairSPHGranElastic::memory_usage()
{
  return (double) nmax *
      ((NGRADIENT + NSTRESS + NHOURGLASS + 2) * sizeof(double) + sizeof(Particle) +
       sizeof(Colour)) +
      (double) pair_j.capacity() * (sizeof(int) + 2 * sizeof(double)) +
      (double) pair_hourglass.capacity() * sizeof(double) +
      (double) first_pair.capacity() * sizeof(int);
}
