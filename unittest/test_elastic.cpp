// Elastic SPH bodies against known solutions (issue: elastic SPH disks).
#include "sphgran_test.h"

#include "atom.h"
#include "compute.h"
#include "library.h"
#include "modify.h"

#include <algorithm>
#include <cmath>

using namespace sphgran_test;

namespace {

constexpr double RADIUS = 3.026e-3;
constexpr double RHO0   = 11340.0;
// the plane-strain P-wave speed of lead in this scheme: c^2 + 4 G / (3 rho0)
const double P_WAVE_SPEED = std::sqrt(1190.0 * 1190.0 + 4.0 * 5.6e9 / (3.0 * RHO0));

struct Momenta {
    double px, py, lz;
};

Momenta momenta(Lammps &lmp)
{
    const auto x = lmp.gather(Lammps::X), y = lmp.gather(Lammps::Y);
    const auto vx = lmp.gather(Lammps::VX), vy = lmp.gather(Lammps::VY);
    const auto mass = lmp.gather(Lammps::MASS);
    Momenta m{0.0, 0.0, 0.0};
    for (size_t i = 0; i < x.size(); i++) {
        m.px += mass[i] * vx[i];
        m.py += mass[i] * vy[i];
        m.lz += mass[i] * (x[i] * vy[i] - y[i] * vx[i]);
    }
    return m;
}

double max_abs(const std::vector<double> &a)
{
    double m = 0.0;
    for (double v : a)
        m = std::max(m, std::fabs(v));
    return m;
}

} // namespace

// A free disk in rigid translation and spin: momenta are conserved, and the
// stress stays at the level of the centripetal load rho (omega R)^2 R / R.
TEST(ElasticDisk, RigidTranslationAndRotationStayUnstressed)
{
    Lammps lmp;
    lmp.cmds(disk_scene(61, ""));
    const double rim_speed = 0.5, omega = rim_speed / RADIUS;
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate",
              "variable vx atom 0.5-" + std::to_string(omega) + "*y",
              "variable vy atom -0.3+" + std::to_string(omega) + "*x",
              "velocity all set v_vx v_vy NULL"});
    lmp.cmd("run 0");
    const Momenta before = momenta(lmp);
    lmp.cmd("run 400"); // 4e-5 s: 1.5 turns... of the breathing mode, 1/50 of a turn
    const Momenta after = momenta(lmp);

    EXPECT_NEAR(after.px, before.px, 1e-13 * std::fabs(before.px));
    EXPECT_NEAR(after.py, before.py, 1e-13 * std::fabs(before.py));
    EXPECT_NEAR(after.lz, before.lz, 1e-6 * std::fabs(before.lz));

    // the centripetal stress scale of a spinning disk
    const double centripetal = RHO0 * rim_speed * rim_speed;
    const double s_max =
        std::max({max_abs(lmp.gather(Lammps::SXX)), max_abs(lmp.gather(Lammps::SYY)),
                  max_abs(lmp.gather(Lammps::SXY))});
    EXPECT_LT(s_max, 10.0 * centripetal);
    const auto rho = lmp.gather(Lammps::RHO);
    for (double r : rho)
        EXPECT_NEAR(r, RHO0, 1e-5 * RHO0);
    ::testing::Test::RecordProperty("max_deviatoric_stress_Pa", as_text(s_max));
}

namespace {

// the largest deviatoric stress of a free 61-particle disk set spinning as
// a rigid body at `rim_speed`, after `steps` steps of 1e-7 s, in units of
// the centripetal stress rho0 (rim_speed)^2: the shear s_xy's, and that of
// all three components
struct SpunStress {
    double shear, any;
};

SpunStress spun_disk_stress(const std::string &pair_options, double rim_speed, int steps)
{
    Lammps lmp;
    lmp.cmds(disk_scene(61, pair_options));
    const double omega = rim_speed / RADIUS;
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate", "variable vx atom -" + std::to_string(omega) + "*y",
              "variable vy atom " + std::to_string(omega) + "*x", "velocity all set v_vx v_vy NULL",
              "run " + std::to_string(steps)});
    const double centripetal = RHO0 * rim_speed * rim_speed,
                 shear       = max_abs(lmp.gather(Lammps::SXY));
    const double any =
        std::max({max_abs(lmp.gather(Lammps::SXX)), max_abs(lmp.gather(Lammps::SYY)), shear});
    return {shear / centripetal, any / centripetal};
}

} // namespace

