// Bad input gets a LAMMPS ERROR that says what is wrong and how to fix it.
#include "sphgran_test.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

using namespace sphgran_test;

namespace {

const std::string lead = source_dir() + "/potentials/lead.sphgran";

std::vector<std::string> box_only(const std::string &dimension = "2")
{
    return {"units si",
            "dimension " + dimension,
            "boundary f f p",
            "atom_style sphgran",
            "region box block -0.01 0.01 -0.01 0.01 -1e-3 1e-3",
            "create_box 1 box"};
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string> &b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

std::vector<std::string> one_disk(const std::string &pair_options = "")
{
    auto scene = disk_scene(61, pair_options, 0.01);
    scene.push_back("create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1");
    return scene;
}

} // namespace

TEST(BadInput, PairStyleKeywords)
{
    const auto setup = box_only();
    expect_error(setup, "pair_style sphgran/elastic frobnicate 1",
                 "Unknown pair style sphgran/elastic keyword: frobnicate");
    expect_error(setup, "pair_style sphgran/elastic viscosity 1",
                 "keyword viscosity needs .off. or 2 value");
    expect_error(setup, "pair_style sphgran/elastic viscosity -1 1", "alpha and beta must be >= 0");
    expect_error(setup, "pair_style sphgran/elastic artificial_stress 0 4",
                 "epsilon and n must be > 0");
    expect_error(setup, "pair_style sphgran/elastic xsph 2", "xsph epsilon must be in \\(0, 1\\]");
    expect_error(setup, "pair_style sphgran/elastic gradient sideways",
                 "gradient must be 'corrected', 'plain' or 'quadratic'");
    expect_error(setup, "pair_style sphgran/elastic viscosity one 1", "Expected floating point");
    expect_error(setup, "pair_style sphgran/elastic momentum exact",
                 "momentum must be 'corrected' or 'paper'");
    expect_error(setup, "pair_style sphgran/elastic momentum corrected gradient plain",
                 "momentum corrected needs gradient corrected");
    expect_error(setup, "pair_style sphgran/elastic artificial_stress_work", "needs yes or no");
    expect_error(setup, "pair_style sphgran/elastic artificial_stress_work maybe",
                 "Expected boolean");
    expect_error(setup, "pair_style sphgran/elastic lagrangian eulerian",
                 "lagrangian must be 'updated' or 'total'");
    expect_error(setup, "pair_style sphgran/elastic lagrangian total artificial_stress 0.3 4",
                 "lagrangian total takes no artificial stress");
    expect_error(setup, "pair_style sphgran/elastic lagrangian total momentum paper",
                 "lagrangian total is a corrected form");
    expect_error(setup, "pair_style sphgran/elastic lagrangian total xsph 0.5",
                 "lagrangian total takes no XSPH");
    expect_error(setup, "pair_style sphgran/elastic gradient quadratic",
                 "gradient quadratic fits the reference configuration: it needs 'lagrangian "
                 "total'");
    expect_error(setup, "pair_style sphgran/elastic hourglass 5",
                 "hourglass compares each pair's length with what the deformation gradient F "
                 "predicts, and only the total form has F: it needs 'lagrangian total'");
    expect_error(setup, "pair_style sphgran/elastic lagrangian total hourglass -1",
                 "hourglass alpha must be >= 0");
    expect_error(setup, "pair_style sphgran/elastic lagrangian total hourglass",
                 "hourglass needs its alpha");
    expect_error(setup, "pair_style sphgran/elastic lagrangian total hourglass strong",
                 "Expected floating point");
    // a repeated pair_style starts from the defaults: lagrangian total is gone
    auto repeated = setup;
    repeated.push_back("pair_style sphgran/elastic lagrangian total");
    expect_error(repeated, "pair_style sphgran/elastic gradient quadratic",
                 "gradient quadratic fits the reference configuration");
}

TEST(BadInput, PairCoeff)
{
    const auto setup = with(box_only(), {"pair_style sphgran/elastic"});
    expect_error(setup, "pair_coeff 1 1", "Incorrect args for pair coefficients");
    expect_error(setup, "pair_coeff 1 1 " + lead + " h 1e-3", "h and particle spacing dp");
    expect_error(setup, "pair_coeff 1 1 " + lead + " h 1e-3 dp", "key dp has no value");
    expect_error(setup, "pair_coeff 1 1 " + lead + " h 5e-4 dp 6e-4",
                 "h 0.0005 is below dp 0.0006: .* use h >= dp");
    expect_error(setup, "pair_coeff 1 1 " + lead + " h 1e-3 dp 6e-4 colour 3",
                 "Unknown pair_coeff sphgran/elastic key colour");
    expect_error(setup, "pair_coeff 1 1 /no/such/lead.sphgran h 1e-3 dp 6e-4", "[Cc]annot open");
    expect_error(setup, "pair_coeff 1 1 inline rho0 11340 c 1190 h 1e-3 dp 6e-4",
                 "material value S is missing");
    expect_error(setup, "pair_coeff 1 1 " + lead + " h 1e-3 dp 6e-4 rho0 -1", "need rho0 > 0");
    expect_error(setup, "pair_coeff 2 2 " + lead + " h 1e-3 dp 6e-4",
                 "Numeric index 2 is out of bounds");
}

TEST(BadInput, OnlyTwoDimensions)
{
    auto scene = one_disk();
    scene[1]   = "dimension 3";
    scene[2]   = "boundary f f f";
    scene.push_back("fix int all sphgran/integrate");
    expect_error(scene, "run 0", "two-dimensional");
}

TEST(BadInput, StylesUsedTogetherWrongly)
{
    expect_error({"units si", "dimension 2", "boundary f f p"}, "atom_style hybrid sphere sphgran",
                 "Atom style sphgran cannot be part of atom_style hybrid");
    expect_error(one_disk(), "run 0", "needs fix sphgran/integrate");
    auto scene = one_disk();
    scene.push_back("pair_style zero 1e-3");
    scene.push_back("pair_coeff * *");
    scene.push_back("fix int all sphgran/integrate");
    expect_error(scene, "run 0", "requires pair_style sphgran/elastic");
    expect_error({"units si", "dimension 2", "atom_style atomic",
                  "region box block -0.01 0.01 -0.01 0.01 -1e-3 1e-3", "create_box 1 box",
                  "pair_style sphgran/elastic", "pair_coeff 1 1 " + lead + " h 1e-3 dp 6e-4",
                  "create_atoms 1 single 0 0 0", "mass 1 1.0", "fix int all nve"},
                 "run 0", "requires atom_style sphgran");
    // a second integrator would move the particles twice a step, a second
    // contact fix double every contact force
    auto moved = with(one_disk(), {"fix int all sphgran/integrate", "group half id <= 30"});
    expect_error(with(moved, {"fix twice half nve"}), "run 0",
                 "fix twice \\(nve\\) also moves 30 of its particles");
    auto pressed = with(moved, {"fix c1 all sphgran/contact normal outline"});
    expect_error(with(pressed, {"fix c2 all sphgran/contact"}), "run 0",
                 "Fix sphgran/contact: use one of them");
    // an integrator of other particles is not refused
    Lammps lammps;
    lammps.cmds(
        with(one_disk(), {"create_atoms 1 single 0.008 0 0", "set atom 62 mol 2 mass 5.348e-3",
                          "group disk molecule 1", "group other molecule 2",
                          "fix int disk sphgran/integrate", "fix other other nve"}));
    EXPECT_NO_THROW(lammps.cmd("run 0"));
}

TEST(BadInput, ParticlesWithoutADisk)
{
    auto scene = one_disk();
    scene.push_back("set atom 5 mol 0");
    scene.push_back("fix int all sphgran/integrate");
    expect_error(scene, "run 0", "1 particles have no molecule ID");
}

// a lead template with another material's rho0 (a new user's steel disk):
// every volume m / rho0 would be off by the density ratio, and the outline
// law's rim detection with it
TEST(BadInput, MassesMadeForAnotherDensity)
{
    auto steel = with(one_disk(), {"fix int all sphgran/integrate"});
    steel[8] += " rho0 7850"; // pair_coeff
    expect_error(steel, "run 0",
                 "particles of type 1 have volumes m / rho0 = 1.5.* dp\\^2, outside 0.75-1.25 "
                 "dp\\^2 .*tools/make_disk.py --rho0 7850");
    expect_error(with(one_disk(), {"fix int all sphgran/integrate", "set type 1 mass 1e-3"}),
                 "run 0", "volumes m / rho0 = 0.19.* dp\\^2");
    // the 37-particle template with the 61-particle disk's dp: (4.5 / 3.5)^2 x 1.04 = 1.72 dp^2
    auto coarse =
        with(disk_scene(61, "", 0.01), {"fix int all sphgran/integrate",
                                        "create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1"});
    coarse[6] = "molecule disk " + source_dir() + "/examples/disks/disk37.mol";
    expect_error(coarse, "run 0",
                 "volumes m / rho0 = 1.72.* dp\\^2.*or for another spacing than dp .*give "
                 "pair_coeff the template's dp");
}

// two disks given one molecule ID would never touch each other
TEST(BadInput, TwoDisksOfOneMolecule)
{
    for (const std::string law : {"colour", "outline"})
        expect_error(with(one_disk(), {"create_atoms 0 single 0.007 0 0 mol disk 2 rotate 0 0 0 1",
                                       "set mol 2 mol 1", "fix int all sphgran/integrate",
                                       "fix c all sphgran/contact normal " + law}),
                     "run 0", "molecule 1 is not one compact disk: a particle lies 1.[0-9]+ times");
}

// a disk with no rim particle has no outline, and other disks would pass
// through it unopposed
TEST(BadInput, OutlineLawWithoutARim)
{
    expect_error(with(one_disk(), {"fix int all sphgran/integrate",
                                   "fix c all sphgran/contact normal outline threshold 0.2"}),
                 "run 0",
                 "normal outline found 1 disks without rim particles \\(colour below threshold "
                 "0.2\\)");
}

// two particles of a disk at one place (a doubled create_atoms line) are
// named, not left to turn into NaN at the first kernel gradient
TEST(BadInput, CoincidentParticles)
{
    for (const std::string form : {"", "lagrangian total"}) {
        auto scene = one_disk(form);
        scene.push_back("create_atoms 1 single 0 0 0");
        scene.push_back("set atom 62 mol 1 mass 5.348e-3"); // a template particle's mass
        scene.push_back("fix int all sphgran/integrate");
        expect_error(scene, "run 0",
                     form.empty() ? "atoms [0-9]+ and [0-9]+ of disk 1 sit at the same position"
                                  : "sit at the same reference position");
    }
}

// lagrangian total needs every pair of a disk's reference configuration in
// the neighbor list: a particle moved out of its disk (here between two
// runs) is an error, not a disk that silently lost its bonds
TEST(BadInput, TotalLagrangianPairsLeftTheNeighborList)
{
    auto scene = disk_scene(61, "lagrangian total");
    scene.insert(scene.end(), {"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                               "fix int all sphgran/integrate", "run 0", "set atom 1 x 0.015"});
    expect_error(scene, "run 0", "reference pairs of the disks are no longer in the neighbor list");
}

TEST(BadInput, TimeStepAboveTheStableLimit)
{
    auto scene = one_disk();
    scene.push_back("fix int all sphgran/integrate");
    scene.push_back("timestep 1e-6"); // h / c_P = 7e-7 s
    expect_error(scene, "run 10", "time step 1e-06 s is above the stable limit");
}

TEST(BadInput, RunawayStopsWithAMessage)
{
    // a disk imploding at 1 km/s compresses by half within a few steps
    auto scene = one_disk();
    scene.insert(scene.end(),
                 {"fix int all sphgran/integrate check 1", "variable vx atom -1000*x/3.026e-3",
                  "variable vy atom -1000*y/3.026e-3", "velocity all set v_vx v_vy NULL",
                  "timestep 2e-8"});
    expect_error(scene, "run 200", "runaway at step|non-finite");
}

TEST(BadInput, FixKeywords)
{
    const auto scene = one_disk();
    expect_error(scene, "fix int all sphgran/integrate cfl 2", "cfl must be in \\(0, 1\\]");
    expect_error(scene, "fix int all sphgran/integrate check 0", "check must be >= 1");
    expect_error(scene, "fix int all sphgran/integrate cfl", "keyword cfl needs a value");
    expect_error(scene, "fix int all sphgran/integrate colour 1",
                 "Unknown fix sphgran/integrate keyword: colour");
    expect_error(with(scene, {"group one id 1", "group rest subtract all one",
                              "fix int1 one sphgran/integrate", "fix int2 rest sphgran/integrate"}),
                 "run 0", "sphgran/integrate: use one of them");
}

TEST(BadInput, ContactWallAndCyclic)
{
    auto scene = one_disk();
    scene.push_back("fix int all sphgran/integrate");
    expect_error(scene, "fix c all sphgran/contact threshold 1.5",
                 "threshold must be in \\(0, 1\\)");
    expect_error(scene, "fix c all sphgran/contact area -1", "area .* must be > 0");
    expect_error(scene, "fix c all sphgran/contact every 0", "every must be >= 1");
    expect_error(scene, "fix c all sphgran/contact critical_angle 200",
                 "critical_angle must be in");
    expect_error(scene, "fix c all sphgran/contact frobnicate 1",
                 "Unknown fix sphgran/contact keyword");
    expect_error(scene, "fix c all sphgran/contact rim_points 16", "rim_points must be 0-15");
    expect_error(scene, "fix c all sphgran/contact rim_points 2 normal central",
                 "rim_points refines the colour law only");
    expect_error(scene, "fix c all sphgran/contact interior maybe", "Expected boolean parameter");
    expect_error(scene, "fix c all sphgran/contact rim_points 2 normal outline",
                 "rim_points refines the colour law only");
    expect_error(scene, "fix c all sphgran/contact normal radial",
                 "normal must be 'outline'.*'colour'.*'average' \\(Eq. 41\\) or 'central'");
    expect_error(scene, "fix c all sphgran/contact normal colour curve bspline",
                 "curve bspline shapes the outline law's curve; use it with normal outline");
    expect_error(scene, "fix c all sphgran/contact normal outline curve spline",
                 "curve must be 'bspline'.*or 'circles'");
    expect_error(scene, "fix c all sphgran/contact normal colour sides one",
                 "sides chooses which disks' segments carry the outline law; use it with normal "
                 "outline");
    expect_error(scene, "fix c all sphgran/contact normal outline sides two",
                 "sides must be 'both'.*or 'one'");
    expect_error(scene, "fix c all sphgran/contact normal colour resultant centres",
                 "resultant centres applies to the outline law; use it with normal outline");
    expect_error(scene, "fix c all sphgran/contact normal outline resultant middle",
                 "resultant must be 'centres'.*or 'nodes'");
    // 7-particle disks have no rim segments: the outline law, the default,
    // would have gaps; the message names the law that serves them
    auto hexagons = disk_scene(7, "");
    hexagons.insert(hexagons.end(), {"create_atoms 0 single 0 0 0 mol disk 1 rotate 0 0 0 1",
                                     "fix int all sphgran/integrate"});
    for (const std::string law : {"", " normal outline"})
        expect_error(with(hexagons, {"fix c all sphgran/contact" + law}), "run 0",
                     "normal outline found 6 rim particles without two rim neighbours.*fewer "
                     "than 19 particles.*use normal colour");
    Lammps colour;
    colour.cmds(with(hexagons, {"fix c all sphgran/contact normal colour", "run 0"}));
    EXPECT_EQ(colour.equal("f_c[2]"), 6.0); // its outer ring is the boundary
    expect_error(with(scene, {"group one id 1"}), "fix c one sphgran/contact", "use group all");
    expect_error(scene, "fix w all sphgran/wall", "needs at least one of xlo");
    expect_error(scene, "fix w all sphgran/wall xhi", "xhi needs a value");
    expect_error(scene, "fix w all sphgran/wall xhi 0.005 xhi 0.006", "wall xhi given twice");
    expect_error(scene, "fix w all sphgran/wall zlo 0", "Unknown fix sphgran/wall keyword: zlo");
    expect_error(scene, "fix w all sphgran/wall xhi 0.005 law hertz",
                 "law must be 'colour' .* or 'mirror'");
    // six disks created on top of each other: the colour law refuses to push
    // a particle out of five disks at once instead of producing nonsense
    expect_error(with(scene, {"create_atoms 0 single 1e-5 0 0 mol disk 2 rotate 0 0 0 1",
                              "create_atoms 0 single 0 1e-5 0 mol disk 3 rotate 0 0 0 1",
                              "create_atoms 0 single -1e-5 0 0 mol disk 4 rotate 0 0 0 1",
                              "create_atoms 0 single 0 -1e-5 0 mol disk 5 rotate 0 0 0 1",
                              "create_atoms 0 single 2e-5 0 0 mol disk 6 rotate 0 0 0 1",
                              "fix c all sphgran/contact normal colour"}),
                 "run 0", "penetrates more than 4 other disks at once");
    // a wall through the disk, or outside the box, stops the run
    expect_error(with(scene, {"fix w all sphgran/wall xhi 0.001"}), "run 0",
                 "wall xhi at 0.001 has particles behind it");
    expect_error(with(scene, {"fix w all sphgran/wall xlo -0.5"}), "run 0", "outside the box");
    expect_error(with(scene, {"fix w all sphgran/wall xhi v_nothing"}), "run 0",
                 "variable nothing for wall xhi does not exist");
    // the contact styles need the SPH pair style
    expect_error({"units si", "dimension 2", "atom_style sphgran",
                  "region box block -0.01 0.01 -0.01 0.01 -1e-3 1e-3", "create_box 1 box",
                  "create_atoms 1 single 0 0 0", "set atom 1 mol 1", "set atom 1 mass 1",
                  "pair_style zero 1e-3", "pair_coeff * *", "fix c all sphgran/contact"},
                 "run 0", "Fix sphgran/contact requires pair_style sphgran/elastic");
    expect_error(scene, "fix cyc all sphgran/cyclic amplitude 0.02 speed 0.1",
                 "needs amplitude, speed, hold and cycles");
    expect_error(scene, "fix cyc all sphgran/cyclic amplitude 0.02 speed -1 hold 0 cycles 1",
                 "amplitude and speed must be > 0");
    expect_error(scene, "fix cyc all sphgran/cyclic amplitude 0.02 speed 1 hold 0 cycles 0",
                 "cycles must be >= 1");
    expect_error(scene, "compute cl all sphgran/contact/local",
                 "Illegal compute sphgran/contact/local");
    expect_error(scene, "compute z all sphgran/coord", "Illegal compute sphgran/coord");
    expect_error(scene, "compute p all sphgran/pressure int", "Illegal compute sphgran/pressure");
    expect_error(with(scene, {"fix c all sphgran/contact", "compute p all sphgran/pressure c int",
                              "thermo_style custom step c_p[4]"}),
                 "run 0", "int is not the ID of a fix sphgran/wall");
    expect_error(
        with(scene, {"compute p all sphgran/pressure int int", "thermo_style custom step c_p[4]"}),
        "run 0", "int is not the ID of a fix sphgran/contact");
    expect_error(scene, "compute z all sphgran/coord int neighbours 3",
                 "Unknown compute sphgran/coord keyword");
    expect_error(scene, "compute z all sphgran/coord int rattler 0", "rattler N must be >= 1");
    expect_error(
        with(scene, {"compute z all sphgran/coord int", "thermo_style custom step c_z[1]"}),
        "run 0", "int is not the ID of a fix sphgran/contact");
    expect_error(with(scene, {"compute cl all sphgran/contact/local int",
                              "dump d all local 1 /dev/null c_cl[1]"}),
                 "run 0", "int is not the ID of a fix sphgran/contact");
    expect_error(scene, "compute z all sphgran/coord pairs touching", "pairs needs c_<compute ID>");
    expect_error(with(scene, {"compute z all sphgran/coord pairs c_nothing",
                              "thermo_style custom step c_z[1]"}),
                 "run 0", "nothing is not a local compute with two columns of atom IDs");
    expect_error(scene, "compute z all sphgran/coord c walls", "walls needs a value");
    expect_error(scene, "compute z all sphgran/coord c walls v_w",
                 "walls needs the ID of a fix sphgran/wall");
    expect_error(scene, "compute z all sphgran/coord pairs c_t walls w", "walls needs v_<name>");
    expect_error(
        with(scene, {"fix c all sphgran/contact", "compute z all sphgran/coord c walls int",
                     "thermo_style custom step c_z[1]"}),
        "run 0", "int is not the ID of a fix sphgran/wall");
    expect_error(scene, "compute phi all sphgran/phi", "Illegal compute sphgran/phi");
    expect_error(
        with(scene, {"compute phi all sphgran/phi int", "thermo_style custom step c_phi[1]"}),
        "run 0", "int is not the ID of a fix sphgran/wall");
    expect_error(scene, "compute o all sphgran/psi6", "Illegal compute sphgran/psi6");
    expect_error(scene, "compute o all sphgran/psi6 c range 2",
                 "Unknown compute sphgran/psi6 keyword");
    expect_error(scene, "compute o all sphgran/psi6 c cutoff 0", "cutoff must be > 0");
    expect_error(with(scene, {"compute o all sphgran/psi6 int", "thermo_style custom step c_o[1]"}),
                 "run 0", "int is not the ID of a fix sphgran/contact");
    expect_error({"units si", "dimension 2", "boundary p p p", "atom_style sphgran",
                  "region box block -0.01 0.01 -0.01 0.01 -1e-3 1e-3", "create_box 1 box"},
                 "compute o all sphgran/psi6 c", "does not take periodic images");
}

namespace {

// the deck with every style of the package, its ${top} and ${work} filled in
std::vector<std::string> all_styles_deck()
{
    std::ifstream file(source_dir() + "/unittest/decks/in.all-styles");
    std::vector<std::string> lines;
    for (std::string line; std::getline(file, line);) {
        for (const auto &[name, value] :
             {std::pair<std::string, std::string>{"${top}", source_dir()},
              {"${work}", std::filesystem::temp_directory_path().string()}})
            for (size_t at; (at = line.find(name)) != std::string::npos;)
                line.replace(at, name.size(), value);
        lines.push_back(line);
    }
    return lines;
}

// a line with a word of junk appended, with junk and a number, cut after its
// style name, and with each argument dropped in turn and replaced in turn (a
// number by -1, 0, abc, 1e300, nan and inf; a word by xyz)
std::vector<std::string> mutations(const std::string &line)
{
    std::istringstream stream(line);
    std::vector<std::string> words{std::istream_iterator<std::string>(stream), {}};
    const size_t first = words[0] == "pair_style" ? 2 : words[0] == "pair_coeff" ? 3 : 4;
    auto joined        = [](const std::vector<std::string> &w) {
        std::string text;
        for (const auto &word : w)
            text += (text.empty() ? "" : " ") + word;
        return text;
    };
    std::vector<std::string> out = {joined(words) + " junk", joined(words) + " junk 1",
                                    joined({words.begin(), words.begin() + first})};
    const std::regex number("^[-+0-9.eE]+$");
    for (size_t k = first; k < words.size(); k++) {
        auto dropped = words;
        dropped.erase(dropped.begin() + k);
        out.push_back(joined(dropped));
        const bool numeric = std::regex_match(words[k], number) || words[k].rfind("$(", 0) == 0 ||
                             words[k].rfind("v_", 0) == 0;
        const std::vector<std::string> replacements =
            numeric ? std::vector<std::string>{"-1", "0", "abc", "1e300", "nan", "inf"}
                    : std::vector<std::string>{"xyz"};
        for (const auto &replacement : replacements) {
            if (replacement == words[k]) continue;
            auto replaced = words;
            replaced[k]   = replacement;
            out.push_back(joined(replaced));
        }
    }
    return out;
}

} // namespace

// Every argument of every style, dropped or wrong: each variant of the deck
// stops with a LAMMPS ERROR or runs to its end with finite positions and
// thermo values, never a crash (which would end this test), a hang (the
// ctest timeout) or a NaN
TEST(BadInput, EveryArgumentDroppedOrWrong)
{
    const auto deck = all_styles_deck();
    int variants    = 0;
    std::vector<std::string> ran;
    for (size_t i = 0; i < deck.size(); i++) {
        const std::string &line = deck[i];
        const bool style_line   = std::regex_search(line, std::regex("^(pair_style|pair_coeff|fix|"
                                                                       "compute)\\s")) &&
                                line.find("sphgran") != std::string::npos;
        if (!style_line) continue;
        for (const auto &variant : mutations(line)) {
            variants++;
            auto scene = deck;
            scene[i]   = variant;
            Lammps lammps;
            try {
                lammps.cmds(scene);
            } catch (LAMMPS_NS::LAMMPSException &) {
                continue;
            }
            ran.push_back(variant);
            for (const auto field : {Lammps::X, Lammps::Y, Lammps::VX, Lammps::VY})
                for (const double value : lammps.gather(field))
                    ASSERT_TRUE(std::isfinite(value)) << "non-finite state after: " << variant;
            for (const char *thermo :
                 {"c_phi[1]", "c_z[2]", "c_p[4]", "c_order[1]", "f_contact[1]"})
                EXPECT_TRUE(std::isfinite(lammps.equal(thermo)))
                    << thermo << " not finite after: " << variant;
        }
    }
    // the variants that run are legitimate: the defaults, a zero hold, an
    // amplitude or hold the 20 steps do not reach the end of, and a wall that
    // jumps its whole amplitude in one step (speed 1e300) without reaching a
    // disk (one that would cross a disk stops with fix sphgran/wall's ERROR)
    const std::vector<std::string> legitimate = {
        "pair_style sphgran/elastic",
        "fix int all sphgran/integrate",
        "fix contact all sphgran/contact",
        "fix cyc all sphgran/cyclic amplitude 1e300 speed 1.0 hold 1e-4 cycles 1",
        "fix cyc all sphgran/cyclic amplitude 0.002 speed 1e300 hold 1e-4 cycles 1",
        "fix cyc all sphgran/cyclic amplitude 0.002 speed 1.0 hold 0 cycles 1",
        "fix cyc all sphgran/cyclic amplitude 0.002 speed 1.0 hold 1e300 cycles 1",
        "compute stress all sphgran/stress/atom"};
    EXPECT_EQ(ran, legitimate);
    EXPECT_EQ(variants, 145);
}
