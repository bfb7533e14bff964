// Contact between disks and with walls (issue: contact, walls, cyclic protocol).
#include "sphgran_test.h"

#include "lead_material.h"
#include "sphgran_kernel.h"

#include "error.h"
#include "fix.h"
#include "fix_sphgran_contact.h"
#include "modify.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

using namespace sphgran_test;

namespace {

constexpr double RADIUS = 3.026e-3;

// per-atom column of a fix's per-atom array, by atom ID
std::vector<double> fix_column(Lammps &lmp, const std::string &fix_id, int column)
{
    auto *fix  = lmp.lmp->modify->get_fix_by_id(fix_id);
    auto *atom = lmp.lmp->atom;
    std::vector<double> local(atom->natoms, 0.0), all(atom->natoms, 0.0);
    for (int i = 0; i < atom->nlocal; i++)
        local[atom->tag[i] - 1] = fix->array_atom[i][column];
    MPI_Allreduce(local.data(), all.data(), (int)atom->natoms, MPI_DOUBLE, MPI_SUM, lmp.lmp->world);
    return all;
}

// two lead disks on the x axis moving towards each other at +-speed, the
// second offset by `offset` in y; their outlines are 0.4 mm apart
std::vector<std::string> two_disks(double speed, double offset, int particles = 61,
                                   const std::string &contact_options = "",
                                   const std::string &pair_options    = "")
{
    auto scene        = disk_scene(particles, pair_options);
    const double half = RADIUS + 0.2e-3;
    scene.insert(
        scene.end(),
        {"create_atoms 0 single -" + std::to_string(half) + " 0 0 mol disk 1 rotate 0 0 0 1",
         "create_atoms 0 single " + std::to_string(half) + " " + std::to_string(offset) +
             " 0 mol disk 2 rotate 0 0 0 1",
         "fix int all sphgran/integrate", "fix contact all sphgran/contact " + contact_options,
         "group a molecule 1", "group b molecule 2",
         "velocity a set " + std::to_string(speed) + " 0 NULL",
         "velocity b set -" + std::to_string(speed) + " 0 NULL"});
    return scene;
}

struct Motion {
    double px, py, lz, vax, vbx;
};

Motion motion(Lammps &lmp)
{
    const auto x = lmp.gather(Lammps::X), y = lmp.gather(Lammps::Y);
    const auto vx = lmp.gather(Lammps::VX), vy = lmp.gather(Lammps::VY);
    const auto m = lmp.gather(Lammps::MASS);
    Motion s{0, 0, 0, 0, 0};
    for (size_t i = 0; i < x.size(); i++) {
        s.px += m[i] * vx[i];
        s.py += m[i] * vy[i];
        s.lz += m[i] * (x[i] * vy[i] - y[i] * vx[i]);
    }
    s.vax = lmp.equal("vcm(a,x)");
    s.vbx = lmp.equal("vcm(b,x)");
    return s;
}

// the smallest distance between particles of different disks, over d0
double closest_approach(Lammps &lmp, double d0)
{
    const auto x = lmp.gather(Lammps::X), y = lmp.gather(Lammps::Y);
    const size_t half = x.size() / 2; // atoms 1..N are disk 1, N+1..2N disk 2
    double closest    = 1e30;
    for (size_t i = 0; i < half; i++)
        for (size_t j = half; j < x.size(); j++)
            closest = std::min(closest, std::hypot(x[i] - x[j], y[i] - y[j]));
    return closest / d0;
}

} // namespace

// Eq. 37-39 on a resting disk: exactly the outer ring is boundary, with
// normals within a few degrees of radial.
TEST(Boundary, OuterRingOfARestingDisk)
{
    for (int particles : {19, 37, 61, 91}) {
        Lammps lmp;
        lmp.cmds(disk_scene(particles, ""));
        lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "fix contact all sphgran/contact", "run 0"});
        const auto flag = fix_column(lmp, "contact", 0);
        const auto nx = fix_column(lmp, "contact", 1), ny = fix_column(lmp, "contact", 2);
        const auto x = lmp.gather(Lammps::X), y = lmp.gather(Lammps::Y);
        const int rings = outer_ring(particles);
        const int first_outer =
            1 + 3 * (rings - 1) * rings; // index of the outer ring's first particle
        double worst_angle = 0.0;
        for (int i = 0; i < particles; i++) {
            EXPECT_EQ(flag[i], i >= first_outer ? 1.0 : 0.0)
                << particles << " particles, atom " << i + 1;
            if (i < first_outer) continue;
            const double radial = std::atan2(y[i], x[i]), normal = std::atan2(ny[i], nx[i]);
            double difference = std::fabs(std::remainder(normal - radial, 2.0 * M_PI));
            worst_angle       = std::max(worst_angle, difference * 180.0 / M_PI);
        }
        EXPECT_LT(worst_angle, 5.0) << particles << " particles";
    }
}

// Head-on: linear momentum exact, the disks bounce without interpenetrating.
TEST(Collision, HeadOnConservesMomentumAndBounces)
{
    Lammps lmp;
    lmp.cmds(two_disks(1.0, 0.0));
    lmp.cmd("run 0");
    const Motion before = motion(lmp);
    double closest      = 1e30;
    for (int k = 0; k < 30; k++) {
        lmp.cmd("run 100 pre no post no");
        closest = std::min(closest, closest_approach(lmp, ring_spacing(61, RADIUS)));
    }
    const Motion after = motion(lmp);
    const double scale = 2.0 * lmp.equal("mass(a)") * 1.0;
    EXPECT_NEAR(after.px, before.px, 1e-12 * scale);
    EXPECT_NEAR(after.py, before.py, 1e-12 * scale);
    EXPECT_LT(after.vax, 0.0); // rebounded
    EXPECT_GT(after.vbx, 0.0);
    const double restitution = (after.vbx - after.vax) / (before.vax - before.vbx);
    EXPECT_GT(restitution, 0.5);
    EXPECT_LE(restitution, 1.0);
    // no particle of one disk comes closer than half a particle diameter to one of the other
    EXPECT_GT(closest, 0.5);
    ::testing::Test::RecordProperty("restitution_1mps", as_text(restitution));
    ::testing::Test::RecordProperty("closest_approach_over_d0", as_text(closest));
}

namespace {

// frictionless equal circles at +-1 m/s, offset 0.4 R: the normal relative
// velocity reverses with restitution e, the tangential one is kept
struct Oblique {
    double restitution, deflection_over_ideal, energy_change, angular_momentum_change,
        contact_angular_impulse, rim_speed;
};

Oblique oblique_collision(int particles, const std::string &normal, double offset_over_r = 0.4,
                          const std::string &pair_options = "")
{
    Lammps lmp;
    lmp.cmds(two_disks(1.0, offset_over_r * RADIUS, particles, "normal " + normal, pair_options));
    lmp.cmds({"timestep 5e-8", "compute ke all ke", "compute e all property/atom esph",
              "variable me atom mass*c_e", "compute ie all reduce sum v_me",
              "variable etot equal c_ke+c_ie",
              "fix couple all ave/time 1 1 1 f_contact[4] ave running",
              "thermo_style custom step v_etot f_couple", "run 0"});
    const Motion before        = motion(lmp);
    const double energy_before = lmp.equal("v_etot");
    const int steps            = 12000;
    lmp.cmd("run " + std::to_string(steps));
    const Motion after = motion(lmp);
    const double scale = 2.0 * lmp.equal("mass(a)") * 1.0;
    EXPECT_NEAR(after.px, before.px, 1e-12 * scale) << particles << " " << normal;
    EXPECT_NEAR(after.py, before.py, 1e-12 * scale) << particles << " " << normal;
    EXPECT_EQ(lmp.equal("f_contact[1]"), 0.0) << particles << " " << normal; // apart again

    // the line of centres when the outlines touch (the disks approach along
    // x at a constant offset; their centres start farther apart than 2 R)
    const double angle        = std::asin(0.5 * offset_over_r);
    const double normal_speed = 2.0 * std::cos(angle);
    const double relative_x   = after.vbx - after.vax;
    Oblique o;
    o.restitution =
        (relative_x + 2.0 * std::sin(angle) * std::sin(angle)) / (normal_speed * std::cos(angle));
    const double ideal_vay    = -0.5 * (1.0 + o.restitution) * normal_speed * std::sin(angle);
    o.deflection_over_ideal   = lmp.equal("vcm(a,y)") / ideal_vay;
    o.energy_change           = lmp.equal("v_etot") / energy_before - 1.0;
    o.angular_momentum_change = (after.lz - before.lz) / before.lz;
    // the running mean has steps + 1 samples, the one of run 0 being 0
    o.contact_angular_impulse = lmp.equal("f_couple") * (steps + 1) * 5e-8 / before.lz;
    // R omega of each disk about its centre of mass after the collision
    o.rim_speed =
        RADIUS * std::max(std::fabs(lmp.equal("angmom(a,z)") / lmp.equal("inertia(a,zz)")),
                          std::fabs(lmp.equal("angmom(b,z)") / lmp.equal("inertia(b,zz)")));
    const std::string tag = normal + pair_options + "_" + std::to_string(particles) + "_offset_" +
                            std::to_string((int)std::lround(10 * offset_over_r));
    ::testing::Test::RecordProperty("deflection_over_ideal_" + tag,
                                    as_text(o.deflection_over_ideal));
    ::testing::Test::RecordProperty("restitution_" + tag, as_text(o.restitution));
    ::testing::Test::RecordProperty("energy_relative_change_" + tag, as_text(o.energy_change));
    ::testing::Test::RecordProperty("angular_momentum_relative_change_" + tag,
                                    as_text(o.angular_momentum_change));
    ::testing::Test::RecordProperty("contact_angular_impulse_over_L_" + tag,
                                    as_text(o.contact_angular_impulse));
    ::testing::Test::RecordProperty("rim_speed_" + tag, as_text(o.rim_speed));
    return o;
}

} // namespace