// Without the gradient correction the surface particles of a spinning disk
// see a spurious shear rate: this is why 'gradient corrected' is the default.
TEST(ElasticDisk, PlainGradientStressesASpinningDisk)
{
    EXPECT_GT(spun_disk_stress("gradient plain", 0.5, 400).shear, 100.0);
}

namespace {

// the largest relative deviation of the energy (kinetic, internal, and the
// pair style's potential energy: hourglass control's, zero without it) of
// the vibrating disk (breathing plus an elliptic mode) over `periods`
// breathing periods (about 64 steps of 1e-7 s each), sampled every 8 steps
double vibrating_disk_energy_deviation(const std::string &pair_options, int periods)
{
    Lammps lmp;
    lmp.cmds(disk_scene(61, pair_options));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate", "variable vx atom 1.5*x/" + std::to_string(RADIUS),
              "variable vy atom 0.5*y/" + std::to_string(RADIUS), "velocity all set v_vx v_vy NULL",
              "compute ke all ke", "compute e all property/atom esph", "variable me atom mass*c_e",
              "compute ie all reduce sum v_me", "variable etot equal c_ke+c_ie+pe",
              "thermo_style custom step pe v_etot", "run 0"});
    const double e0 = lmp.equal("v_etot");
    double worst    = 0.0;
    for (int k = 0; k < 8 * periods; k++) {
        lmp.cmd("run 8 pre no post no");
        worst = std::max(worst, std::fabs(lmp.equal("v_etot") - e0) / e0);
    }
    return worst;
}

// relative change of the total angular momentum of a free disk of
// `particles` spinning at 2 m/s rim speed while it vibrates in the
// breathing and elliptic modes above (so that its stress is anisotropic and
// rotates with it), over `steps` steps of 1e-7 s
double spinning_disk_angular_momentum_change(int particles, const std::string &pair_options,
                                             int steps)
{
    Lammps lmp;
    lmp.cmds(disk_scene(particles, pair_options));
    const double omega = 2.0 / RADIUS;
    lmp.cmds(
        {"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1", "fix int all sphgran/integrate",
         "variable vx atom 1.5*x/" + std::to_string(RADIUS) + "-" + std::to_string(omega) + "*y",
         "variable vy atom 0.5*y/" + std::to_string(RADIUS) + "+" + std::to_string(omega) + "*x",
         "velocity all set v_vx v_vy NULL", "run 0"});
    const Momenta before = momenta(lmp);
    lmp.cmd("run " + std::to_string(steps));
    const Momenta after = momenta(lmp);
    return (after.lz - before.lz) / before.lz;
}

} // namespace

// A disk set vibrating (breathing plus an elliptic mode), with artificial
// viscosity off, keeps kinetic plus internal energy within 1% over 5 periods.
TEST(ElasticDisk, VibratingDiskConservesEnergy)
{
    const double worst =
        vibrating_disk_energy_deviation("viscosity off artificial_stress off xsph off", 5);
    EXPECT_LT(worst, 0.01);
    ::testing::Test::RecordProperty("energy_relative_deviation", as_text(worst));
}

// momentum corrected (Bonet & Lok 1999): the stress terms
// sigma_i B_i^-1 + sigma_j B_j^-1 exert no couple because B is the very
// matrix that makes the corrected gradient exact for linear fields, and the
// viscosity and the projected artificial stress are central; the leapfrog
// kicks and drifts keep that balance. Over 10,000 steps a strained,
// spinning disk keeps its angular momentum to round-off without XSPH
// (< 1e-8 asserted) while the paper's Eq. 16 changes it by 1e-4 (asserted
// above 1e-6, so that the scene does test the couple). With XSPH (the
// default) as well: the drift sums it from the velocities it adds it to,
// which makes it couple-free (< 1e-8 asserted; from the velocities of the
// step before, as until 2026-12-18, it changed by 2e-6 at 61 particles).
TEST(ElasticDisk, CorrectedMomentumConservesAngularMomentum)
{
    for (int particles : {61, 127}) {
        const double corrected =
            spinning_disk_angular_momentum_change(particles, "momentum corrected xsph off", 10000);
        const double paper =
            spinning_disk_angular_momentum_change(particles, "momentum paper xsph off", 10000);
        const double with_xsph =
            spinning_disk_angular_momentum_change(particles, "momentum corrected", 10000);
        EXPECT_LT(std::fabs(corrected), 1e-8) << particles;
        EXPECT_LT(std::fabs(with_xsph), 1e-8) << particles;
        EXPECT_GT(std::fabs(paper), 1e-6) << particles;
        const std::string tag = std::to_string(particles);
        ::testing::Test::RecordProperty("angular_momentum_change_corrected_" + tag,
                                        as_text(corrected));
        ::testing::Test::RecordProperty("angular_momentum_change_paper_" + tag, as_text(paper));
        ::testing::Test::RecordProperty("angular_momentum_change_corrected_xsph_" + tag,
                                        as_text(with_xsph));
    }
}

