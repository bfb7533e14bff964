// 1 rank against 2 ranks, and restart against an uninterrupted run.
// Run under mpirun -np 2: rank 0 also runs the serial reference alone.
#include "sphgran_test.h"

#include "force.h"

#include <cmath>
#include <cstdio>

using namespace sphgran_test;

namespace {

// three vibrating, spinning disks; the middle one straddles x = 0, the
// boundary between the two ranks' subdomains
std::vector<std::string> three_disks(const std::string &pair_options = "")
{
    auto scene = disk_scene(61, pair_options);
    scene.insert(scene.end(),
                 {"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "create_atoms 0 single -0.01 0.004 0 mol disk 2 rotate 0 0 0 1",
                  "create_atoms 0 single 0.011 -0.003 0 mol disk 3 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "variable vx atom 0.4*x/0.003-200*y+0.3",
                  "variable vy atom -0.2*y/0.003+200*x", "velocity all set v_vx v_vy NULL"});
    return scene;
}

// every field the SPH state has
State state_of(Lammps &lmp)
{
    return state_of(lmp, {Lammps::X, Lammps::Y, Lammps::VX, Lammps::VY, Lammps::RHO, Lammps::ESPH,
                          Lammps::SXX, Lammps::SYY, Lammps::SXY});
}

} // namespace

TEST(Parallel, OneRankAndTwoRanksAgree)
{
    int me, nprocs;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";

    // the updated form (the default) and lagrangian total, whose reference
    // positions, volumes and fits reach the ghosts through fix STORE/ATOM;
    // with hourglass control, F goes to the ghosts and A_i comes back
    for (const std::string options : {"", "lagrangian total", "lagrangian total gradient quadratic",
                                      "lagrangian total hourglass 5"}) {
        State serial(9);
        if (me == 0) {
            Lammps lmp(MPI_COMM_SELF);
            lmp.cmds(three_disks(options));
            lmp.cmd("run 100");
            serial = state_of(lmp);
        }
        broadcast(serial, 0);

        Lammps lmp(MPI_COMM_WORLD);
        auto scene = three_disks(options);
        scene.insert(scene.begin() + 4, "processors 2 1 1");
        lmp.cmds(scene);
        lmp.cmd("run 100");
        // both ranks own particles of the middle disk
        int owned = lmp.lmp->atom->nlocal, least;
        MPI_Allreduce(&owned, &least, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
        EXPECT_GT(least, 61);
        const double diff = relative_difference(serial, state_of(lmp));
        // measured 8e-12 (updated), 3.9e-12 (total), 6.6e-11 (quadratic,
        // the order-sensitive one: see the restart test below)
        EXPECT_LT(diff, 1e-10) << options;
        ::testing::Test::RecordProperty("one_vs_two_ranks_relative_difference_" +
                                            std::to_string(options.size()),
                                        as_text(diff));
    }
}

// A run continued from a restart file, or by a second run command, matches
// the same run done at once (the restart file carries the last step's
// forces and vest, which a setup would not reproduce).
namespace {

void expect_restart_continues_with(const std::string &pair_options)
{
    // one file per rank count: ctest runs this test on 1 and on 2 ranks at once
    int nprocs;
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    const std::string file = "sphgran_restart_test." + std::to_string(nprocs) + ".*.bin";
    State at_once, in_two_runs, restarted;
    {
        Lammps lmp;
        lmp.cmds(three_disks(pair_options));
        lmp.cmds({"restart 50 " + file, "run 100"});
        at_once = state_of(lmp);
    }
    {
        Lammps lmp;
        lmp.cmds(three_disks(pair_options));
        lmp.cmds({"run 50", "run 50"});
        in_two_runs = state_of(lmp);
    }
    const std::string at_50 = "sphgran_restart_test." + std::to_string(nprocs) + ".50.bin";
    {
        Lammps lmp;
        lmp.cmds({"read_restart " + at_50, "neighbor 2e-4 bin", "fix int all sphgran/integrate",
                  "run 50"});
        restarted = state_of(lmp);
    }
    // a setup rebuilds the neighbour lists and sorts the atoms: sums in
    // another order, round-off apart. gradient quadratic is more sensitive
    // to that order: 8e-12 on 2 ranks where the linear correction gives
    // 1.2e-13 and the updated form 5.5e-14 (1 rank: 4e-14 for all three);
    // part of it is its weights, which alternate in sign, so that F's sums
    // cancel 3.2 to 1 where the linear correction's do not (1.0, at the
    // 61-particle disk's worst particle); the rest is not explained
    const bool quadratic  = pair_options.find("quadratic") != std::string::npos;
    const double two_runs = relative_difference(at_once, in_two_runs);
    EXPECT_LT(two_runs, quadratic ? 3e-11 : 1e-12);
    ::testing::Test::RecordProperty(
        "two_runs_relative_difference_" + std::to_string(pair_options.size()), as_text(two_runs));
    expect_restart_continues(at_once, restarted, at_50);
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me == 0)
        std::remove(("sphgran_restart_test." + std::to_string(nprocs) + ".100.bin").c_str());
}

} // namespace