// Oblique, the paper's normal (Eq. 41): linear momentum exact at any
// resolution. The pair forces act along the particles' normals at two
// points, so they exert a couple and the total angular momentum is not
// conserved; the discrete rim limits how well the contact normal is resolved.
// With 127 particles per disk the collision dissipates energy and deflects
// the disks as frictionless circles with the measured restitution would
// (within 15%); with 61 (a 24-particle rim) it does neither: measured, in
// doc/fix_sphgran_contact.rst.
TEST(Collision, ObliqueConservesLinearMomentumAndDeflectsAtFineResolution)
{
    for (int particles : {61, 127}) {
        const Oblique o = oblique_collision(particles, "average");
        // the couple of the pair forces (f_contact[4]) is what changes the
        // angular momentum; the rest, 2-3% of L, is the couples of the SPH
        // stress of the disks
        EXPECT_GT(std::fabs(o.contact_angular_impulse), 0.2) << particles;
        EXPECT_NEAR(o.angular_momentum_change, o.contact_angular_impulse, 0.05) << particles;
        if (particles == 127) {
            EXPECT_LT(o.energy_change, 0.0);
            EXPECT_NEAR(o.deflection_over_ideal, 1.0, 0.15);
        }
    }
}

// Oblique, normal central: every pair force lies on the line of its two
// particles, so the contact exerts no couple (angular impulse 0 to
// round-off), and its elastic part derives from a potential, so the
// collision cannot gain energy. What still changes the angular momentum is
// the SPH stress of the disks (measured, in doc/fix_sphgran_contact.rst,
// with the paper's momentum equation, which this test keeps; with the
// corrected one the geared 127-particle disks rebound at 0.38, recorded).
TEST(Collision, CentralNormalExertsNoCoupleAndDissipates)
{
    for (int particles : {61, 127}) {
        const Oblique o = oblique_collision(particles, "central", 0.4, "momentum paper");
        EXPECT_LT(std::fabs(o.contact_angular_impulse), 1e-12) << particles;
        EXPECT_LT(o.energy_change, 0.0) << particles;
        EXPECT_GT(o.restitution, 0.5) << particles;
    }
    oblique_collision(127, "central", 0.4, "momentum corrected");
}

// Oblique, the colour law (normal colour): the pair forces are central (no
// couple: the contact's angular impulse is zero to round-off) and
// conservative in their elastic part (no energy gain), and the other disk's
// colour field is smooth along its outline, so the rims do not gear: the
// disks leave with a fraction of the spin that the central law gives them.
// Not yet the frictionless ideal: the spin (0.11-0.37 m/s at 1 m/s) and the
// deflection (0.80-1.96 of ideal) are recorded, with their causes, in
// doc/fix_sphgran_contact.rst.
TEST(Collision, ColourLawExertsNoCoupleAndDoesNotGear)
{
    const double central_spin = oblique_collision(61, "central", 0.4).rim_speed;
    for (double offset : {0.2, 0.4, 0.6}) {
        const Oblique o = oblique_collision(61, "colour", offset);
        EXPECT_LT(std::fabs(o.contact_angular_impulse), 1e-10) << offset;
        EXPECT_LT(o.energy_change, 0.0) << offset;
        if (offset == 0.4) EXPECT_LT(o.rim_speed, 0.5 * central_spin);
    }
}

// Oblique, the colour law with rim points: the contact still exerts no
// couple and gains no energy; with the torque of the particles' sampling
// gone, 61-particle disks leave spinning at R omega < 3% of the 1 m/s impact
// speed (0.008-0.021 m/s; 0.11-0.37 without rim points). At 127 particles
// 0.0002-0.0004 m/s at offsets 0.2 and 0.4 R and 0.030 at 0.6 R, recorded:
// what spins the disks now is the SPH stress, which changes the total
// angular momentum by 2% of L in either law (doc/fix_sphgran_contact.rst).
TEST(Collision, RimPointsStopTheSpin)
{
    for (int particles : {61, 127})
        for (double offset : {0.2, 0.4, 0.6}) {
            const Oblique o =
                oblique_collision(particles, "colour rim_points 2", offset, "momentum paper");
            EXPECT_LT(std::fabs(o.contact_angular_impulse), 1e-10) << particles << " " << offset;
            EXPECT_LT(o.energy_change, 0.0) << particles << " " << offset;
            EXPECT_GT(o.restitution, 0.8) << particles << " " << offset;
            if (particles == 61) EXPECT_LT(o.rim_speed, 0.03) << offset;
        }
}

// Oblique, the colour law with rim points and the angular-momentum-exact
// SPH (pair_style sphgran/elastic momentum corrected): every force of the
// collision now exerts no couple, and the total angular momentum is kept to
// round-off (< 1e-6 of L asserted; 2% of L changed with the paper's
// momentum equation, RimPointsStopTheSpin). The disks leave spinning at
// R omega < 3% of the 1 m/s impact speed at 61 and 127 particles, with
// the updated form and with lagrangian total.
TEST(Collision, CorrectedMomentumKeepsAngularMomentum)
{
    // the total Lagrangian form too: its disks' forces are couple-free as well
    for (const std::string form : {"momentum corrected", "lagrangian total"})
        for (int particles : {61, 127})
            for (double offset : {0.2, 0.4, 0.6}) {
                const Oblique o = oblique_collision(particles, "colour rim_points 2", offset, form);
                EXPECT_LT(std::fabs(o.angular_momentum_change), 1e-6)
                    << form << " " << particles << " " << offset;
                EXPECT_LT(o.energy_change, 0.0) << form << " " << particles << " " << offset;
                EXPECT_LT(o.rim_speed, 0.03) << form << " " << particles << " " << offset;
            }
}

// Oblique, the outline law (normal outline): the contact integrates the
// overlap of the disks' smooth outlines along them and pushes along the
// line between each point and its nearest point of the other outline, so
// it exerts no couple about either disk's centre beyond the outlines'
// departure from circles. With the exact SPH the total angular momentum is
// kept (< 1e-6 of L), the disks leave spinning at R omega < 3% of the 1 m/s
// impact speed and deflect within 5% of frictionless rigid circles with
// the measured restitution (the criteria of the smooth contact; measured
// values in doc/fix_sphgran_contact.rst).
// The same with the B-spline curve (curve bspline), and with the overlap
// integrated along one disk only (sides one, at 61 particles). The nodes'
// own forces (resultant nodes; resultant centres: CentredResultantCollidesWithoutSpin).
TEST(Collision, OutlineLawCollidesLikeSmoothDisks)
{
    for (const std::string curve : {"", " curve bspline", " curve bspline sides one"})
        for (int particles : {61, 127})
            for (double offset : {0.2, 0.4, 0.6}) {
                const bool one_side = curve.find("sides one") != std::string::npos;
                if (one_side && particles != 61) continue;
                const Oblique o =
                    oblique_collision(particles, "outline" + curve + " resultant nodes", offset);
                const std::string where =
                    std::to_string(particles) + " " + std::to_string(offset) + curve;
                EXPECT_LT(std::fabs(o.contact_angular_impulse), 1e-10) << where;
                EXPECT_LT(std::fabs(o.angular_momentum_change), 1e-6) << where;
                EXPECT_LT(o.energy_change, 0.0) << where;
                EXPECT_LT(o.rim_speed, 0.03) << where;
                EXPECT_NEAR(o.deflection_over_ideal, 1.0, 0.05) << where;
                ::testing::Test::RecordProperty("outline_rim_speed_" + std::to_string(particles) +
                                                    "_" + std::to_string((int)(10 * offset)) +
                                                    (curve.empty() ? ""
                                                     : one_side    ? "_bspline_one_side"
                                                                   : "_bspline"),
                                                as_text(o.rim_speed));
            }
}

// resultant centres: oblique collisions as above, every contact's loads
// along the line of centres through both centres of mass: no couple, no
// spin (the disks' angular momenta change only by their own SPH forces,
// which conserve it), deflection as smooth disks', energy lost.
TEST(Collision, CentredResultantCollidesWithoutSpin)
{
    for (int particles : {61, 127})
        for (double offset : {0.2, 0.4, 0.6}) {
            const Oblique o =
                oblique_collision(particles, "outline curve bspline resultant centres", offset);
            const std::string where = std::to_string(particles) + " " + std::to_string(offset);
            EXPECT_LT(std::fabs(o.contact_angular_impulse), 1e-12) << where;
            EXPECT_LT(std::fabs(o.angular_momentum_change), 1e-12) << where;
            EXPECT_LT(o.energy_change, 0.0) << where;
            EXPECT_LT(o.rim_speed, 1e-12) << where;
            EXPECT_NEAR(o.deflection_over_ideal, 1.0, 0.05) << where;
        }
}