// The corrected form books the stress power sigma : L / rho with the state
// update (the midpoint of the step's rho and s, the same L), so its energy
// error stays bounded instead of drifting; with the artificial stress's
// work booked as well (artificial_stress_work yes) the vibrating disk keeps
// its energy within 0.5% over 30 breathing periods without viscosity and
// artificial stress and within 1% with the artificial stress on (the
// paper's form: +4.2% over 31 periods, examples/elastic-disk). The paper's
// form with the artificial stress's work not booked (Eq. 15 as written)
// is recorded beside it.
TEST(ElasticDisk, CorrectedMomentumConservesEnergyOverThirtyPeriods)
{
    const double plain = vibrating_disk_energy_deviation(
        "viscosity off artificial_stress off momentum corrected artificial_stress_work yes", 30);
    const double with_as = vibrating_disk_energy_deviation(
        "viscosity off momentum corrected artificial_stress_work yes", 30);
    EXPECT_LT(plain, 0.005);
    EXPECT_LT(with_as, 0.01);
    const double paper = vibrating_disk_energy_deviation(
        "viscosity off momentum paper artificial_stress_work no", 30);
    ::testing::Test::RecordProperty("energy_deviation_30_periods", as_text(plain));
    ::testing::Test::RecordProperty("energy_deviation_30_periods_artificial_stress",
                                    as_text(with_as));
    ::testing::Test::RecordProperty("energy_deviation_30_periods_paper_artificial_stress",
                                    as_text(paper));
}

// lagrangian total (kernels, pairs and volumes of the reference
// configuration; P = J sigma F^-T): a disk turned through a third of a
// radian as a rigid body stays unstressed (F is then the rotation, which
// the corrected reference gradient reproduces exactly); a strained,
// spinning disk keeps its angular momentum to round-off over 10,000 steps
// (the couple of P B0^-1 is J (sigma - sigma^T) = 0);
// and the vibrating disk's energy stays within 0.5% over 30 periods, as
// with the updated form.
TEST(TotalLagrangian, RotatesUnstressedAndConservesMomentaAndEnergy)
{
    for (const std::string gradient : {"corrected", "quadratic"}) {
        SCOPED_TRACE(gradient);
        const std::string options = "lagrangian total gradient " + gradient;
        const double rotated      = spun_disk_stress(options, 2.0, 5000).any; // 0.33 rad
        EXPECT_LT(rotated, 10.0);
        ::testing::Test::RecordProperty("rotated_max_deviatoric_over_centripetal_" + gradient,
                                        as_text(rotated));
        for (int particles : {61, 127}) {
            const double change = spinning_disk_angular_momentum_change(particles, options, 10000);
            EXPECT_LT(std::fabs(change), 1e-8) << particles;
            ::testing::Test::RecordProperty("angular_momentum_change_total_" + gradient + "_" +
                                                std::to_string(particles),
                                            as_text(change));
        }
        const double energy = vibrating_disk_energy_deviation("viscosity off " + options, 30);
        EXPECT_LT(energy, 0.005);
        ::testing::Test::RecordProperty("energy_deviation_30_periods_total_" + gradient,
                                        as_text(energy));
    }
}

// gradient quadratic is exact for quadratic fields, up to the rim: a disk
// whose particles are moved by u = a (x^2, y^2) / R from its reference has
// F = diag(1 + 2 a x / R, 1 + 2 a y / R) and rho = rho0 / det F at every
// particle (round-off asserted, 1e-12 of the strain); the linear
// correction misses it at the rim by a part of the strain (recorded)
TEST(TotalLagrangian, QuadraticGradientIsExactForQuadraticDisplacements)
{
    const double a = 1e-3;
    for (const std::string gradient : {"quadratic", "corrected"}) {
        Lammps lmp;
        lmp.cmds(disk_scene(61, "lagrangian total gradient " + gradient));
        lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "run 0"});
        const auto x0 = lmp.gather(Lammps::X), y0 = lmp.gather(Lammps::Y);
        char scale[32];
        snprintf(scale, sizeof(scale), "%.17g", a / RADIUS);
        lmp.cmds({"variable nx atom x+" + std::string(scale) + "*x*x",
                  "variable ny atom y+" + std::string(scale) + "*y*y",
                  "set group all x v_nx y v_ny", "run 0"});
        const auto rho = lmp.gather(Lammps::RHO);
        double worst   = 0.0;
        for (size_t i = 0; i < rho.size(); i++) {
            const double jacobian =
                (1.0 + 2.0 * a * x0[i] / RADIUS) * (1.0 + 2.0 * a * y0[i] / RADIUS);
            const double strain = std::fabs(jacobian - 1.0) + a;
            worst = std::max(worst, std::fabs(rho[i] * jacobian / RHO0 - 1.0) / strain);
        }
        if (gradient == "quadratic") EXPECT_LT(worst, 1e-12);
        ::testing::Test::RecordProperty("density_error_over_strain_" + gradient, as_text(worst));
    }
}

