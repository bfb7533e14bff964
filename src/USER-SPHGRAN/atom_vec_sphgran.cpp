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

#include "atom_vec_sphgran.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "memory.h"

#include <cstring>

using namespace LAMMPS_NS;

static constexpr int NTENSOR = 3;    // xx, yy, xy of a symmetric 2D tensor

/* ---------------------------------------------------------------------- */

AtomVecSPHGran::AtomVecSPHGran(LAMMPS *lmp) : AtomVec(lmp)
{
  // atom->avec is set while atom_style hybrid creates its sub-styles, whose
  // grow() it does not forward (the tensors would keep a stale size)
  if (atom->avec)
    error->all(FLERR,
               "Atom style sphgran cannot be part of atom_style hybrid: use atom_style sphgran "
               "alone (fix property/atom adds per-atom values to it)");
  molecular = Atom::ATOMIC;
  mass_type = PER_ATOM;
  forceclearflag = 1;

  atom->molecule_flag = 1;
  atom->rmass_flag = 1;
  atom->rho_flag = 1;
  atom->esph_flag = 1;
  atom->vest_flag = 1;
  bonus_flag = 1;    // the two tensors below travel through the bonus hooks

  // clang-format off
  fields_grow = {"molecule", "rmass", "rho", "drho", "esph", "desph", "vest"};
  fields_copy = {"molecule", "rmass", "rho", "drho", "esph", "desph", "vest"};
  fields_comm = {"rho", "vest"};
  fields_comm_vel = {"rho", "vest"};
  fields_reverse = {"desph"};
  fields_border = {"molecule", "rmass", "rho", "vest"};
  fields_border_vel = {"molecule", "rmass", "rho", "vest"};
  fields_exchange = {"molecule", "rmass", "rho", "drho", "esph", "desph", "vest"};
  fields_restart = {"molecule", "rmass", "rho", "drho", "esph", "desph", "vest"};
  fields_create = {"molecule", "rmass", "rho", "drho", "esph", "desph", "vest"};
  fields_data_atom = {"id", "type", "molecule", "rmass", "rho", "x"};
  fields_data_vel = {"id", "v"};
  // clang-format on

  setup_fields();

  stress_index = tensor_array(STRESS);
  stress_rate_index = tensor_array(STRESS_RATE);
}

/* ----------------------------------------------------------------------
   the custom array NAME of NTENSOR columns, created once (a second
   atom_style command finds it)
------------------------------------------------------------------------- */