namespace {

// two resting disks (the second turned by `turn` degrees), centres
// `distance` apart on the x axis: contact force on the second disk along x
// and y, and the torque on each about its own centre of mass
struct RestingPair {
    double fx, fy, torque_a, torque_b, couple;
};

RestingPair resting_pair(int particles, double distance, double turn,
                         const std::string &options = "")
{
    Lammps lmp;
    lmp.cmds(disk_scene(particles, ""));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "create_atoms 0 single " + std::to_string(distance) + " 0 0 mol disk 2 rotate " +
                  std::to_string(turn) + " 0 0 1",
              "group a molecule 1", "group b molecule 2", "fix int all sphgran/integrate",
              "fix contact all sphgran/contact " + options, "run 0"});
    return {lmp.equal("fcm(b,x)"), lmp.equal("fcm(b,y)"), lmp.equal("torque(a,z)"),
            lmp.equal("torque(b,z)"), lmp.equal("f_contact[4]")};
}

} // namespace

// Two resting disks pressed together at 12 registrations across one rim
// spacing. The colour law's force stays normal (|F_t| / F_n <= 0.02; the
// central law reaches 0.27-0.50), it is never zero at an overlap of 0.05 dp,
// and the pair forces exert no couple. On the particles alone, the force on
// one disk's few loaded rim particles misses its centre (torque 0.027-0.032
// F_n R) and F_n varies by -34%..+20% at 0.05 dp (0.8998 of the mean at 127
// particles, 0.15 dp); with 2 rim points per rim spacing the torque is below
// 0.01 F_n R and F_n within 10% of its mean (measured 0.0055 and 3.2% at
// most; doc/fix_sphgran_contact.rst). The outline law, whose curve through
// rim particles on a circle is that circle, at 19 and 37 particles too:
// torque and |F_t| / F_n below 1e-5, F_n within 1e-4 of its mean. The
// outline law's B-spline curve (curve bspline) is a circle only to its
// ripple: the criteria of rim points, torque below 0.01 F_n R and F_n within
// 10% (measured in doc/fix_sphgran_contact.rst), whether the overlap is
// integrated along both disks (the default, sides both) or one (sides one).
// The outline law's nodes' own forces (resultant nodes; the default,
// resultant centres, has no torque by construction: CentredResultantScan).
TEST(Contact, ColourLawRegistrationScan)
{
    for (const std::string options : {"normal colour", "normal colour rim_points 2",
                                      "normal outline curve circles resultant nodes",
                                      "normal outline curve bspline resultant nodes",
                                      "normal outline curve bspline sides one resultant nodes"})
        for (int particles : {19, 37, 61, 127}) {
            const bool outline = options == "normal outline curve circles resultant nodes";
            if (particles < 61 && options.find("normal outline") == std::string::npos) continue;
            const double dp          = ring_spacing(particles, RADIUS);
            const double rim_spacing = 60.0 / outer_ring(particles);
            for (double overlap : {0.05, 0.15}) {
                std::vector<double> normal_force;
                double worst_ratio = 0.0, worst_torque = 0.0, worst_couple = 0.0;
                for (int k = 0; k < 12; k++) {
                    const RestingPair p = resting_pair(particles, 2.0 * RADIUS - overlap * dp,
                                                       rim_spacing * k / 12.0, options);
                    normal_force.push_back(p.fx);
                    worst_ratio  = std::max(worst_ratio, std::fabs(p.fy) / p.fx);
                    worst_torque = std::max({worst_torque, std::fabs(p.torque_a) / (p.fx * RADIUS),
                                             std::fabs(p.torque_b) / (p.fx * RADIUS)});
                    worst_couple = std::max(worst_couple, std::fabs(p.couple) / (p.fx * dp));
                    EXPECT_GT(p.fx, 0.0) << particles << " particles, overlap " << overlap
                                         << ", turn " << k << " " << options;
                }
                double mean = 0.0;
                for (double f : normal_force)
                    mean += f / normal_force.size();
                const auto range = std::minmax_element(normal_force.begin(), normal_force.end());
                const std::string where =
                    std::to_string(particles) + " " + std::to_string(overlap) + " " + options;
                EXPECT_LE(worst_ratio, 0.02) << where;
                EXPECT_LT(worst_couple, 1e-12) << where;
                const bool rim_points = options != "normal colour";
                if (rim_points) EXPECT_LE(worst_torque, 0.01) << where;
                if (outline) {
                    // the outline is the rim's circle itself: what remains is the
                    // quadrature of the overlap's ends (measured <= 1e-5 F_n R at 19
                    // particles, 3e-6 from 37 on; 1.1e-11 along one disk, sides one)
                    EXPECT_LE(worst_torque, 1e-5) << where;
                    EXPECT_LE(worst_ratio, 1e-5) << where;
                    EXPECT_GT(*range.first / mean, 1.0 - 1e-4) << where;
                    EXPECT_LT(*range.second / mean, 1.0 + 1e-4) << where;
                }
                if (overlap > 0.1 && (rim_points || particles == 61)) {
                    EXPECT_GT(*range.first / mean, 0.9) << where;
                    EXPECT_LT(*range.second / mean, 1.1) << where;
                }
                const std::string tag = std::to_string(particles) + "_" +
                                        std::to_string((int)(overlap * 100)) +
                                        (rim_points ? "_" + options : "");
                ::testing::Test::RecordProperty("tangential_over_normal_" + tag,
                                                as_text(worst_ratio));
                ::testing::Test::RecordProperty("torque_over_FnR_" + tag, as_text(worst_torque));
                ::testing::Test::RecordProperty("Fn_min_over_mean_" + tag,
                                                as_text(*range.first / mean));
                ::testing::Test::RecordProperty("Fn_max_over_mean_" + tag,
                                                as_text(*range.second / mean));
            }
        }
}

// resultant centres on the registration scan: the force on a resting disk
// is the outline law's component along the line of centres (the same
// overlap, the same Eq. 36 penalty: exactly), with nothing across it and
// no torque about either disk's centre of mass, at every registration;
// never zero at 0.05 dp, within 10% of its mean at 0.15 dp, no couple.
TEST(Contact, CentredResultantScan)
{
    for (int particles : {37, 61, 127}) {
        const double dp          = ring_spacing(particles, RADIUS);
        const double rim_spacing = 60.0 / outer_ring(particles);
        for (double overlap : {0.05, 0.15}) {
            std::vector<double> normal_force;
            for (int k = 0; k < 12; k++) {
                const double distance = 2.0 * RADIUS - overlap * dp, turn = rim_spacing * k / 12.0;
                const RestingPair plain = resting_pair(
                    particles, distance, turn, "normal outline curve bspline resultant nodes");
                const RestingPair centred = resting_pair(
                    particles, distance, turn, "normal outline curve bspline resultant centres");
                const std::string where = std::to_string(particles) + " " +
                                          std::to_string(overlap) + " " + std::to_string(k);
                EXPECT_GT(plain.fx, 0.0) << where;
                EXPECT_NEAR(centred.fx, plain.fx, 1e-12 * plain.fx) << where;
                EXPECT_LT(std::fabs(centred.fy), 1e-12 * plain.fx) << where;
                EXPECT_LT(std::fabs(centred.torque_a), 1e-12 * plain.fx * RADIUS) << where;
                EXPECT_LT(std::fabs(centred.torque_b), 1e-12 * plain.fx * RADIUS) << where;
                EXPECT_LT(std::fabs(centred.couple), 1e-12 * plain.fx * dp) << where;
                normal_force.push_back(centred.fx);
            }
            double mean = 0.0;
            for (double f : normal_force)
                mean += f / normal_force.size();
            const auto range        = std::minmax_element(normal_force.begin(), normal_force.end());
            const std::string where = std::to_string(particles) + " " + std::to_string(overlap);
            EXPECT_GT(*range.first, 0.0) << where;
            if (overlap > 0.1) {
                EXPECT_GT(*range.first / mean, 0.9) << where;
                EXPECT_LT(*range.second / mean, 1.1) << where;
            }
            ::testing::Test::RecordProperty("centred_Fn_min_over_mean_" +
                                                std::to_string(particles) + "_" +
                                                std::to_string((int)(overlap * 100)),
                                            as_text(*range.first / mean));
        }
    }
}

// The contact is at the outline: two resting disks whose centres are
// 2R + 0.05 dp apart feel no force, at 2R - 0.05 dp they do, for the
// registration with rim particles face to face and the one half a rim
// spacing apart, with and without rim points.
TEST(Contact, ColourLawTouchesAtTheOutline)
{
    for (int particles : {19, 37, 61, 91}) {
        const double dp          = ring_spacing(particles, RADIUS);
        const double rim_spacing = 60.0 / outer_ring(particles);
        for (const std::string options :
             {"normal colour", "normal colour rim_points 2", "normal outline curve circles",
              "normal outline curve bspline"})
            for (double turn : {0.0, 0.5 * rim_spacing}) {
                EXPECT_EQ(resting_pair(particles, 2.0 * RADIUS + 0.05 * dp, turn, options).fx, 0.0)
                    << particles << " turn " << turn << " " << options;
                EXPECT_GT(resting_pair(particles, 2.0 * RADIUS - 0.05 * dp, turn, options).fx, 0.0)
                    << particles << " turn " << turn << " " << options;
            }
    }
}

