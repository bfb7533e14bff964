// Helpers for tests that drive LAMMPS through its C++ API.
#ifndef SPHGRAN_TEST_H
#define SPHGRAN_TEST_H

#include "atom.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

namespace sphgran_test {

inline std::string source_dir()
{
    return SPHGRAN_SOURCE_DIR;
}

// a number for RecordProperty, in full precision
inline std::string as_text(double value)
{
    char buf[32];
    snprintf(buf, sizeof(buf), "%.6g", value);
    return buf;
}

// A LAMMPS instance on a communicator, silent unless SPHGRAN_TEST_VERBOSE is set.
class Lammps {
public:
    explicit Lammps(MPI_Comm comm = MPI_COMM_WORLD)
    {
        const bool verbose            = getenv("SPHGRAN_TEST_VERBOSE") != nullptr;
        std::vector<std::string> args = {"test", "-log", "none", "-nocite"};
        if (!verbose) args.insert(args.end(), {"-screen", "none"});
        std::vector<char *> argv;
        for (auto &a : args)
            argv.push_back(a.data());
        lmp = new LAMMPS_NS::LAMMPS((int)argv.size(), argv.data(), comm);
    }
    ~Lammps() { delete lmp; }
    Lammps(const Lammps &)            = delete;
    Lammps &operator=(const Lammps &) = delete;

    void cmd(const std::string &line) { lmp->input->one(line); }
    void cmds(const std::vector<std::string> &lines)
    {
        for (const auto &l : lines)
            cmd(l);
    }
    double equal(const std::string &expression)
    {
        cmd("variable sphgran_test_tmp equal " + expression);
        return lmp->input->variable->compute_equal("v_sphgran_test_tmp");
    }

    // per-atom values by atom ID (1..natoms), the same on every rank
    enum Field { X, Y, VX, VY, RHO, ESPH, SXX, SYY, SXY, MASS, FX, FY };
    std::vector<double> gather(Field field)
    {
        const auto natoms = (int)lmp->atom->natoms;
        std::vector<double> local(natoms, 0.0), all(natoms, 0.0);
        auto *atom    = lmp->atom;
        auto **stress = static_cast<double **>(atom->extract("d2_sphgran_stress"));
        for (int i = 0; i < atom->nlocal; i++) {
            double value = 0.0;
            switch (field) {
                case X:
                    value = atom->x[i][0];
                    break;
                case Y:
                    value = atom->x[i][1];
                    break;
                case VX:
                    value = atom->v[i][0];
                    break;
                case VY:
                    value = atom->v[i][1];
                    break;
                case RHO:
                    value = atom->rho[i];
                    break;
                case ESPH:
                    value = atom->esph[i];
                    break;
                case SXX:
                    value = stress[i][0];
                    break;
                case SYY:
                    value = stress[i][1];
                    break;
                case SXY:
                    value = stress[i][2];
                    break;
                case MASS:
                    value = atom->rmass[i];
                    break;
                case FX:
                    value = atom->f[i][0];
                    break;
                case FY:
                    value = atom->f[i][1];
                    break;
            }
            local[atom->tag[i] - 1] = value;
        }
        MPI_Allreduce(local.data(), all.data(), natoms, MPI_DOUBLE, MPI_SUM, lmp->world);
        return all;
    }

    LAMMPS_NS::LAMMPS *lmp;
};

// per-atom fields by atom ID, for comparing runs
using State = std::vector<std::vector<double>>;

inline State state_of(Lammps &lmp, const std::vector<Lammps::Field> &fields)
{
    State s;
    for (auto f : fields)
        s.push_back(lmp.gather(f));
    return s;
}

// largest difference of each field, relative to that field's largest magnitude
inline double relative_difference(const State &a, const State &b)
{
    double worst = 0.0;
    for (size_t f = 0; f < a.size(); f++) {
        double scale = 0.0, diff = 0.0;
        for (size_t i = 0; i < a[f].size(); i++) {
            scale = std::max(scale, std::fabs(a[f][i]));
            diff  = std::max(diff, std::fabs(a[f][i] - b[f][i]));
        }
        if (scale > 0.0) worst = std::max(worst, diff / scale);
    }
    return worst;
}

// a run continued from a restart file against the same run uninterrupted:
// the same state to round-off; removes the restart file
inline void expect_restart_continues(const State &continued, const State &restarted,
                                     const std::string &file, const std::string &label = "")
{
    const double diff = relative_difference(continued, restarted);
    EXPECT_LT(diff, 1e-12) << label;
    ::testing::Test::RecordProperty("restart_relative_difference" + label, as_text(diff));
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me == 0) std::remove(file.c_str());
}

// the root's state to every rank (the other ranks' fields are resized)
inline void broadcast(State &s, int root)
{
    for (auto &field : s) {
        int n = (int)field.size();
        MPI_Bcast(&n, 1, MPI_INT, root, MPI_COMM_WORLD);
        field.resize(n);
        MPI_Bcast(field.data(), n, MPI_DOUBLE, root, MPI_COMM_WORLD);
    }
}

// K, the outer ring of a ring disk of N = 1 + 3K(K+1) particles (6K on it)
inline int outer_ring(int particles)
{
    int k = 0;
    while (1 + 3 * k * (k + 1) < particles)
        k++;
    return k;
}

// dp of such a disk of radius R
inline double ring_spacing(int particles, double radius)
{
    return radius / (outer_ring(particles) + 0.5);
}

// A box with lead disks of the paper's radius made of `particles` SPH particles.
inline std::vector<std::string> disk_scene(int particles, const std::string &pair_options,
                                           double half_box = 0.02)
{
    const double dp       = ring_spacing(particles, 3.026e-3);
    const std::string box = std::to_string(half_box);
    return {"units si",
            "dimension 2",
            "boundary f f p",
            "atom_style sphgran",
            "region box block -" + box + " " + box + " -" + box + " " + box + " -1e-3 1e-3",
            "create_box 1 box",
            "molecule disk " + source_dir() + "/examples/disks/disk" + std::to_string(particles) +
                ".mol",
            "pair_style sphgran/elastic " + pair_options,
            "pair_coeff 1 1 " + source_dir() + "/potentials/lead.sphgran h " +
                std::to_string(1.5 * dp) + " dp " + std::to_string(dp),
            "neighbor " + std::to_string(0.3 * dp) + " bin",
            "timestep 1e-7"};
}

// Expect the last command to stop with a LAMMPS ERROR whose text matches the pattern.
inline void expect_error(const std::vector<std::string> &setup, const std::string &bad,
                         const std::string &pattern)
{
    Lammps lammps;
    lammps.cmds(setup);
    try {
        lammps.cmd(bad);
        ADD_FAILURE() << "no error from: " << bad;
    } catch (LAMMPS_NS::LAMMPSException &e) {
        EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern)))
            << "error text: " << e.what() << "\nexpected to match: " << pattern;
    }
}

} // namespace sphgran_test

#endif
