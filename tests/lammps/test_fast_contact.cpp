// The inlined dry contact laws (granular_fast_contact.h) against LAMMPS's GranularModel:
// random contacts (forces, torques, history) for every covered combination of sub-models,
// pairs and walls; and whole runs of a wet bed with the fast path on and off.
#include "atom.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "granular_fast_contact.h"
#include "granular_fast_contact_choice.h"
#include "granular_model.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"
#include "pair_granular.h"

#include "core.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using LAMMPS_NS::FixWallGran;
using LAMMPS_NS::PairGranular;
using LAMMPS_NS::Granular_NS::GranularModel;
using ::testing::ContainsRegex;
namespace GL = GranularLiquid;

namespace {

constexpr double R1 = 0.92e-3, R2 = 0.46e-3;

// the dry models the fast path covers, and some it does not
const std::vector<std::string> COVERED = {
    "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution tangential mindlin NULL 0.9258 0.5 "
    "rolling sds 1.0e3 0.0 0.01",
    "hertz/material 7.0e10 0.3 0.22 damping viscoelastic tangential linear_history 2.0e5 0.5 0.4",
    "hertz 2.0e9 50.0 damping tsuji tangential mindlin 3.0e8 1.0 0.3 rolling sds 5.0e2 1.0e-4 "
    "0.05",
    "hertz/material 1.0e8 0.9 0.3 damping coeff_restitution tangential mindlin 4.0e7 0.8 0.6 "
    "rolling sds 2.0e3 2.0e-5 0.02 limit_damping",
};
const std::vector<std::string> NOT_COVERED = {
    "hooke 1.0e5 0.5 damping mass_velocity tangential linear_history 1.0e5 0.5 0.5",
    "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution tangential mindlin/force NULL 1.0 "
    "0.5",
    "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution tangential mindlin NULL 1.0 0.5 "
    "twisting marshall",
};

class FastContactTest : public LAMMPSTest {
 protected:
  void SetUp() override
  {
    testbinary = "FastContactTest";
    args = {"-log", "none", "-echo", "screen", "-nocite"};
    LAMMPSTest::SetUp();
  }