// A disk thrown at a wall: it bounces, no particle passes the wall, and
// its momentum change equals the impulse of the wall force, with and
// without rim points.
TEST(Wall, NormalImpactBalancesTheWallImpulse)
{
    for (const std::string options :
         {"normal colour", "normal colour rim_points 2", "normal outline curve circles",
          "normal outline curve bspline"}) {
        Lammps lmp;
        lmp.cmds(disk_scene(61, ""));
        const double wall = RADIUS + 0.1e-3;
        lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "fix contact all sphgran/contact " + options,
                  "fix wall all sphgran/wall xhi " + std::to_string(wall),
                  "velocity all set 2.0 0 NULL",
                  "fix impulse all ave/time 1 1 1 f_wall[2] ave running", "run 0"});
        const double p0  = lmp.equal("mass(all)*vcm(all,x)");
        double rightmost = -1.0;
        for (int k = 0; k < 20; k++) {
            lmp.cmd("run 100 pre no post no");
            rightmost = std::max(rightmost, lmp.equal("bound(all,xmax)"));
        }
        const double p1 = lmp.equal("mass(all)*vcm(all,x)");
        // the running average has 2001 samples: steps 0 to 2000
        const double impulse = lmp.equal("f_impulse") * 2001 * 1e-7;
        EXPECT_LT(p1, 0.0) << options;
        EXPECT_NEAR(p1 - p0, -impulse, 1e-9 * std::fabs(p0)) << options;
        EXPECT_LT(rightmost, wall) << options;
        ::testing::Test::RecordProperty(
            "wall_restitution" + std::string(options == "normal colour" ? "" : "_" + options),
            as_text(-p1 / p0));
    }
}

namespace {

// one resting disk (turned by `turn` degrees) pressed `overlap` dp into a
// wall (face xlo, xhi, ylo or yhi): the wall's push and the torque about
// the disk's centre
struct WallPress {
    double push, torque;
};

WallPress pressed_on_wall(int particles, const std::string &face, double overlap, double turn,
                          const std::string &options)
{
    const double dp       = ring_spacing(particles, RADIUS);
    const bool hi         = face[1] == 'h';
    const double position = (hi ? 1.0 : -1.0) * (RADIUS - overlap * dp);
    Lammps lmp;
    lmp.cmds(disk_scene(particles, ""));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate " + std::to_string(turn) + " 0 0 1",
              "fix int all sphgran/integrate", "fix contact all sphgran/contact " + options,
              "fix wall all sphgran/wall " + face + " " + std::to_string(position), "run 0"});
    const double force = lmp.equal(std::string("fcm(all,") + face[0] + ")");
    return {hi ? -force : force, lmp.equal("torque(all,z)")};
}

} // namespace

// A disk pressed on each of the four walls at 12 registrations across one
// rim spacing: on the particles alone the push misses the centre (torque
// up to 0.078 F_n R at 0.05 dp, 0.022 at 0.15 dp) and varies by -27%..+25%
// of its mean at 0.05 dp; with the contact's rim points (which the wall
// uses too) the torque is below 0.01 F_n R and F_n within 10% of its mean
// (measured 0.0056 and 2.4% at most, the same on every face).
TEST(Wall, RimPointsCentreThePush)
{
    const int particles      = 61;
    const double rim_spacing = 60.0 / outer_ring(particles);
    for (const std::string face : {"xlo", "xhi", "ylo", "yhi"})
        for (const std::string options :
             {"normal colour", "normal colour rim_points 2", "normal outline curve circles"})
            for (double overlap : {0.05, 0.15}) {
                std::vector<double> push;
                double worst_torque = 0.0;
                for (int k = 0; k < 12; k++) {
                    const WallPress w =
                        pressed_on_wall(particles, face, overlap, rim_spacing * k / 12.0, options);
                    EXPECT_GT(w.push, 0.0) << face << " " << overlap << " " << options;
                    push.push_back(w.push);
                    worst_torque = std::max(worst_torque, std::fabs(w.torque) / (w.push * RADIUS));
                }
                double mean = 0.0;
                for (double f : push)
                    mean += f / push.size();
                const auto range = std::minmax_element(push.begin(), push.end());
                if (options != "normal colour") {
                    EXPECT_LE(worst_torque, 0.01) << face << " " << overlap;
                    EXPECT_GT(*range.first / mean, 0.9) << face << " " << overlap;
                    EXPECT_LT(*range.second / mean, 1.1) << face << " " << overlap;
                }
                const std::string tag = face + "_" + std::to_string((int)(overlap * 100)) +
                                        (options == "normal colour" ? "" : "_" + options);
                ::testing::Test::RecordProperty("wall_torque_over_FnR_" + tag,
                                                as_text(worst_torque));
                ::testing::Test::RecordProperty("wall_Fn_min_over_mean_" + tag,
                                                as_text(*range.first / mean));
                ::testing::Test::RecordProperty("wall_Fn_max_over_mean_" + tag,
                                                as_text(*range.second / mean));
            }
}

// Two resting disks squeezed between two walls (overlaps of 0.1 dp at each
// contact), at rest, the scene symmetric under the mirror y -> -y: the
// column must not start to spin. A contact law that reads the material state
// (density, sound speed, volume) of the particle owning a rim segment
// instead of the state along the segment pushes harder on one side of every
// contact, the same hand each time: the rim points and the outline law did,
// and this column reached R omega = 0.008-0.016 m/s in 400 steps. With
// the state interpolated along the segment the mirror symmetry holds to
// round-off (< 1e-9 m/s asserted; measured values recorded).
TEST(Wall, SqueezedColumnDoesNotSpin)
{
    for (int particles : {37, 61})
        for (const std::string options :
             {"normal colour rim_points 2", "normal outline curve circles"}) {
            Lammps lmp;
            lmp.cmds(disk_scene(particles, ""));
            const double dp = ring_spacing(particles, RADIUS), centre = RADIUS - 0.05 * dp;
            const double wall = 2.0 * RADIUS - 0.2 * dp;
            lmp.cmds({"create_atoms 0 single " + std::to_string(-centre) +
                          " 0 0 mol disk 1 rotate 0 0 0 1",
                      "create_atoms 0 single " + std::to_string(centre) +
                          " 0 0 mol disk 2 rotate 0 0 0 1",
                      "group a molecule 1", "group b molecule 2", "fix int all sphgran/integrate",
                      "fix contact all sphgran/contact " + options,
                      "fix wall all sphgran/wall xlo " + std::to_string(-wall) + " xhi " +
                          std::to_string(wall),
                      "run 400"});
            const double spin_a =
                RADIUS * std::fabs(lmp.equal("angmom(a,z)") / lmp.equal("inertia(a,zz)"));
            const double spin_b =
                RADIUS * std::fabs(lmp.equal("angmom(b,z)") / lmp.equal("inertia(b,zz)"));
            EXPECT_GT(lmp.equal("f_wall[1]"), 0.0) << particles << " " << options;
            EXPECT_GT(lmp.equal("f_contact[1]"), 0.0) << particles << " " << options;
            EXPECT_LT(std::max(spin_a, spin_b), 1e-9) << particles << " " << options;
            ::testing::Test::RecordProperty("column_rim_speed_" + std::to_string(particles) + "_" +
                                                options,
                                            as_text(std::max(spin_a, spin_b)));
        }
}

// A disk squeezed between two walls at an orientation where the outline
// law's registration torque turns it (bench/settled_registration): with
// resultant centres each wall's pushes pass through its centre of mass and
// it does not turn; without, it does.
TEST(Wall, CentredResultantSqueezedDiskDoesNotTurn)
{
    for (const std::string resultant : {" resultant nodes", " resultant centres"}) {
        Lammps lmp;
        lmp.cmds(disk_scene(61, ""));
        const double dp = ring_spacing(61, RADIUS), wall = RADIUS - 0.1 * dp;
        lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 5 0 0 1",
                  "fix int all sphgran/integrate",
                  "fix contact all sphgran/contact normal outline curve bspline" + resultant,
                  "fix wall all sphgran/wall xlo " + std::to_string(-wall) + " xhi " +
                      std::to_string(wall),
                  "run 1000"});
        const double spin =
            RADIUS * std::fabs(lmp.equal("angmom(all,z)") / lmp.equal("inertia(all,zz)"));
        EXPECT_GT(lmp.equal("f_wall[1]"), 0.0) << resultant;
        if (resultant == " resultant nodes")
            EXPECT_GT(spin, 1e-6) << resultant;
        else
            EXPECT_LT(spin, 1e-12) << resultant;
        ::testing::Test::RecordProperty("squeezed_rim_speed" + resultant, as_text(spin));
    }
}