namespace {

// a 37-particle disk in the total form (pair options `options`), its
// reference where the template puts it, its particles then moved by a
// random field of up to 2e-5 m (seeded: the same for every option) and
// evaluated (run 0)
void randomly_strained_disk(Lammps &lmp, const std::string &options)
{
    lmp.cmds(disk_scene(37, "lagrangian total " + options));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate", "thermo_style custom step pe", "run 0",
              "displace_atoms all random 2e-5 2e-5 0 4711 units box", "run 0"});
}

// hourglass control's force (with it minus without it) against central
// differences of pe (the test below)
void expect_force_is_minus_the_energy_gradient(const std::string &options)
{
    Lammps with, without;
    randomly_strained_disk(with, options + " hourglass 5");
    randomly_strained_disk(without, options);
    const auto x = with.gather(Lammps::X), y = with.gather(Lammps::Y);
    const auto fx5 = with.gather(Lammps::FX), fy5 = with.gather(Lammps::FY);
    const auto fx0 = without.gather(Lammps::FX), fy0 = without.gather(Lammps::FY);
    std::vector<double> fx(x.size()), fy(x.size());
    double largest = 0.0, sum_x = 0.0, sum_y = 0.0, moment = 0.0;
    for (size_t i = 0; i < x.size(); i++) {
        fx[i]   = fx5[i] - fx0[i];
        fy[i]   = fy5[i] - fy0[i];
        largest = std::max({largest, std::fabs(fx[i]), std::fabs(fy[i])});
        sum_x += fx[i];
        sum_y += fy[i];
        moment += x[i] * fy[i] - y[i] * fx[i];
    }
    EXPECT_GT(with.equal("pe"), 0.0);
    EXPECT_EQ(without.equal("pe"), 0.0);
    EXPECT_LT(std::fabs(sum_x) + std::fabs(sum_y), 1e-10 * largest);
    EXPECT_LT(std::fabs(moment), 1e-10 * largest * RADIUS);
    const double step = 1e-9;
    double worst      = 0.0;
    for (int id : {1, 10, 37}) {
        with.cmd("group probe id " + std::to_string(id));
        for (int direction = 0; direction < 2; direction++) {
            auto move = [&](double by) {
                const double dx = direction == 0 ? by : 0.0, dy = direction == 1 ? by : 0.0;
                char line[128];
                snprintf(line, sizeof(line), "displace_atoms probe move %.17g %.17g 0 units box",
                         dx, dy);
                with.cmds({line, "run 0"});
                return with.equal("pe");
            };
            const double ahead = move(step), behind = move(-2.0 * step);
            move(step);
            const double derivative = -(ahead - behind) / (2.0 * step);
            const double force      = direction == 0 ? fx[id - 1] : fy[id - 1];
            worst                   = std::max(worst, std::fabs(derivative - force) / largest);
        }
        with.cmd("group probe delete");
    }
    EXPECT_LT(worst, 1e-8);
    ::testing::Test::RecordProperty("hourglass_force_against_energy_gradient_" + options,
                                    as_text(worst));
}

} // namespace

// hourglass control (sphgran_elastic.h): its force is minus the gradient of
// its energy E = sum k_ij delta_ij^2 / 2 (the pair style's potential energy,
// pe). The force it adds to a randomly strained disk (with it minus without
// it, at the same positions) against central differences of pe, 1e-9 m
// about each of three particles (centre, first ring, rim) in x and y: the
// differences' truncation error is (1e-9 / 2e-5)^2 of the force, their
// round-off 1e-16 pe / 1e-9 m, both below 1e-8 of the largest force
// (measured 8e-11 of it); and it is a force of an energy that translation and
// rotation leave unchanged, so it sums to zero, and so does its moment
TEST(Hourglass, ForceIsMinusTheGradientOfItsEnergy)
{
    for (const std::string gradient : {"corrected", "quadratic"}) {
        SCOPED_TRACE(gradient);
        expect_force_is_minus_the_energy_gradient("gradient " + gradient);
    }
}