  // two types whose I I models differ in their coefficients (so 1 2 is mixed), a flat
  // and a region wall with the first model; run 0 initializes all models
  void make_models(const std::string &dry, const std::string &dry2)
  {
    BEGIN_HIDE_OUTPUT();
    command("units si");
    command("atom_style sphere");
    command("atom_modify map array");
    command("boundary f f f");
    command("comm_modify vel yes");
    command("region box block -0.004 0.004 -0.004 0.004 -0.004 0.004");
    command("create_box 2 box");
    command("create_atoms 1 single 0 0 0");
    command("create_atoms 2 single 0.003 0 0");
    command("pair_style granular");
    command("pair_coeff 1 1 " + dry);
    command("pair_coeff 2 2 " + dry2);
    command("fix wall all wall/gran granular " + dry + " zplane -0.0035 NULL");
    command("region ball sphere 0 0 0 0.0035 side in");
    command("fix wallr all wall/gran/region granular " + dry + " region ball");
    command("timestep 1e-6");
    command("run 0 post no");
    END_HIDE_OUTPUT();
  }
};

// the coefficients of the second type: the same law with other numbers (mixing is tested)
std::string other_coefficients(const std::string &dry)
{
  std::string out;
  size_t start = 0;
  while (start < dry.size()) {
    size_t end = dry.find(' ', start);
    if (end == std::string::npos) end = dry.size();
    const std::string word = dry.substr(start, end - start);
    char *rest = nullptr;
    const double value = strtod(word.c_str(), &rest);
    if (!word.empty() && rest && *rest == '\0' && word != "0.0" && value > 0.0 && value < 1.0)
      out += std::to_string(value * 0.8);
    else if (!word.empty() && rest && *rest == '\0' && value >= 1.0)
      out += std::to_string(value * 1.7);
    else
      out += word;
    out += ' ';
    start = end + 1;
  }
  return out;
}

struct Sample {
  double dx[3], r, radi, radj, vi[3], vj[3], wi[3], wj[3], meff;
  std::vector<double> history;
};

// a random contact of overlap up to 3 % of the radius sum, with random velocities and a
// history from nothing to far beyond the Coulomb limit (so both branches are taken)
Sample random_sample(std::mt19937_64 &rng, int size_history, int kind, double radi, double radj)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Sample s;
  const double radsum = (kind == LAMMPS_NS::Granular_NS::PAIR) ? radi + radj : radi;
  double n[3] = {u(rng), u(rng), u(rng)};
  const double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  s.r = radsum * (1.0 - 0.03 * (0.5 + 0.5 * u(rng)));
  for (int d = 0; d < 3; ++d) s.dx[d] = s.r * n[d] / len;
  if (kind == LAMMPS_NS::Granular_NS::WALL) {
    // a flat wall: the distance vector is along the wall normal
    s.dx[0] = s.dx[1] = 0.0;
    s.dx[2] = s.r;
  }
  s.radi = radi;
  s.radj = radj;
  for (int d = 0; d < 3; ++d) {
    s.vi[d] = 0.1 * u(rng);
    s.vj[d] = (kind == LAMMPS_NS::Granular_NS::PAIR) ? 0.1 * u(rng) : 0.0;
    s.wi[d] = 100.0 * u(rng);
    s.wj[d] = (kind == LAMMPS_NS::Granular_NS::PAIR) ? 100.0 * u(rng) : 0.0;
  }
  s.meff = 5.0e-6 * (1.0 + u(rng) * 0.5);
  s.history.assign(size_history, 0.0);
  const double scale = std::pow(10.0, -9.0 + 5.0 * (0.5 + 0.5 * u(rng)));
  if (u(rng) > -0.6)
    for (auto &h : s.history) h = scale * u(rng);
  return s;
}

double relative_difference(double a, double b, double scale)
{
  return fabs(a - b) / std::max(scale, 1e-300);
}

// evaluates n random contacts with both paths; returns the largest relative difference
// of forces, torques and history (each relative to the largest of its kind)
double compare_paths(GranularModel *model, int kind, std::mt19937_64 &rng, int n, double radi,
                     double radj, bool history_update)
{
  GL::FastContactLaw law;
  std::string why_not;
  EXPECT_TRUE(LAMMPS_NS::GranularFastContact::choose(model, law, why_not)) << why_not;
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    Sample s = random_sample(rng, model->size_history, kind, radi, radj);
    std::vector<double> h_generic = s.history, h_fast = s.history;
    double xi[3] = {s.dx[0], s.dx[1], s.dx[2]}, xj[3] = {0.0, 0.0, 0.0};

    // generic: as pair granular and fix wall/gran set the model up
    model->history_update = history_update;
    model->radi = s.radi;
    model->radj = s.radj;
    if (kind == LAMMPS_NS::Granular_NS::PAIR) {
      model->xi = xi;
      model->xj = xj;
    } else {
      for (int d = 0; d < 3; ++d) model->dx[d] = s.dx[d];
      model->r = s.r;
    }
    model->touch = true;
    EXPECT_TRUE(model->check_contact());
    model->meff = s.meff;
    model->vi = s.vi;
    model->vj = s.vj;
    model->omegai = s.wi;
    model->omegaj = s.wj;
    model->history = h_generic.data();
    model->calculate_forces();

    GL::FastContactInput in;
    in.dx = model->dx;
    in.r = (kind == LAMMPS_NS::Granular_NS::WALLREGION) ? s.r : sqrt(model->rsq);
    in.radi = s.radi;
    in.radj = s.radj;
    in.radsum = model->radsum;
    in.reff = model->Reff;
    in.vi = s.vi;
    in.vj = s.vj;
    in.omegai = s.wi;
    in.omegaj = s.wj;
    in.meff = s.meff;
    in.dt = model->dt;
    in.history_update = history_update;
    in.history = h_fast.data();
    GL::FastContactResult out;
    if (kind == LAMMPS_NS::Granular_NS::PAIR)
      GL::fast_contact_forces<true>(law, in, out);
    else
      GL::fast_contact_forces<false>(law, in, out);

    double fscale = 0.0, tscale = 0.0, hscale = 0.0;
    for (int d = 0; d < 3; ++d) {
      fscale = std::max(fscale, fabs(model->forces[d]));
      tscale = std::max({tscale, fabs(model->torquesi[d]), fabs(model->torquesj[d])});
    }
    for (double h : h_generic) hscale = std::max(hscale, fabs(h));
    for (int d = 0; d < 3; ++d) {
      worst = std::max(worst, relative_difference(out.forces[d], model->forces[d], fscale));
      worst = std::max(worst, relative_difference(out.torque_i[d], model->torquesi[d], tscale));
      if (kind == LAMMPS_NS::Granular_NS::PAIR)
        worst = std::max(worst, relative_difference(out.torque_j[d], model->torquesj[d], tscale));
    }
    for (size_t m = 0; m < h_generic.size(); ++m)
      worst = std::max(worst, relative_difference(h_fast[m], h_generic[m], hscale));
  }
  return worst;
}

}    // namespace