// The wall needs the contact fix's rim segments of the same step.
// One contact model: a wall takes fix sphgran/contact's (its law and its
// Eq. 43 contact length per particle, area), and the push of a resting disk
// is proportional to that length (Eq. 43 weighs the traction by it; the
// overlap at run 0 does not depend on it). A wall given another area than
// the contact fix's stops with an error.
TEST(Wall, TakesTheContactFixsModel)
{
    for (const std::string law :
         {"normal colour ", "normal colour rim_points 2 ", "normal outline curve circles "}) {
        const double whole = pressed_on_wall(61, "xhi", 0.15, 0.0, law).push;
        const double half  = pressed_on_wall(61, "xhi", 0.15, 0.0, law + "area 0.5").push;
        EXPECT_GT(whole, 0.0) << law;
        EXPECT_NEAR(half / whole, 0.5, 1e-12) << law;
    }
    auto scene = disk_scene(61, "");
    scene.insert(scene.end(),
                 {"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "fix contact all sphgran/contact area 0.5",
                  "fix wall all sphgran/wall xhi 0.0031 area 0.7"});
    expect_error(scene, "run 0",
                 "area 0.7 differs from fix sphgran/contact contact's 0.5.*give area there only");
    // the model is taken at each run: without the contact fix the wall is
    // back to its own area (1)
    Lammps lmp;
    lmp.cmds(disk_scene(61, ""));
    const double position = RADIUS - 0.15 * ring_spacing(61, RADIUS);
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate",
              "fix contact all sphgran/contact normal colour area 0.5",
              "fix wall all sphgran/wall xhi " + std::to_string(position), "run 0"});
    const double with_contact = -lmp.equal("fcm(all,x)");
    lmp.cmds({"unfix contact", "run 0"});
    EXPECT_NEAR(-lmp.equal("fcm(all,x)") / with_contact, 2.0, 1e-12);
}

TEST(Wall, RimPointsNeedTheContactFixFirst)
{
    auto scene = disk_scene(61, "");
    scene.insert(scene.end(),
                 {"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "fix wall all sphgran/wall ylo -0.0031",
                  "fix contact all sphgran/contact"});
    expect_error(scene, "run 0", "define the contact fix before the wall fix");
}

// A disk sliding on a wall across the boundary of two ranks: the rim points'
// (and the outline law's) pushes on ghosts return to their owners, so 1 and
// 2 ranks agree.
TEST(Wall, RimPointsOnOneRankAndTwoRanksAgree)
{
    int nprocs, me;
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
    const double dp = ring_spacing(61, RADIUS);
    for (const std::string options : {"normal colour rim_points 2", "normal outline curve circles",
                                      "normal outline curve bspline resultant centres"}) {
        auto scene = disk_scene(61, "");
        scene.insert(scene.end(),
                     {"create_atoms 0 single 0 0 0 mol disk 1 rotate 3 0 0 1",
                      "fix int all sphgran/integrate", "fix contact all sphgran/contact " + options,
                      "fix wall all sphgran/wall ylo " + std::to_string(-RADIUS + 0.1 * dp),
                      "velocity all set 0.5 -0.5 NULL",
                      "fix push all ave/time 1 1 1 f_wall[3] ave running"});
        const std::vector<Lammps::Field> fields = {Lammps::X, Lammps::Y, Lammps::VX, Lammps::VY};
        State serial(fields.size());
        double serial_push = 0.0;
        if (me == 0) {
            Lammps lmp(MPI_COMM_SELF);
            lmp.cmds(scene);
            lmp.cmd("run 1500");
            serial      = state_of(lmp, fields);
            serial_push = lmp.equal("f_push");
        }
        broadcast(serial, 0);
        MPI_Bcast(&serial_push, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
        scene.insert(scene.begin() + 4, "processors 2 1 1");
        Lammps lmp(MPI_COMM_WORLD);
        lmp.cmds(scene);
        lmp.cmd("run 1500");
        EXPECT_GT(serial_push, 0.0) << options;
        EXPECT_NEAR(lmp.equal("f_push"), serial_push, 1e-10 * serial_push) << options;
        const double worst = relative_difference(serial, state_of(lmp, fields));
        EXPECT_LT(worst, 1e-10) << options;
        ::testing::Test::RecordProperty("wall_one_vs_two_ranks_" + options, as_text(worst));
    }
}

namespace {

void one_rank_and_two_ranks_agree(std::vector<std::string> scene, const std::string &normal)
{
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    const std::vector<Lammps::Field> fields = {Lammps::X, Lammps::Y, Lammps::VX, Lammps::VY};
    // running means of the touching pairs and of the couple of the contact
    // forces, summed over the ranks
    scene.insert(scene.end(), {"fix touching all ave/time 1 1 1 f_contact[1] ave running",
                               "fix couple all ave/time 1 1 1 f_contact[4] ave running"});
    State serial(fields.size() + 1);
    if (me == 0) {
        Lammps lmp(MPI_COMM_SELF);
        lmp.cmds(scene);
        lmp.cmd("run 3000");
        serial = state_of(lmp, fields);
        serial.push_back({lmp.equal("f_touching"), lmp.equal("f_couple")});
    }
    broadcast(serial, 0);

    scene.insert(scene.begin() + 4, "processors 2 1 1");
    Lammps lmp(MPI_COMM_WORLD);
    lmp.cmds(scene);
    lmp.cmd("run 3000");
    // the disks touch from about step 2000 on: the comparison covers contact
    const std::vector<double> contact = serial.back();
    serial.pop_back();
    EXPECT_GT(contact[0], 0.0) << normal;
    EXPECT_EQ(lmp.equal("f_touching"), contact[0]) << normal;
    EXPECT_NEAR(lmp.equal("f_couple"), contact[1], 1e-9 * std::fabs(contact[1]) + 1e-15) << normal;
    ::testing::Test::RecordProperty("mean_contact_couple_" + normal, as_text(contact[1]));
    const double worst = relative_difference(serial, state_of(lmp, fields));
    EXPECT_LT(worst, 1e-10) << normal;
    ::testing::Test::RecordProperty("one_vs_two_ranks_relative_difference_" + normal,
                                    as_text(worst));
}

} // namespace

// Disks on two ranks collide exactly as on one, with each contact normal and
// with the colour law's rim points.
TEST(Collision, OneRankAndTwoRanksAgree)
{
    int nprocs;
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    if (nprocs < 2) GTEST_SKIP() << "run under mpirun -np 2";
    for (const char *normal : {"average", "central", "colour"})
        one_rank_and_two_ranks_agree(
            two_disks(1.0, 0.3 * RADIUS, 61, std::string("normal ") + normal), normal);
    // the rim points' forces on ghosts return to their owners (reverse comm)
    one_rank_and_two_ranks_agree(two_disks(1.0, 0.3 * RADIUS, 61, "normal colour rim_points 2"),
                                 "colour_rim_points");
    // the outline law's forces on ghosts too, and its chains across the ranks
    one_rank_and_two_ranks_agree(two_disks(1.0, 0.3 * RADIUS, 61, "normal outline curve circles"),
                                 "outline");
    one_rank_and_two_ranks_agree(
        two_disks(1.0, 0.3 * RADIUS, 61, "normal outline curve bspline resultant nodes"),
        "outline_bspline");
    // sides one: every rank picks the same side (the disk of the lower ID)
    one_rank_and_two_ranks_agree(
        two_disks(1.0, 0.3 * RADIUS, 61, "normal outline curve bspline sides one resultant nodes"),
        "outline_bspline_one_side");
    // resultant centres: a contact's moments summed over the ranks
    one_rank_and_two_ranks_agree(
        two_disks(1.0, 0.3 * RADIUS, 61, "normal outline curve bspline resultant centres"),
        "outline_bspline_centres");
}

// The same for a disk and one 1.4 times larger on 1.4 times the spacing
// (the bidisperse packings): each disk's colour is taken with its own
// kernel and the touching point with the other's particle diameter; the
// outline law at 37 and 61 particles, and its B-spline curve (each disk's
// shrink its own).
TEST(Contact, ColourLawTouchesAtTheOutlineOfALargerDisk)
{
    const double ratio = 1.4;
    for (const std::string options :
         {"normal colour", "normal outline curve circles", "normal outline curve circles P61",
          "normal outline curve bspline"})
        for (double turn : {0.0, 10.0}) {
            const bool p61      = options == "normal outline curve circles P61";
            const int particles = p61 ? 61 : 37;
            const double dp     = ring_spacing(particles, RADIUS);
            const std::string disk =
                source_dir() + "/examples/disks/disk" + std::to_string(particles);
            for (double gap : {0.05, -0.05}) {
                Lammps lmp;
                lmp.cmds(
                    {"units si", "dimension 2", "boundary f f p", "atom_style sphgran",
                     "region box block -0.03 0.03 -0.03 0.03 -1e-3 1e-3", "create_box 2 box",
                     "molecule disk " + disk + ".mol", "molecule large " + disk + "-large.mol",
                     "create_atoms 0 single 0 0 0 mol disk 1 rotate " + std::to_string(turn) +
                         " 0 0 1",
                     "create_atoms 0 single " + std::to_string(RADIUS * (1 + ratio) + gap * dp) +
                         " 0 0 mol large 2 rotate 0 0 0 1",
                     "group b molecule 2", "pair_style sphgran/elastic",
                     "pair_coeff 1 1 " + source_dir() + "/potentials/lead.sphgran h " +
                         std::to_string(1.5 * dp) + " dp " + std::to_string(dp),
                     "pair_coeff 2 2 " + source_dir() + "/potentials/lead.sphgran h " +
                         std::to_string(1.5 * ratio * dp) + " dp " + std::to_string(ratio * dp),
                     "neighbor " + std::to_string(0.3 * dp) + " bin",
                     "fix int all sphgran/integrate",
                     "fix contact all sphgran/contact " +
                         (p61 ? options.substr(0, options.size() - 4) : options),
                     "run 0"});
                const double fx = lmp.equal("fcm(b,x)");
                if (gap > 0.0)
                    EXPECT_EQ(fx, 0.0) << "turn " << turn << " " << options;
                else
                    EXPECT_GT(fx, 0.0) << "turn " << turn << " " << options;
            }
        }
}

// Disks created on top of each other get a WARNING at their first run;
// disks that merely touch do not.
TEST(Contact, OverlappingDisksAreWarnedAbout)
{
    const double dp = ring_spacing(61, RADIUS);
    for (const std::string law : {"colour", "outline curve bspline"})
        for (double overlap : {0.15, 1.5}) {
            Lammps lmp;
            lmp.cmds(disk_scene(61, ""));
            lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                      "create_atoms 0 single " + std::to_string(2.0 * RADIUS - overlap * dp) +
                          " 0 0 mol disk 2 rotate 0 0 0 1",
                      "fix int all sphgran/integrate",
                      "fix contact all sphgran/contact normal " + law});
            const int before = lmp.lmp->error->get_numwarn();
            lmp.cmd("run 0");
            EXPECT_EQ(lmp.lmp->error->get_numwarn() - before, overlap > 1.0 ? 1 : 0)
                << law << overlap;
            lmp.cmd("run 0"); // once: not again at the next run
            EXPECT_EQ(lmp.lmp->error->get_numwarn() - before, overlap > 1.0 ? 1 : 0)
                << law << overlap;
        }
}