// A homogeneous deformation (x -> M X: stretch, shear and a turn of 0.3
// rad) gives every pair exactly the length F predicts: no hourglass
// energy (below 1e-20 of the random strain's), and the same forces as
// without it (1e-9 of the largest elastic force; measured 2e-15)
TEST(Hourglass, HomogeneousDeformationsFeelNone)
{
    double random_energy = 0.0, energy = 0.0;
    {
        Lammps random;
        randomly_strained_disk(random, "hourglass 5");
        random_energy = random.equal("pe");
    }
    std::vector<double> force[2];
    for (int k = 0; k < 2; k++) {
        Lammps affine;
        affine.cmds(disk_scene(37, k == 0 ? "lagrangian total hourglass 5" : "lagrangian total"));
        affine.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                     "fix int all sphgran/integrate", "thermo_style custom step pe", "run 0",
                     "variable nx atom 0.96*x-0.28*y", "variable ny atom 0.30*x+0.97*y",
                     "set group all x v_nx y v_ny", "run 0"});
        if (k == 0) energy = affine.equal("pe");
        force[k]      = affine.gather(Lammps::FX);
        const auto fy = affine.gather(Lammps::FY);
        force[k].insert(force[k].end(), fy.begin(), fy.end());
    }
    double largest = 0.0, difference = 0.0;
    for (size_t i = 0; i < force[0].size(); i++) {
        largest    = std::max(largest, std::fabs(force[1][i]));
        difference = std::max(difference, std::fabs(force[0][i] - force[1][i]));
    }
    EXPECT_GT(random_energy, 0.0);
    EXPECT_LT(energy, 1e-20 * random_energy);
    EXPECT_LT(difference, 1e-9 * largest);
    ::testing::Test::RecordProperty("hourglass_affine_force_difference",
                                    as_text(difference / largest));
}

// The stable step allows for the stiffness: a disk at rest, whose signal
// speed is c_P alone, gets the step without it over the square root of
// 1 + 0.04 alpha + 0.01 alpha^2 (alpha 10: sqrt 2.4), to round-off
TEST(Hourglass, StableStepAllowsForItsStiffness)
{
    double stable[2];
    for (int k = 0; k < 2; k++) {
        Lammps lmp;
        lmp.cmds(disk_scene(61, k == 0 ? "lagrangian total hourglass 10" : "lagrangian total"));
        lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "run 0"});
        stable[k] = lmp.equal("f_int[1]");
    }
    EXPECT_NEAR(stable[1] / stable[0], std::sqrt(2.4), 1e-12);
}

// With hourglass control the total form keeps what it kept without it: a
// strained, spinning disk its angular momentum to round-off over 10,000
// steps (1e-8 asserted, as without), and the vibrating disk its kinetic,
// internal and hourglass energy within 0.5% over 30 periods (as without)
TEST(Hourglass, KeepsAngularMomentumAndEnergy)
{
    for (int particles : {61, 127}) {
        const double change =
            spinning_disk_angular_momentum_change(particles, "lagrangian total hourglass 5", 10000);
        EXPECT_LT(std::fabs(change), 1e-8) << particles;
        ::testing::Test::RecordProperty(
            "angular_momentum_change_hourglass_" + std::to_string(particles), as_text(change));
    }
    const double energy =
        vibrating_disk_energy_deviation("viscosity off lagrangian total hourglass 5", 30);
    EXPECT_LT(energy, 0.005);
    ::testing::Test::RecordProperty("energy_deviation_30_periods_hourglass", as_text(energy));
}