TEST_F(FastContactTest, RandomContactsMatchTheGenericModel)
{
  std::mt19937_64 rng(20260704);
  for (const auto &dry : COVERED) {
    SCOPED_TRACE(dry);
    make_models(dry, other_coefficients(dry));
    auto *pair = dynamic_cast<PairGranular *>(lmp->force->pair);
    ASSERT_NE(pair, nullptr);
    const double radii[2] = {R1, R2};
    for (int i = 1; i <= 2; ++i)
      for (int j = i; j <= 2; ++j) {
        GranularModel *model = pair->models_list[pair->types_indices[i][j]];
        for (bool update : {true, false})
          EXPECT_LT(compare_paths(model, LAMMPS_NS::Granular_NS::PAIR, rng, 2000, radii[i - 1],
                                  radii[j - 1], update),
                    1e-13);
      }
    auto *wall = dynamic_cast<FixWallGran *>(lmp->modify->get_fix_by_id("wall"));
    auto *wallr = dynamic_cast<FixWallGran *>(lmp->modify->get_fix_by_id("wallr"));
    for (bool update : {true, false}) {
      EXPECT_LT(
          compare_paths(wall->model, LAMMPS_NS::Granular_NS::WALL, rng, 2000, R1, 0.0, update),
          1e-13);
      // a region wall: curved (radius of the wall surface) and flat (0)
      EXPECT_LT(compare_paths(wallr->model, LAMMPS_NS::Granular_NS::WALLREGION, rng, 1000, R1,
                              0.0035, update),
                1e-13);
      EXPECT_LT(compare_paths(wallr->model, LAMMPS_NS::Granular_NS::WALLREGION, rng, 1000, R2, 0.0,
                              update),
                1e-13);
    }
    BEGIN_HIDE_OUTPUT();
    command("clear");
    END_HIDE_OUTPUT();
  }
}

TEST_F(FastContactTest, OtherModelsKeepTheGenericPath)
{
  for (const auto &dry : NOT_COVERED) {
    SCOPED_TRACE(dry);
    make_models(dry, dry);
    auto *pair = dynamic_cast<PairGranular *>(lmp->force->pair);
    GL::FastContactLaw law;
    std::string why_not;
    EXPECT_FALSE(LAMMPS_NS::GranularFastContact::choose(pair->models_list[0], law, why_not));
    EXPECT_FALSE(why_not.empty());
    BEGIN_HIDE_OUTPUT();
    command("clear");
    END_HIDE_OUTPUT();
  }
}