// Two disks in contact continue across a restart file written during the
// run as if the run had not stopped: the colour law's reference colours come from the file (the
// disks are deformed when it is written, so recomputing them would not do).
TEST(Contact, ColourLawContinuesAcrossRestart)
{
    int nprocs;
    MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
    for (const std::string options :
         {"normal colour", "normal colour rim_points 2", "normal outline curve circles",
          "normal outline curve bspline"}) {
        // written at step 2300 of the 2600 ('*' is the step)
        const std::string stem = "sphgran_contact_restart." + std::to_string(nprocs) +
                                 (options == "normal colour"                  ? ""
                                  : options == "normal colour rim_points 2"   ? ".rim"
                                  : options == "normal outline curve circles" ? ".outline"
                                                                              : ".bspline");
        const std::string root = stem + ".*.bin", file = stem + ".2300.bin";
        const std::vector<Lammps::Field> fields = {Lammps::X, Lammps::Y, Lammps::VX, Lammps::VY};
        State continued, restarted;
        double touching;
        {
            Lammps lmp;
            lmp.cmds(two_disks(1.0, 0.3 * RADIUS, 61, options));
            // lists rebuilt at the step of the file and atoms never sorted (a run's
            // setup sorts them), so that both runs sum the forces in the same
            // order: the order alone makes 1e-12 here (a 1e-18 m displacement of
            // one atom grows to 1.8e-12 over the 300 steps of contact)
            lmp.cmds({"neigh_modify every 100 delay 0 check no", "atom_modify sort 0 0.0",
                      "restart 2300 " + root, "run 2600"});
            touching  = lmp.equal("f_contact[1]");
            continued = state_of(lmp, fields);
        }
        {
            Lammps lmp;
            lmp.cmds({"read_restart " + file,
                      "neighbor " + std::to_string(0.3 * ring_spacing(61, RADIUS)) + " bin",
                      "neigh_modify every 100 delay 0 check no", "atom_modify sort 0 0.0",
                      "fix int all sphgran/integrate", "fix contact all sphgran/contact " + options,
                      "run 300"});
            restarted = state_of(lmp, fields);
        }
        EXPECT_GT(touching, 0.0) << options; // the comparison covers contact
        expect_restart_continues(continued, restarted, file,
                                 options == "normal colour" ? "" : "_" + options);
    }
}

// The cyclic waveform drives a wall through a variable and continues across
// a restart file written during the run as if the run had not stopped.
TEST(Cyclic, WaveformDrivesAWallAndSurvivesRestart)
{
    const std::string file                  = "sphgran_cyclic_test.150.bin";
    const std::vector<std::string> protocol = {
        "fix cyc all sphgran/cyclic amplitude 1e-4 speed 5 hold 1e-5 cycles 2",
        "variable xhi equal 0.0031-f_cyc[1]", "fix wall all sphgran/wall xhi v_xhi"};
    double continued_position, continued_force, restarted_position, restarted_force;
    {
        Lammps lmp;
        lmp.cmds(disk_scene(61, ""));
        lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                  "fix int all sphgran/integrate", "fix contact all sphgran/contact"});
        lmp.cmds(protocol);
        lmp.cmds({"restart 150 sphgran_cyclic_test.*.bin", "run 250"});
        // 250 steps of 1e-7 s: compressing for 2e-5 s, then holding
        EXPECT_NEAR(lmp.equal("f_cyc[1]"), 1e-4, 1e-12);
        EXPECT_EQ(lmp.equal("f_cyc[4]"), 2.0);
        EXPECT_GT(lmp.equal("f_wall[2]"), 0.0);
        continued_position = lmp.equal("f_wall[6]");
        continued_force    = lmp.equal("f_wall[2]");
    }
    {
        Lammps lmp;
        lmp.cmds({"read_restart " + file, "neighbor 2e-4 bin", "fix int all sphgran/integrate",
                  "fix contact all sphgran/contact"});
        lmp.cmds(protocol);
        lmp.cmd("run 100");
        restarted_position = lmp.equal("f_wall[6]");
        restarted_force    = lmp.equal("f_wall[2]");
    }
    EXPECT_DOUBLE_EQ(restarted_position, continued_position);
    EXPECT_NEAR(restarted_force, continued_force, 1e-12 * std::fabs(continued_force));
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me == 0) std::remove(file.c_str());
}

// Brazilian test (examples/brazilian): a disk squeezed between two walls
// that push two rim particles each, at +-alpha = +-30/K degrees from the load
// axis. The SPH estimate (the Shepard average over 2h around the centre of
// the time-averaged particle stresses, artificial stress off) approaches the
// same average of the exact field as the disk resolution grows; the exact
// field varies over the kernel (its Shepard average lies 13% below the
// centre's value in sigma_xx at 61 particles), so it is the reference, not
// the centre's closed form.
namespace {
struct CentreErrors {
    double force_balance, error_xx, error_yy;
};

// The exact stress (xx, yy, xy) of a disk of radius R under vertical forces F/2 at
// +-alpha from each pole: the four forces' Flamant fields, -(2P/pi) (e.d)/r
// e (x) e from each force's point, and the uniform tension F cos(alpha) /
// (pi R) that frees the rim (tools/brazilian.py, disk_stress).
std::array<double, 3> two_point_stress(double x, double y, double force, double alpha, double R)
{
    const double tension         = force * std::cos(alpha) / (M_PI * R);
    std::array<double, 3> stress = {tension, tension, 0.0};
    for (double pole : {1.0, -1.0})
        for (double side : {1.0, -1.0}) {
            const double rx = x - R * side * std::sin(alpha), ry = y - R * pole * std::cos(alpha);
            const double r = std::hypot(rx, ry), ex = rx / r, ey = ry / r;
            const double radial = -(force / M_PI) * (-pole * ey) / r; // P = F/2, d = (0, -pole)
            stress[0] += radial * ex * ex;
            stress[1] += radial * ey * ey;
            stress[2] += radial * ex * ey;
        }
    return stress;
}

// The Brazilian scene (examples/brazilian's load) with the disk of the
// molecule file given; the time-averaged rho, e, s_xx, s_yy per particle
// are left in fix "state"; returns the two walls' mean forces
std::array<double, 2> run_brazilian(Lammps &lmp, int particles, const std::string &molecule,
                                    const std::string &pair_options, const std::string &contact)
{
    auto scene = disk_scene(particles, pair_options, 0.006);
    scene[6]   = "molecule disk " + molecule; // the scene's template line
    lmp.cmds(scene);
    const int rings = outer_ring(particles);
    const double dp = ring_spacing(particles, RADIUS), alpha = 30.0 / rings * M_PI / 180.0;
    const double top = (RADIUS - dp / 2) * std::cos(alpha) + dp / 2;
    const int steps = 7000, tail = 2800;
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "fix int all sphgran/integrate", "fix contact all sphgran/contact " + contact,
              "variable travel equal 0.05*time*(time<3e-4)+15e-6*(time>=3e-4)",
              "variable top equal " + std::to_string(top) + "-v_travel",
              "variable bottom equal -v_top", "fix walls all sphgran/wall ylo v_bottom yhi v_top",
              "compute state all property/atom rho esph sxx syy",
              "fix state all ave/atom 1 " + std::to_string(tail) + " " + std::to_string(steps) +
                  " c_state[1] c_state[2] c_state[3] c_state[4]",
              "fix force all ave/time 1 " + std::to_string(tail) + " " + std::to_string(steps) +
                  " f_walls[3] f_walls[4]",
              "run " + std::to_string(steps)});
    return {lmp.equal("f_force[1]"), lmp.equal("f_force[2]")};
}