// lagrangian total as well: the reference positions and volumes travel in
// the restart file (fix STORE/ATOM), and the pair style takes them back;
// gradient quadratic fits them again at the restarted run's setup
TEST(Restart, ContinuesAsIfNotStopped)
{
    for (const std::string options : {"", "lagrangian total", "lagrangian total gradient quadratic",
                                      "lagrangian total hourglass 5"}) {
        SCOPED_TRACE(options);
        expect_restart_continues_with(options);
    }
}

// A run after the velocities were set anew starts from them: its setup's
// force evaluation sees vest = v; a run that continues keeps the last
// step's vest (the predicted velocity, not v).
TEST(Restart, NewVelocitiesStartAfresh)
{
    auto vest_is_v = [](Lammps &lmp) {
        const auto *atom = lmp.lmp->atom;
        int same         = 1, all;
        for (int i = 0; i < atom->nlocal; i++)
            if (atom->vest[i][0] != atom->v[i][0] || atom->vest[i][1] != atom->v[i][1]) same = 0;
        MPI_Allreduce(&same, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
        return all == 1;
    };
    int nprocs;
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    const std::string file = "sphgran_new_velocities." + std::to_string(nprocs) + ".bin";
    State in_session;
    {
        Lammps lmp;
        lmp.cmds(three_disks());
        lmp.cmds({"run 50", "run 0"});
        EXPECT_FALSE(vest_is_v(lmp));
        lmp.cmds({"velocity all set 0.5 0.0 0.0", "run 0"});
        EXPECT_TRUE(vest_is_v(lmp));
        // a file written after new velocities, before a run, starts afresh too:
        // the run read from it is the run that follows the write
        lmp.cmds({"run 20", "velocity all set -0.5 0.0 0.0", "write_restart " + file, "run 30"});
        in_session = state_of(lmp);
    }
    Lammps lmp;
    lmp.cmds(
        {"read_restart " + file, "neighbor 2e-4 bin", "fix int all sphgran/integrate", "run 0"});
    EXPECT_TRUE(vest_is_v(lmp));
    lmp.cmd("run 30");
    expect_restart_continues(in_session, state_of(lmp), file);
}

// The pair style's newton off branch (ghost pairs computed on both sides,
// no reverse communication of the gradient sums) gives the same run as
// newton on: the three disks, the third pressed into the first (overlap
// 0.1 dp) and held there by the colour law with rim points, 100 steps; the
// sums run in another order, so round-off apart. The updated form, and the
// total form with hourglass control (its sums A_i without reverse
// communication as well).
namespace {

void expect_newton_off_and_on_agree(const std::string &pair_options)
{
    const double radius = 3.026e-3, dp = ring_spacing(61, radius);
    State result[2];
    for (int off = 0; off < 2; off++) {
        Lammps lmp;
        auto scene = three_disks(pair_options);
        scene.insert(scene.begin(), off ? "newton off" : "newton on");
        for (auto &command : scene)
            if (command.find("mol disk 3") != std::string::npos)
                command = "create_atoms 0 single " + std::to_string(2.0 * radius - 0.1 * dp) +
                          " 0 0 mol disk 3 rotate 0 0 0 1";
        scene.insert(scene.end(), "fix contact all sphgran/contact normal colour rim_points 2");
        lmp.cmds(scene);
        lmp.cmd("run 100");
        EXPECT_EQ(lmp.lmp->force->newton_pair, off ? 0 : 1);
        EXPECT_GT(lmp.equal("f_contact[1]"), 0.0); // the comparison covers contact
        result[off] = state_of(lmp);
    }
    const double diff = relative_difference(result[0], result[1]);
    // hourglass control's delta is a difference of two terms as large as
    // the strain (the pair's displacement and what F predicts of it), so a
    // change of the sums' order at round-off moves it by round-off times
    // the strain over delta: on 2 ranks 1.7e-12 (the total form without it
    // 2.9e-13, the updated form 1e-15; 1 rank: 0 for all), as the 1 against
    // 2 ranks test above measures 4.5e-11 with it and 3.9e-12 without
    const bool hourglass = pair_options.find("hourglass") != std::string::npos;
    EXPECT_LT(diff, hourglass ? 1e-11 : 1e-12);
    ::testing::Test::RecordProperty("newton_off_vs_on_relative_difference_" +
                                        std::to_string(pair_options.size()),
                                    as_text(diff));
}

} // namespace

TEST(Newton, OffAndOnAgree)
{
    for (const std::string options : {"", "lagrangian total hourglass 5"}) {
        SCOPED_TRACE(options);
        expect_newton_off_and_on_agree(options);
    }
}