namespace {

// a wet bed of 45 beads of two sizes falling onto a flat liquid wall and a region wall, integrated
// for nsteps; fast: the pair_style keyword fast_contact; viscous: keywords of the bridges'
// viscous force in the pair style (empty: none); friction: the particles' friction coefficient
std::vector<double> run_bed(LAMMPSTest *test, LAMMPS_NS::LAMMPS *&lmp, bool fast, int nsteps,
                            std::string &log, const std::string &viscous = "",
                            const std::string &friction = "0.5")
{
  auto command = [&](const std::string &line) {
    lmp->input->one(line);
  };
  const std::string dry =
      "hertz/material 5.4e8 0.6 0.25 damping coeff_restitution tangential mindlin NULL 0.9258 " +
      friction + " rolling sds 1.0e3 0.0 0.01";
  ::testing::internal::CaptureStdout();
  command("clear");
  command("units si");
  command("atom_style sphere/liquid 1");
  command("atom_modify map array");
  command("boundary p p f");
  command("newton off");
  command("comm_modify vel yes");
  command("region box block 0 0.0066 0 0.0066 0 0.012");
  command("create_box 2 box");
  command("lattice sc 0.0022 origin 0.5 0.5 0.0");
  command("region top block 0 0.0066 0 0.0066 0.0005 0.012 units box");
  command("create_atoms 1 region top");
  command("set type 1 diameter 0.00184");
  command("set group all type/fraction 2 0.5 4711");
  command("set type 2 diameter 0.00092");
  command("set type * density 2500");
  command("displace_atoms all random 0.0002 0.0002 0.0002 4242 units box");
  command("velocity all set 0 0 -0.3 units box");
  command("group filler type 1");
  command("set_liquid filler mass_fraction 0.05 density 1000");
  command(std::string("pair_style granular/liquid fast_contact ") + (fast ? "yes" : "no"));
  command("pair_coeff 1 1 " + dry +
          " liquid mikami surface_tension 0.0728 contact_angle 0 wetting film" + viscous);
  command("pair_coeff 2 2 " + dry +
          " liquid mikami surface_tension 0.0728 contact_angle 60 wetting film" + viscous);
  command("fix wall all wall/gran/liquid granular " + dry +
          " zplane 0.0 NULL liquid mikami surface_tension 0.0728 contact_angle 30");
  command("region cup cylinder z 0.0033 0.0033 0.0042 -1 1 side in units box");
  command("fix cup all wall/gran/region/liquid granular " + dry +
          " region cup liquid mikami surface_tension 0.0728 contact_angle 30");
  command("fix integrate all nve/sphere");
  command("fix gravity all gravity 9.81 vector 0 0 -1");
  command("timestep 2e-6");
  command("thermo 0");
  command("compute pb all pair granular/liquid");
  command("run " + std::to_string(nsteps));
  log = ::testing::internal::GetCapturedStdout();
  // the beads landed: bridges between them and to both walls
  EXPECT_GT(lmp->force->pair->pvector[0], 10.0);
  EXPECT_GT(lmp->modify->get_fix_by_id("wall")->compute_vector(0), 0.0);
  EXPECT_GT(lmp->modify->get_fix_by_id("cup")->compute_vector(0), 0.0);
  std::vector<double> state;
  auto *atom = lmp->atom;
  for (int id = 1; id <= (int) atom->natoms; ++id) {
    const int i = atom->map(id);
    for (int d = 0; d < 3; ++d) state.push_back(atom->x[i][d]);
    for (int d = 0; d < 3; ++d) state.push_back(atom->omega[i][d]);
  }
  (void) test;
  return state;
}

}    // namespace

// Both paths evaluate the same formulas, but not in the same operations everywhere (the
// inlined law has no division in the damping and tests the friction limit in squares), so
// they differ in the last bits of some forces; over 6000 steps of a packing those
// differences grow. The bounds below (1e-10 of the box in positions, 1e-8 in spins) are far
// below what a change of the law by one part in a million makes, which the test checks too
static constexpr double WHOLE_RUN_POSITIONS = 1e-10, WHOLE_RUN_SPINS = 1e-8;