CentreErrors brazilian(int particles)
{
    Lammps lmp;
    const auto forces     = run_brazilian(lmp, particles,
                                          source_dir() + "/examples/disks/disk" +
                                              std::to_string(particles) + "-poles.mol",
                                          "artificial_stress off", "");
    const double f_bottom = forces[0], f_top = forces[1];
    const double force = 0.5 * (f_bottom + f_top);
    const double dp    = ring_spacing(particles, RADIUS);
    const double alpha = 30.0 / outer_ring(particles) * M_PI / 180.0;

    auto *fix = lmp.lmp->modify->get_fix_by_id("state");
    const SPHGRAN::MieGrueneisen eos(lead_material());
    const SPHGRAN::CubicSpline2D kernel(1.5 * dp);
    double sums[5] = {0.0, 0.0, 0.0, 0.0, 0.0}, all[5];
    auto *atom     = lmp.lmp->atom;
    for (int i = 0; i < atom->nlocal; i++) {
        const double *s = fix->array_atom[i];
        const double x = atom->x[i][0], y = atom->x[i][1];
        const double w                    = atom->rmass[i] / s[0] * kernel.value(std::hypot(x, y));
        const double p                    = eos.pressure(s[0], s[1]);
        const std::array<double, 3> exact = two_point_stress(x, y, force, alpha, RADIUS);
        sums[0] += w * (s[2] - p);
        sums[1] += w * (s[3] - p);
        sums[2] += w * exact[0];
        sums[3] += w * exact[1];
        sums[4] += w;
    }
    MPI_Allreduce(sums, all, 5, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return {f_top / f_bottom - 1.0, all[0] / all[2] - 1.0, all[1] / all[3] - 1.0};
}

// the centre particle's sigma_xx, sigma_yy against the closed form at the
// centre, for a template of tools/make_disk.py --poles with the volumes
// given (written to the working directory), with hourglass control
std::array<double, 2> brazilian_centre(int particles, const std::string &volumes)
{
    const std::string molecule =
        "brazilian_test." + std::to_string(particles) + "." + volumes + ".mol";
    int me;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me == 0) {
        const std::string make = "/usr/bin/python3 " + source_dir() +
                                 "/tools/make_disk.py --poles --particles " +
                                 std::to_string(particles) + " --volumes " + volumes + " -o " +
                                 molecule + " > /dev/null";
        EXPECT_EQ(std::system(make.c_str()), 0) << make;
    }
    MPI_Barrier(MPI_COMM_WORLD);
    Lammps lmp;
    const auto forces =
        run_brazilian(lmp, particles, molecule, "lagrangian total hourglass 5", "normal colour");
    const double force                = 0.5 * (forces[0] + forces[1]);
    const double alpha                = 30.0 / outer_ring(particles) * M_PI / 180.0;
    const std::array<double, 3> exact = two_point_stress(0.0, 0.0, force, alpha, RADIUS);
    auto *fix                         = lmp.lmp->modify->get_fix_by_id("state");
    auto *atom                        = lmp.lmp->atom;
    double local[2]                   = {0.0, 0.0}, centre[2];
    for (int i = 0; i < atom->nlocal; i++)
        if (atom->tag[i] == 1) { // the template's first particle is the centre
            const double *s = fix->array_atom[i];
            const double p  = SPHGRAN::MieGrueneisen(lead_material()).pressure(s[0], s[1]);
            local[0]        = s[2] - p;
            local[1]        = s[3] - p;
        }
    MPI_Allreduce(local, centre, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    if (me == 0) std::remove(molecule.c_str());
    return {centre[0] / exact[0] - 1.0, centre[1] / exact[1] - 1.0};
}
} // namespace

TEST(Wall, ExactBrazilianFieldAtTheCentre)
{
    // the superposition gives the closed form at the centre (examples/brazilian)
    const double force = 4.0e4, alpha = 7.5 * M_PI / 180.0, scale = 2 * force / (M_PI * 2 * RADIUS);
    const std::array<double, 3> centre = two_point_stress(0.0, 0.0, force, alpha, RADIUS);
    EXPECT_NEAR(centre[0], scale * std::cos(3 * alpha), 1e-12 * scale);
    EXPECT_NEAR(centre[1], -scale * (2 * std::cos(alpha) + std::cos(3 * alpha)), 1e-12 * scale);
    EXPECT_NEAR(centre[2], 0.0, 1e-12 * scale);
    // and frees the rim away from the loads: no traction just inside it (the
    // traction there is of order depth / R of the stress, 1e-7 here)
    for (double theta : {0.0, 0.3, 1.0, 2.0, 2.8, -0.7, -1.2}) {
        const double nx = std::cos(theta), ny = std::sin(theta), depth = 1e-7 * RADIUS;
        const std::array<double, 3> s =
            two_point_stress((RADIUS - depth) * nx, (RADIUS - depth) * ny, force, alpha, RADIUS);
        EXPECT_NEAR(s[0] * nx + s[2] * ny, 0.0, 1e-5 * scale) << "theta " << theta;
        EXPECT_NEAR(s[2] * nx + s[1] * ny, 0.0, 1e-5 * scale) << "theta " << theta;
    }
}

// The compression along the load line converges at least at first order
// (the error halves or better as dp shrinks 1.8 times from 19 to 61
// particles: -34.5% to -5.4%); the tension across it is recorded (-27.9%
// and +4.5%), not asserted: the open part of the Brazilian comparison
// (examples/brazilian/README.md). (Until 2026-12-21 the disk was created
// without "rotate", which LAMMPS reads as a random turn: the walls did not
// load the two pole particles; -30.7% to -4.5% and -7.4% / +7.1% then.)
TEST(Wall, BrazilianCentreStressesConverge)
{
    const CentreErrors coarse = brazilian(19), fine = brazilian(61);
    EXPECT_NEAR(fine.force_balance, 0.0, 1e-6);
    EXPECT_LT(std::fabs(fine.error_yy), 0.5 * std::fabs(coarse.error_yy));
    ::testing::Test::RecordProperty("error_xx_19", as_text(coarse.error_xx));
    ::testing::Test::RecordProperty("error_yy_19", as_text(coarse.error_yy));
    ::testing::Test::RecordProperty("error_xx_61", as_text(fine.error_xx));
    ::testing::Test::RecordProperty("error_yy_61", as_text(fine.error_yy));
}

// With hourglass control (lagrangian total hourglass 5) the centre particle
// agrees with its neighbours, and with the annulus shares of the disk's
// area (make_disk.py --volumes annulus) its stresses converge to the closed
// form as the disk is refined (examples/brazilian/README.md): at 127 and
// 217 particles sigma_yy within 1.5% (measured +0.4% and -0.5%) and
// sigma_xx, a first-order error, falling at least as (K + 1/2) does, 6.5 /
// 8.5 (measured +7.3% to +4.3%); with the equal shares of the committed
// templates, which give the centre particle a third more than its area,
// sigma_yy is off by more than 5% at 217 particles and grows (measured
// -5.6% and -6.4%)
TEST(Wall, BrazilianCentreConvergesWithAnnulusVolumes)
{
    const auto coarse = brazilian_centre(127, "annulus"), fine = brazilian_centre(217, "annulus");
    const auto coarse_equal = brazilian_centre(127, "equal"),
               fine_equal   = brazilian_centre(217, "equal");
    EXPECT_LT(std::fabs(coarse[1]), 0.015);
    EXPECT_LT(std::fabs(fine[1]), 0.015);
    EXPECT_LT(std::fabs(fine[0]), (6.5 / 8.5) * std::fabs(coarse[0]));
    EXPECT_GT(std::fabs(fine_equal[1]), 0.05);
    EXPECT_GT(std::fabs(fine_equal[1]), std::fabs(coarse_equal[1]));
    for (const auto &[name, value] :
         std::vector<std::pair<std::string, double>>{{"annulus_xx_127", coarse[0]},
                                                     {"annulus_yy_127", coarse[1]},
                                                     {"annulus_xx_217", fine[0]},
                                                     {"annulus_yy_217", fine[1]},
                                                     {"equal_xx_127", coarse_equal[0]},
                                                     {"equal_yy_127", coarse_equal[1]},
                                                     {"equal_xx_217", fine_equal[0]},
                                                     {"equal_yy_217", fine_equal[1]}})
        ::testing::Test::RecordProperty("centre_error_" + name, as_text(value));
}

// Two colliding disks make one disk contact: Z = 1, both rattlers.
// The computes share one gather of the disks' contacts and centres per force
// evaluation: what they read is the state of the last evaluation, step by
// step, as two disks approach and touch (centres against the particles' own
// mean positions, the disk pair's force against the sum of its particle
// contacts), and asking twice in one step gives the same.
TEST(Contact, OutputGathersFollowEachEvaluation)
{
    Lammps lmp;
    lmp.cmds(two_disks(1.0, 0.0));
    lmp.cmd("run 0");
    auto *contact =
        dynamic_cast<LAMMPS_NS::FixSPHGranContact *>(lmp.lmp->modify->get_fix_by_id("contact"));
    ASSERT_NE(contact, nullptr);
    int touching_steps = 0;
    for (int k = 0; k < 80; k++) { // they meet after about 2000 steps
        lmp.cmd("run 50 pre no post no");
        const double xa = lmp.equal("xcm(a,x)"), xb = lmp.equal("xcm(b,x)");
        const std::vector<double> centres = contact->disk_centres();
        EXPECT_NEAR(centres[3], xa, 1e-15) << "step " << 50 * (k + 1);
        EXPECT_NEAR(centres[6], xb, 1e-15) << "step " << 50 * (k + 1);
        EXPECT_EQ(contact->disk_centres(), centres);
        double fx = 0.0;
        for (const auto &c : contact->particle_contacts())
            fx += c.disk_i == 1 ? c.fx : -c.fx; // on disk 2 from disk 1
        const auto disks = contact->disk_contacts();
        if (fx == 0.0) {
            EXPECT_TRUE(disks.empty()) << "step " << 50 * (k + 1);
            continue;
        }
        touching_steps++;
        ASSERT_EQ(disks.size(), 1u);
        EXPECT_NEAR(disks[0].fx, fx, 1e-12 * std::fabs(fx));
        EXPECT_EQ(contact->disk_contacts()[0].fx, disks[0].fx);
    }
    EXPECT_GT(touching_steps, 2);
}