int AtomVecSPHGran::tensor_array(const char *name)
{
  int flag, cols;
  int index = atom->find_custom(name, flag, cols);
  if (index >= 0 && (flag != 1 || cols != NTENSOR))
    error->all(FLERR, "Atom style sphgran: a per-atom property '{}' exists with another shape",
               name);
  if (index < 0) index = atom->add_custom(name, 1, NTENSOR, 0);
  return index;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHGran::init()
{
  AtomVec::init();
  if (domain->dimension != 2)
    error->all(
        FLERR,
        "Atom style sphgran is two-dimensional: put 'dimension 2' before the box is created");
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHGran::grow_pointers()
{
  rho = atom->rho;
  drho = atom->drho;
  esph = atom->esph;
  desph = atom->desph;
  v = atom->v;
  vest = atom->vest;
  for (const int index : {stress_index, stress_rate_index})
    memory->grow(atom->darray[index], nmax, NTENSOR, "atom:darray");
  deviatoric_stress = atom->darray[stress_index];
  deviatoric_stress_rate = atom->darray[stress_rate_index];
}

/* ---------------------------------------------------------------------- */

double **AtomVecSPHGran::stress_array() const
{
  return atom->darray[stress_index];
}

double **AtomVecSPHGran::stress_rate_array() const
{
  return atom->darray[stress_rate_index];
}

/* ----------------------------------------------------------------------
   the two tensors of atom I, packed and unpacked
------------------------------------------------------------------------- */

int AtomVecSPHGran::pack_tensors(int i, double *buf)
{
  for (int c = 0; c < NTENSOR; c++) {
    buf[c] = deviatoric_stress[i][c];
    buf[NTENSOR + c] = deviatoric_stress_rate[i][c];
  }
  return 2 * NTENSOR;
}

int AtomVecSPHGran::unpack_tensors(int i, const double *buf)
{
  for (int c = 0; c < NTENSOR; c++) {
    deviatoric_stress[i][c] = buf[c];
    deviatoric_stress_rate[i][c] = buf[NTENSOR + c];
  }
  return 2 * NTENSOR;
}

void AtomVecSPHGran::copy_bonus(int i, int j, int /*delflag*/)
{
  for (int c = 0; c < NTENSOR; c++) {
    deviatoric_stress[j][c] = deviatoric_stress[i][c];
    deviatoric_stress_rate[j][c] = deviatoric_stress_rate[i][c];
  }
}

int AtomVecSPHGran::pack_exchange_bonus(int i, double *buf)
{
  return pack_tensors(i, buf);
}

int AtomVecSPHGran::unpack_exchange_bonus(int ilocal, double *buf)
{
  return unpack_tensors(ilocal, buf);
}

int AtomVecSPHGran::size_restart_bonus()
{
  return 2 * NTENSOR * atom->nlocal;
}

int AtomVecSPHGran::pack_restart_bonus(int i, double *buf)
{
  return pack_tensors(i, buf);
}

int AtomVecSPHGran::unpack_restart_bonus(int ilocal, double *buf)
{
  return unpack_tensors(ilocal, buf);
}

double AtomVecSPHGran::memory_usage_bonus()
{
  return 2.0 * NTENSOR * nmax * sizeof(double);
}

/* ----------------------------------------------------------------------
   clear the rates that pair styles accumulate, starting at atom N
------------------------------------------------------------------------- */

void AtomVecSPHGran::force_clear(int n, size_t nbytes)
{
  memset(&desph[n], 0, nbytes);
}

/* ----------------------------------------------------------------------
   a new particle is unstressed; rho = 0 marks "not set yet": the pair style
   puts such particles at the reference density of their material
------------------------------------------------------------------------- */

void AtomVecSPHGran::create_atom_post(int ilocal)
{
  rho[ilocal] = 0.0;
  vest[ilocal][0] = vest[ilocal][1] = vest[ilocal][2] = 0.0;
  for (int c = 0; c < NTENSOR; c++)
    deviatoric_stress[ilocal][c] = deviatoric_stress_rate[ilocal][c] = 0.0;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPHGran::data_atom_post(int ilocal)
{
  if (atom->rmass[ilocal] <= 0.0) error->one(FLERR, "Invalid mass in Atoms section of data file");
  vest[ilocal][0] = v[ilocal][0];
  vest[ilocal][1] = v[ilocal][1];
  vest[ilocal][2] = v[ilocal][2];
  // a data file carries neither e nor the stress: they start from zero,
  // as for a created particle (AtomVec::data_atom leaves them unset)
  esph[ilocal] = desph[ilocal] = drho[ilocal] = 0.0;
  for (int c = 0; c < NTENSOR; c++)
    deviatoric_stress[ilocal][c] = deviatoric_stress_rate[ilocal][c] = 0.0;
}

/* ----------------------------------------------------------------------
   names for compute property/atom
------------------------------------------------------------------------- */

int AtomVecSPHGran::property_atom(const std::string &name)
{
  static const char *const names[] = {"rho", "drho", "esph", "desph", "sxx", "syy", "sxy"};
  for (int i = 0; i < 7; ++i)
    if (name == names[i]) return i;
  return -1;
}

void AtomVecSPHGran::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  for (int i = 0, n = 0; i < nlocal; i++, n += nvalues) {
    if (!(mask[i] & groupbit)) {
      buf[n] = 0.0;
      continue;
    }
    switch (index) {
      case 0:
        buf[n] = rho[i];
        break;
      case 1:
        buf[n] = drho[i];
        break;
      case 2:
        buf[n] = esph[i];
        break;
      case 3:
        buf[n] = desph[i];
        break;
      default:
        buf[n] = deviatoric_stress[i][index - 4];
        break;
    }
  }
}