// A standing compressive wave in a body periodic in x and y (uniaxial strain)
// oscillates at c_P k; its period gives the signal speed within 3%.
TEST(ElasticBody, PWaveSpeedInAPeriodicStrip)
{
    const double dp = 5.0e-4, length = 40 * dp;
    Lammps lmp;
    lmp.cmds({"units si",
              "dimension 2",
              "boundary p p p",
              "atom_style sphgran",
              "lattice sq " + std::to_string(dp),
              "region box block 0 " + std::to_string(length) + " 0 " + std::to_string(6 * dp) +
                  " -2.5e-4 2.5e-4 units box",
              "create_box 1 box",
              "create_atoms 1 box",
              "set group all mol 1",
              "set group all mass " + std::to_string(RHO0 * dp * dp),
              "pair_style sphgran/elastic viscosity off artificial_stress off xsph off",
              "pair_coeff 1 1 " + source_dir() + "/potentials/lead.sphgran h " +
                  std::to_string(1.5 * dp) + " dp " + std::to_string(dp),
              "neighbor " + std::to_string(0.3 * dp) + " bin",
              "timestep 2e-8",
              "fix int all sphgran/integrate",
              "variable vx atom 0.1*sin(2*PI*x/" + std::to_string(length) + ")",
              "velocity all set v_vx 0 NULL",
              "compute ke all ke",
              "thermo_style custom step c_ke",
              "run 0"});
    // kinetic energy ~ cos^2(omega t): its minima are half a period apart
    const double period_estimate = length / P_WAVE_SPEED;
    const int steps              = static_cast<int>(1.2 * period_estimate / 2e-8);
    std::vector<double> ke;
    for (int k = 0; k < steps; k++) {
        lmp.cmd("run 1 pre no post no");
        ke.push_back(lmp.equal("c_ke"));
    }
    std::vector<double> minima; // times of the minima, by parabolic interpolation
    for (size_t k = 1; k + 1 < ke.size(); k++)
        if (ke[k] < ke[k - 1] && ke[k] <= ke[k + 1]) {
            const double denom = ke[k - 1] - 2 * ke[k] + ke[k + 1];
            const double shift = denom > 0 ? 0.5 * (ke[k - 1] - ke[k + 1]) / denom : 0.0;
            minima.push_back((k + 1 + shift) * 2e-8);
        }
    ASSERT_GE(minima.size(), 2u);
    const double period = 2.0 * (minima[1] - minima[0]);
    const double speed  = length / period;
    EXPECT_NEAR(speed, P_WAVE_SPEED, 0.03 * P_WAVE_SPEED);
    ::testing::Test::RecordProperty("p_wave_speed", as_text(speed));
}

// Tensile instability: a free lead strip stretched at 400 m/s from its ends
// (a strain rate of 4e4/s) comes apart into clumps without artificial stress
// and stays one body with it (epsilon = 0.3, n = 4). Fragments are counted as
// clusters of particles closer than 1.5 dp.
TEST(ElasticBody, ArtificialStressPreventsTensileFragmentation)
{
    auto fragments = [](const std::string &artificial_stress) {
        const double dp = 5.0e-4;
        Lammps lmp;
        lmp.cmds({"units si",
                  "dimension 2",
                  "boundary f f p",
                  "atom_style sphgran",
                  "lattice sq " + std::to_string(dp),
                  "region box block -0.03 0.03 -0.01 0.01 -2.5e-4 2.5e-4 units box",
                  "create_box 1 box",
                  "region strip block -0.01 0.01 0 0.003 -2.5e-4 2.5e-4 units box",
                  "create_atoms 1 region strip",
                  "set group all mol 1",
                  "set group all mass " + std::to_string(RHO0 * dp * dp),
                  "pair_style sphgran/elastic artificial_stress " + artificial_stress,
                  "pair_coeff 1 1 " + source_dir() + "/potentials/lead.sphgran h " +
                      std::to_string(1.5 * dp) + " dp " + std::to_string(dp),
                  "neighbor 1.5e-4 bin",
                  "comm_modify cutoff 0.003",
                  "timestep 5e-8",
                  "fix int all sphgran/integrate",
                  "variable vx atom 400*x/0.01",
                  "velocity all set v_vx 0 NULL",
                  "compute clusters all cluster/atom " + std::to_string(1.5 * dp),
                  "compute fragments all chunk/atom c_clusters compress yes",
                  "thermo_style custom step c_fragments",
                  "run 2000"});
        return lmp.equal("c_fragments");
    };
    const double without = fragments("off"), with = fragments("0.3 4");
    EXPECT_GT(without, 1.0);
    EXPECT_EQ(with, 1.0);
    ::testing::Test::RecordProperty("fragments_without_artificial_stress", as_text(without));
}