TEST(Coordination, TwoTouchingDisks)
{
    Lammps lmp;
    lmp.cmds(two_disks(1.0, 0.0));
    lmp.cmds({"compute z all sphgran/coord contact", "compute cl all sphgran/contact/local contact",
              "compute nrows all reduce sum c_cl[1] inputs local",
              "thermo_style custom step c_z[4] c_nrows", "run 0"});
    EXPECT_EQ(lmp.equal("c_z[4]"), 0.0);
    EXPECT_EQ(lmp.equal("c_z[1]"), 0.0);
    bool touched = false;
    for (int k = 0; k < 40 && !touched; k++) {
        lmp.cmd("run 100 pre no post no");
        if (lmp.equal("f_contact[1]") > 0.0) {
            touched = true;
            EXPECT_EQ(lmp.equal("c_z[4]"), 1.0);
            EXPECT_DOUBLE_EQ(lmp.equal("c_z[1]"), 1.0);
            EXPECT_EQ(lmp.equal("c_z[2]"), 0.0);
            EXPECT_EQ(lmp.equal("c_z[3]"), 1.0);
            EXPECT_EQ(lmp.equal("c_nrows"), 1.0); // disk IDs 1: the one row is (1, 2)
        }
    }
    EXPECT_TRUE(touched);
}

// A column of three disks held between two walls: the contact-network stress
// (disk-disk branches plus the disk-wall half branches) is the wall stress
// (Eq. 44) in equilibrium; the hold leaves a small vibration.
TEST(Pressure, ColumnOfDisksBetweenWalls)
{
    Lammps lmp;
    lmp.cmds(disk_scene(61, "", 0.012));
    const int rings = 4;
    const double dp = ring_spacing(61, RADIUS), spacing = 60.0 / rings;
    const double turn        = std::fmod(90.0 - spacing / 2.0, spacing);
    const double reach       = (RADIUS - dp / 2) * std::cos(spacing / 2 * M_PI / 180.0) + dp / 2;
    const std::string rotate = " rotate " + std::to_string(turn) + " 0 0 1";
    const double pitch       = 2.0 * reach; // disks touching face to face
    lmp.cmds({"create_atoms 0 single 0 -" + std::to_string(pitch) + " 0 mol disk 1" + rotate,
              "create_atoms 0 single 0 0 0 mol disk 2" + rotate,
              "create_atoms 0 single 0 " + std::to_string(pitch) + " 0 mol disk 3" + rotate,
              "fix int all sphgran/integrate", "fix contact all sphgran/contact",
              "variable travel equal 0.05*time*(time<3e-4)+15e-6*(time>=3e-4)",
              "variable top equal " + std::to_string(pitch + reach) + "-v_travel",
              "variable bottom equal -v_top", "fix walls all sphgran/wall ylo v_bottom yhi v_top",
              "compute p all sphgran/pressure contact walls",
              "compute z all sphgran/coord contact rattler 2 walls walls",
              "fix avg all ave/time 1 2000 7000 c_p[*] f_walls[3] f_walls[4]", "run 7000"});
    // two disk-disk and two disk-wall contacts hold the column (no rattlers at 2)
    EXPECT_EQ(lmp.equal("c_z[4]"), 2.0);
    EXPECT_EQ(lmp.equal("c_z[5]"), 2.0);
    EXPECT_NEAR(lmp.equal("c_z[2]"), 8.0 / 3.0, 1e-12);
    const double wall_yy = lmp.equal("f_avg[2]"), network_yy = lmp.equal("f_avg[6]");
    const double force = 0.5 * (lmp.equal("f_avg[13]") + lmp.equal("f_avg[14]"));
    const double top   = lmp.equal("v_top");
    const double area  = 2.0 * top * 0.024; // between the walls, across the box
    EXPECT_NEAR(wall_yy, -force * 2.0 * top / area, 1e-9 * force * 2.0 * top / area);
    EXPECT_LT(wall_yy, 0.0);
    EXPECT_NEAR(network_yy / wall_yy, 1.0, 0.01);
    // at rest the kinetic stress is small: network plus kinetic pressure is the wall's
    EXPECT_LT(std::fabs(lmp.equal("f_avg[10]")), 1e-3 * std::fabs(wall_yy));
    EXPECT_NEAR(lmp.equal("f_avg[12]") / lmp.equal("f_avg[4]"), 1.0, 0.01);
    EXPECT_NEAR(lmp.equal("f_avg[1]"), 0.0, 1e-12);                        // no x walls
    EXPECT_NEAR(lmp.equal("f_avg[5]"), 0.0, 1e-3 * std::fabs(network_yy)); // column stays straight
    EXPECT_NEAR(lmp.equal("f_avg[4]"), -0.5 * wall_yy, 1e-12 * std::fabs(wall_yy));
    ::testing::Test::RecordProperty("network_over_wall", as_text(network_yy / wall_yy));
}

// The same coordination count serves a DEM run: the touching pairs of
// compute property/local (cutoff radius) between LAMMPS granular disks. A
// hexagonal flower of seven touching disks, an eighth hanging on it and a
// ninth far away: the last two are the rattlers.
TEST(Coordination, DemPairsFromPropertyLocal)
{
    Lammps lmp;
    lmp.cmds({"units si", "dimension 2", "boundary f f p", "atom_style sphere",
              "comm_modify vel yes", "region box block -10 10 -10 10 -1 1", "create_box 1 box",
              "create_atoms 1 single 0 0 0"});
    for (int k = 0; k < 6; k++)
        lmp.cmd("create_atoms 1 single " + std::to_string(1.99 * std::cos(k * M_PI / 3)) + " " +
                std::to_string(1.99 * std::sin(k * M_PI / 3)) + " 0");
    lmp.cmds({"create_atoms 1 single 3.98 0 0", "create_atoms 1 single 8 8 0",
              "set type 1 diameter 2.0", "set type 1 density 1.0", "pair_style granular",
              "pair_coeff * * hooke 1e3 0.5 tangential linear_nohistory 0 0",
              "compute touching all property/local patom1 patom2 cutoff radius",
              "compute z all sphgran/coord pairs c_touching", "thermo_style custom step c_z[1]",
              "run 0"});
    EXPECT_DOUBLE_EQ(lmp.equal("c_z[4]"), 13.0); // 6 spokes, 6 around the rim, 1 hanging
    EXPECT_NEAR(lmp.equal("c_z[1]"), 26.0 / 9.0, 1e-12);
    EXPECT_NEAR(lmp.equal("c_z[3]"), 2.0 / 9.0, 1e-12);
    EXPECT_NEAR(lmp.equal("c_z[2]"), 24.0 / 7.0, 1e-12);

    // a granular wall touching the hanging disk: with rattler 2 its wall
    // contact holds it; only the far disk is a rattler
    lmp.cmds(
        {"region right plane 4.975 0 0 -1 0 0",
         "fix right all wall/gran/region granular hooke 1e3 0.5 tangential linear_nohistory 0 0 "
         "region right contacts",
         "variable walls atom f_right[1]",
         "compute zw all sphgran/coord pairs c_touching rattler 2 walls v_walls",
         "thermo_style custom step c_zw[1]", "run 0"});
    EXPECT_EQ(lmp.equal("c_zw[5]"), 1.0);
    EXPECT_NEAR(lmp.equal("c_zw[1]"), 2.0 * 14.0 / 9.0, 1e-12);
    EXPECT_NEAR(lmp.equal("c_zw[3]"), 1.0 / 9.0, 1e-12);
    EXPECT_NEAR(lmp.equal("c_zw[2]"), 2.0 * 14.0 / 8.0, 1e-12);
}

// A disk gliding through a walled container without touching anything: no
// wall or network stress, and the kinetic stress is -M v v / A exactly.
TEST(Pressure, KineticStressOfAMovingDisk)
{
    Lammps lmp;
    lmp.cmds(disk_scene(19, ""));
    lmp.cmds({"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
              "velocity all set 3.0 -4.0 0", "fix int all sphgran/integrate",
              "fix contact all sphgran/contact",
              "fix walls all sphgran/wall xlo -0.015 xhi 0.015 ylo -0.01 yhi 0.01",
              "compute p all sphgran/pressure contact walls", "thermo_style custom step c_p[9]",
              "run 10"});
    const double mass = lmp.equal("mass(all)"), area = 0.03 * 0.02;
    EXPECT_NEAR(lmp.equal("c_p[9]"), -mass * 9.0 / area, 1e-9 * mass * 9.0 / area);
    EXPECT_NEAR(lmp.equal("c_p[10]"), -mass * 16.0 / area, 1e-9 * mass * 16.0 / area);
    EXPECT_NEAR(lmp.equal("c_p[11]"), mass * 12.0 / area, 1e-9 * mass * 12.0 / area);
    EXPECT_NEAR(lmp.equal("c_p[12]"), mass * 12.5 / area, 1e-9 * mass * 12.5 / area);
    EXPECT_EQ(lmp.equal("c_p[4]"), 0.0);
    EXPECT_EQ(lmp.equal("c_p[8]"), 0.0);
}