namespace {

// the worst difference of positions (relative to the box) and spins (relative to the largest
// spin of b) between two final states of run_bed
void compare_states(const std::vector<double> &a, const std::vector<double> &b, double &worst_x,
                    double &worst_w)
{
  double wscale = 0.0;
  worst_x = worst_w = 0.0;
  for (size_t k = 0; k < b.size(); ++k)
    if (k % 6 >= 3) wscale = std::max(wscale, fabs(b[k]));
  EXPECT_GT(wscale, 0.0);
  for (size_t k = 0; k < b.size(); ++k) {
    if (k % 6 < 3)
      worst_x = std::max(worst_x, fabs(a[k] - b[k]) / 0.0066);
    else
      worst_w = std::max(worst_w, fabs(a[k] - b[k]) / wscale);
  }
}

}    // namespace

TEST_F(FastContactTest, WholeRunOfAWetBedMatchesTheGenericPath)
{
  std::string log_fast, log_generic, log_changed;
  const int nsteps = 6000;
  const std::vector<double> fast = run_bed(this, lmp, true, nsteps, log_fast);
  const std::vector<double> generic = run_bed(this, lmp, false, nsteps, log_generic);
  // the law changed by 1e-6 in its friction coefficient
  const std::vector<double> changed =
      run_bed(this, lmp, true, nsteps, log_changed, "", "0.5000005");
  EXPECT_THAT(log_fast, ContainsRegex("types 1 2 .*: inlined fast path"));
  EXPECT_THAT(log_fast, ContainsRegex("wall/gran/liquid dry contact law .*: inlined fast path"));
  EXPECT_THAT(log_fast,
              ContainsRegex("wall/gran/region/liquid dry contact law .*: inlined fast path"));
  EXPECT_THAT(log_generic, ContainsRegex("generic GranularModel \\(fast_contact no"));
  ASSERT_EQ(fast.size(), generic.size());
  ASSERT_EQ(fast.size(), changed.size());
  ASSERT_GT(fast.size(), 0u);
  double worst_x, worst_w, changed_x, changed_w;
  compare_states(fast, generic, worst_x, worst_w);
  EXPECT_LT(worst_x, WHOLE_RUN_POSITIONS);
  EXPECT_LT(worst_w, WHOLE_RUN_SPINS);
  // the bounds would see a law that is off by one part in a million
  compare_states(changed, generic, changed_x, changed_w);
  EXPECT_GT(changed_x, 100.0 * WHOLE_RUN_POSITIONS);
  EXPECT_GT(changed_w, 100.0 * WHOLE_RUN_SPINS);
}

// With viscous bridges the inlined law carries the bridge's lubrication force of contacts
// (after the friction limit, with the dry law's lever arms); the generic path adds the same
// force afterwards: both runs agree to round-off
TEST_F(FastContactTest, WholeRunOfAViscousWetBedMatchesTheGenericPath)
{
  std::string log_fast, log_generic;
  const int nsteps = 6000;
  const std::string viscous = " viscosity 0.1 min_gap 1.0e-6";
  const std::vector<double> fast = run_bed(this, lmp, true, nsteps, log_fast, viscous);
  const std::vector<double> generic = run_bed(this, lmp, false, nsteps, log_generic, viscous);
  const std::vector<double> inviscid = run_bed(this, lmp, true, nsteps, log_fast);
  ASSERT_EQ(fast.size(), generic.size());
  ASSERT_EQ(fast.size(), inviscid.size());
  double worst_x, worst_w, viscous_effect, viscous_effect_w;
  compare_states(fast, generic, worst_x, worst_w);
  compare_states(fast, inviscid, viscous_effect, viscous_effect_w);
  // the viscous force changed the run, and both paths changed it alike
  EXPECT_GT(viscous_effect, 1e-4);
  EXPECT_LT(worst_x, WHOLE_RUN_POSITIONS);
  EXPECT_LT(worst_w, WHOLE_RUN_SPINS);
}