// A clamp: particles outside the integrating group do not move, but their
// density and stress respond to the body pushed against them (a clamp whose
// stress stays zero makes a cantilever's root soft; examples/oscillating-plate).
TEST(ElasticBody, ClampOutsideTheGroupCarriesStress)
{
    Lammps lmp;
    lmp.cmds(disk_scene(61, ""));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "region left block INF -1e-3 INF INF INF INF", "group clamp region left",
              "group body subtract all clamp", "fix int body sphgran/integrate",
              "velocity body set -1.0 0 0", "run 100"});
    const auto x = lmp.gather(Lammps::X), rho = lmp.gather(Lammps::RHO);
    const auto sxx      = lmp.gather(Lammps::SXX);
    double clamp_strain = 0.0, clamp_stress = 0.0;
    int nclamp = 0;
    for (size_t i = 0; i < x.size(); i++) {
        if (x[i] >= -1e-3) continue;
        nclamp++;
        clamp_strain = std::max(clamp_strain, std::fabs(rho[i] / RHO0 - 1.0));
        clamp_stress = std::max(clamp_stress, std::fabs(sxx[i]));
    }
    ASSERT_GT(nclamp, 0);
    // 100 steps of 1e-7 s at 1 m/s against lead: strains of order v / c = 1e-3
    // at the interface, the deviatoric stress of order G v / c = 5 MPa
    EXPECT_GT(clamp_strain, 1e-5);
    EXPECT_GT(clamp_stress, 1e5);
    ::testing::Test::RecordProperty("clamp_largest_strain", as_text(clamp_strain));
    ::testing::Test::RecordProperty("clamp_largest_sxx", as_text(clamp_stress));
}

// compute sphgran/stress/atom against the paper's equation of state written
// out here (Eq. 27-32: p_H = a0 eta + b0 eta^2 + c0 eta^3 for eta > 0, with
// a0 = rho0 c^2, b0 = a0 (1 + 2 (S - 1)), c0 = a0 (2 (S - 1) + 3 (S - 1)^2);
// p = (1 - Gamma eta / 2) p_H + Gamma rho e) and sigma = s - p I (Eq. 4): a
// disk compressed by 1% with e = 500 J/kg, then sheared for 50 steps so that
// every particle has its own density, energy and deviatoric stress.
TEST(StressAtom, TotalStressAndPressureOfEachParticle)
{
    const double c = 1190.0, S = 1.8, Gamma = 2.0;
    const double a0 = RHO0 * c * c, b0 = a0 * (1.0 + 2.0 * (S - 1.0)),
                 c0   = a0 * (2.0 * (S - 1.0) + 3.0 * (S - 1.0) * (S - 1.0));
    auto eos_pressure = [&](double rho, double e) {
        const double eta      = rho / RHO0 - 1.0;
        const double hugoniot = eta > 0.0 ? a0 * eta + b0 * eta * eta + c0 * eta * eta * eta
                                          : a0 * eta;
        return (1.0 - 0.5 * Gamma * eta) * hugoniot + Gamma * rho * e;
    };
    Lammps lmp;
    lmp.cmds(disk_scene(61, ""));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate",
              "set group all sph/rho " + std::to_string(1.01 * RHO0), "set group all sph/e 500",
              "compute s all sphgran/stress/atom", "compute most all reduce max c_s[4]",
              "compute least all reduce min c_s[4]", "run 0"});
    const double uniform = eos_pressure(1.01 * RHO0, 500.0);
    EXPECT_NEAR(lmp.equal("c_most"), uniform, 1e-12 * uniform);
    EXPECT_NEAR(lmp.equal("c_least"), uniform, 1e-12 * uniform);

    lmp.cmds({"variable shear atom 100*y", "velocity all set v_shear 0 NULL", "run 50"});
    auto *compute = lmp.lmp->modify->get_compute_by_id("s");
    compute->compute_peratom();
    const auto *atom     = lmp.lmp->atom;
    auto **stress        = static_cast<double **>(lmp.lmp->atom->extract("d2_sphgran_stress"));
    double largest_shear = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
        const double p      = eos_pressure(atom->rho[i], atom->esph[i]);
        const double *s     = stress[i];
        const double *sigma = compute->array_atom[i];
        const double scale  = std::fabs(p) + std::fabs(s[0]) + std::fabs(s[1]) + std::fabs(s[2]);
        EXPECT_NEAR(sigma[3], p, 1e-12 * scale);
        EXPECT_NEAR(sigma[0], s[0] - p, 1e-12 * scale);
        EXPECT_NEAR(sigma[1], s[1] - p, 1e-12 * scale);
        EXPECT_NEAR(sigma[2], s[2], 1e-12 * scale);
        largest_shear = std::max(largest_shear, std::fabs(s[2]));
    }
    EXPECT_GT(largest_shear, 1e5); // the shear did stress the disk
}

// The deviatoric stress and its rate are per-atom arrays of the package's
// own names with their true shape (3 columns: xx, yy, xy), as the library
// interface, compute property/atom and the style's own sxx/syy/sxy see them;
// after a disk is squeezed they hold its (non-zero) stress.
TEST(AtomStyle, TensorsHaveTheirOwnNamesAndShapes)
{
    Lammps lmp;
    lmp.cmds(disk_scene(37, ""));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate", "variable vx atom -40*x",
              "velocity all set v_vx NULL NULL", "run 50",
              "compute own all property/atom sxx syy sxy",
              "compute custom all property/atom d2_sphgran_stress[1] d2_sphgran_stress[2] "
              "d2_sphgran_stress[3]",
              "run 0"});
    void *handle     = lmp.lmp;
    const int nlocal = lmp.lmp->atom->nlocal;
    for (const char *name : {"d2_sphgran_stress", "d2_sphgran_stress_rate"}) {
        SCOPED_TRACE(name);
        EXPECT_EQ(lammps_extract_atom_datatype(handle, name), LAMMPS_DOUBLE_2D);
        EXPECT_EQ(lammps_extract_atom_size(handle, name, LMP_SIZE_ROWS), nlocal);
        EXPECT_EQ(lammps_extract_atom_size(handle, name, LMP_SIZE_COLS), 3);
        EXPECT_NE(lammps_extract_atom(handle, name), nullptr);
    }
    // MACHDYN's names are not taken
    EXPECT_EQ(lammps_extract_atom(handle, "smd_stress"), nullptr);

    auto **stress = static_cast<double **>(lammps_extract_atom(handle, "d2_sphgran_stress"));
    auto *own     = lmp.lmp->modify->get_compute_by_id("own");
    auto *custom  = lmp.lmp->modify->get_compute_by_id("custom");
    own->compute_peratom();
    custom->compute_peratom();
    double largest = 0.0;
    for (int i = 0; i < nlocal; i++)
        for (int c = 0; c < 3; c++) {
            EXPECT_EQ(own->array_atom[i][c], stress[i][c]);
            EXPECT_EQ(custom->array_atom[i][c], stress[i][c]);
            largest = std::max(largest, std::fabs(stress[i][c]));
        }
    // squeezed at 40 /s for 5e-6 s: a deviatoric strain of order 1e-4 against G = 5.6 GPa
    // (4.3e5 Pa measured)
    EXPECT_GT(largest, 1e5);
    ::testing::Test::RecordProperty("largest_deviatoric_stress", as_text(largest));
}

// A data file keeps what the style's Atoms and Velocities lines hold
// (molecule, mass, rho, x, v) for every atom; read back, the stress arrays
// exist with their shape and start from zero (a data file does not carry
// them), and the run goes on.
TEST(AtomStyle, DataFileRoundTrip)
{
    const std::string file = "sphgran_data_test.data";
    std::vector<double> x, y, vx, rho, mass;
    {
        Lammps lmp;
        lmp.cmds(disk_scene(37, ""));
        lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "variable vx atom -40*x",
                  "velocity all set v_vx NULL NULL", "run 50", "write_data " + file});
        x    = lmp.gather(Lammps::X);
        y    = lmp.gather(Lammps::Y);
        vx   = lmp.gather(Lammps::VX);
        rho  = lmp.gather(Lammps::RHO);
        mass = lmp.gather(Lammps::MASS);
    }
    Lammps lmp;
    auto scene = disk_scene(37, "");
    scene.erase(std::find(scene.begin(), scene.end(), "create_box 1 box"));
    scene.erase(std::find_if(scene.begin(), scene.end(), [](const std::string &c) {
        return c.rfind("region box", 0) == 0;
    }));
    scene.insert(scene.begin() + 4, "read_data " + file);
    lmp.cmds(scene);
    std::remove(file.c_str());
    // LAMMPS writes rho with 16 significant digits
    const auto rho_read = lmp.gather(Lammps::RHO);
    for (size_t i = 0; i < rho.size(); i++)
        EXPECT_NEAR(rho_read[i], rho[i], 1e-15 * rho[i]);
    lmp.cmds({"fix int all sphgran/integrate", "run 0"});
    EXPECT_EQ(lmp.gather(Lammps::X), x);
    EXPECT_EQ(lmp.gather(Lammps::Y), y);
    EXPECT_EQ(lmp.gather(Lammps::VX), vx);
    EXPECT_EQ(lmp.gather(Lammps::MASS), mass);
    EXPECT_EQ(lmp.equal("count(all)"), 37.0);
    void *handle = lmp.lmp;
    EXPECT_EQ(lammps_extract_atom_size(handle, "d2_sphgran_stress", LMP_SIZE_COLS), 3);
    EXPECT_EQ(max_abs(lmp.gather(Lammps::SXX)), 0.0);
    lmp.cmd("run 20");
    EXPECT_GT(max_abs(lmp.gather(Lammps::SXX)), 0.0);
}
