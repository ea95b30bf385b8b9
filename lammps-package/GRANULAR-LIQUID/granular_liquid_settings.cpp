/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "granular_liquid_settings.h"

#include "citeme.h"
#include "error.h"
#include "lammps.h"
#include "liquid_drop.h"
#include "liquid_transfer.h"
#include "math_const.h"
#include "utils.h"

#include <cmath>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::DEG2RAD;
namespace GL = GranularLiquid;

static const char cite_granular_liquid_package[] =
    "GRANULAR-LIQUID package: doi:10.1016/j.powtec.2018.07.028\n\n"
    "@Article{Schmelzle18,\n"
    " author =  {S. Schmelzle and E. Asylbekov and B. Radel and H. Nirschl},\n"
    " title =   {Modelling of partially wet particles in {DEM} simulations of a solid mixing "
    "process},\n"
    " journal = {Powder Technology},\n"
    " year =    {2018},\n"
    " doi =     {10.1016/j.powtec.2018.07.028}\n"
    "}\n\n";

namespace {
using Choices = std::vector<std::pair<const char *, int>>;

// value of arg[iarg] among the choices, or an error listing them
int choose(LAMMPS *lmp, const std::string &what, char **arg, int iarg, const Choices &choices)
{
  std::string allowed;
  for (const auto &c : choices) {
    if (arg[iarg] == std::string(c.first)) return c.second;
    allowed += (allowed.empty() ? "" : ", ") + std::string(c.first);
  }
  lmp->error->all(FLERR, iarg, "{}: unknown value {}: expected one of {}", what, arg[iarg],
                  allowed);
  return -1;
}

const Choices FORCE_LAWS = {{"mikami", static_cast<int>(GL::ForceLaw::MIKAMI)},
                            {"willett", static_cast<int>(GL::ForceLaw::WILLETT_CLOSED)},
                            {"willett/numeric", static_cast<int>(GL::ForceLaw::WILLETT_NUMERIC)},
                            {"young/laplace", LiquidBridgeSettings::FORCE_YOUNG_LAPLACE}};
const Choices RUPTURE_LAWS = {{"mikami", static_cast<int>(GL::RuptureLaw::MIKAMI)},
                              {"lian", static_cast<int>(GL::RuptureLaw::LIAN)},
                              {"willett", static_cast<int>(GL::RuptureLaw::WILLETT)},
                              {"exact", LiquidBridgeSettings::RUPTURE_EXACT}};
const Choices TRANSFER_RULES = {{"radius", static_cast<int>(GL::TransferRule::RADIUS_CUBED)},
                                {"half", static_cast<int>(GL::TransferRule::HALF)},
                                {"contribution", static_cast<int>(GL::TransferRule::CONTRIBUTION)},
                                {"neck", LiquidBridgeSettings::TRANSFER_NECK}};
const Choices ANGLE_RULES = {
    {"mean_cosine", static_cast<int>(GL::AngleCombination::MEAN_COSINE)},
    {"mean_angle", static_cast<int>(GL::AngleCombination::MEAN_ANGLE)},
    {"mean_cosine_angle", static_cast<int>(GL::AngleCombination::MEAN_COSINE_ANGLE)}};
const Choices MIKAMI_LOGS = {{"log10", static_cast<int>(GL::MikamiCoefficients::LOG10_READING)},
                             {"ln", static_cast<int>(GL::MikamiCoefficients::LITERAL_LN)}};
const Choices DROP_MODES = {{"approx", static_cast<int>(GL::DropShapeMode::PAPER_APPROX)},
                            {"exact", static_cast<int>(GL::DropShapeMode::EXACT)}};
const Choices WETTINGS = {{"film", LiquidBridgeSettings::WETTING_FILM},
                          {"lattice", LiquidBridgeSettings::WETTING_LATTICE}};
const Choices VISCOUS_VOLUMES = {
    {"finite", static_cast<int>(GL::ViscousBridgeVolume::FINITE)},
    {"unbounded", static_cast<int>(GL::ViscousBridgeVolume::UNBOUNDED)}};
const Choices VISCOUS_TANGENTIAL_LAWS = {
    {"goldman", static_cast<int>(GL::ViscousTangentialLaw::GOLDMAN_REDUCED_RADIUS)},
    {"jeffrey_onishi", static_cast<int>(GL::ViscousTangentialLaw::JEFFREY_ONISHI)}};
const Choices YES_NO = {{"yes", 1}, {"no", 0}};
}    // namespace

/* ---------------------------------------------------------------------- */

void LAMMPS_NS::cite_granular_liquid(LAMMPS *lmp)
{
  if (lmp->citeme) lmp->citeme->add(cite_granular_liquid_package);
}

/* ---------------------------------------------------------------------- */

GL::BridgeLawOptions LiquidBridgeSettings::law_options() const
{
  GL::BridgeLawOptions opt;
  // the exact tables replace the closed-form laws; their fallback outside the tables is Mikami
  opt.force_law = force_law == FORCE_YOUNG_LAPLACE ? GL::ForceLaw::MIKAMI
                                                   : static_cast<GL::ForceLaw>(force_law);
  opt.mikami_coefficients = static_cast<GL::MikamiCoefficients>(mikami_coefficients);
  opt.angle_combination = static_cast<GL::AngleCombination>(angle_combination);
  opt.rupture_law = rupture_law == RUPTURE_EXACT ? GL::RuptureLaw::MIKAMI
                                                 : static_cast<GL::RuptureLaw>(rupture_law);
  return opt;
}

/* ---------------------------------------------------------------------- */

std::string LiquidBridgeSettings::law_differences(const LiquidBridgeSettings &o) const
{
  std::string names;
  auto differ = [&names](bool different, const char *name) {
    if (!different) return;
    if (!names.empty()) names += ", ";
    names += name;
  };
  differ(wet != o.wet, "liquid none");
  differ(force_law != o.force_law, "force law");
  differ(mikami_coefficients != o.mikami_coefficients, "mikami_log");
  differ(angle_combination != o.angle_combination, "angles");
  differ(rupture_law != o.rupture_law, "rupture");
  differ(transfer_rule != o.transfer_rule, "transfer");
  differ(surface_tension != o.surface_tension, "surface_tension");
  differ(viscosity != o.viscosity, "viscosity");
  differ(min_gap != o.min_gap, "min_gap");
  differ(viscous_volume != o.viscous_volume, "viscous_volume");
  differ(viscous_tangential != o.viscous_tangential, "viscous_tangential");
  differ(viscous_overlap != o.viscous_overlap, "viscous_overlap");
  return names;
}

/* ---------------------------------------------------------------------- */

void LiquidBridgeSettings::pack_restart(int *ints, double *doubles) const
{
  const int int_values[RESTART_INTS] = {set,
                                        wet,
                                        force_law,
                                        mikami_coefficients,
                                        angle_combination,
                                        rupture_law,
                                        transfer_rule,
                                        drop_mode,
                                        wetting,
                                        viscous_volume,
                                        viscous_tangential,
                                        viscous_overlap};
  const double double_values[RESTART_DOUBLES] = {surface_tension, theta_i,   theta_j,
                                                 max_volume,      viscosity, min_gap};
  for (int m = 0; m < RESTART_INTS; ++m) ints[m] = int_values[m];
  for (int m = 0; m < RESTART_DOUBLES; ++m) doubles[m] = double_values[m];
}

/* ---------------------------------------------------------------------- */

void LiquidBridgeSettings::unpack_restart(const int *ints, const double *doubles)
{
  set = ints[0];
  wet = ints[1];
  force_law = ints[2];
  mikami_coefficients = ints[3];
  angle_combination = ints[4];
  rupture_law = ints[5];
  transfer_rule = ints[6];
  drop_mode = ints[7];
  wetting = ints[8];
  viscous_volume = ints[9];
  viscous_tangential = ints[10];
  viscous_overlap = ints[11];
  surface_tension = doubles[0];
  theta_i = doubles[1];
  theta_j = doubles[2];
  max_volume = doubles[3];
  viscosity = doubles[4];
  min_gap = doubles[5];
}

/* ---------------------------------------------------------------------- */

int LAMMPS_NS::parse_liquid_settings(LAMMPS *lmp, const std::string &who, int narg, char **arg,
                                     int iarg, LiquidBridgeSettings &bp, int &nangles,
                                     const std::function<int(int)> &extra)
{
  Error *error = lmp->error;
  bp = LiquidBridgeSettings{};
  bp.set = 1;
  bp.wet = 1;
  bp.force_law = static_cast<int>(GL::ForceLaw::MIKAMI);
  bp.mikami_coefficients = static_cast<int>(GL::MikamiCoefficients::LOG10_READING);
  bp.angle_combination = static_cast<int>(GL::AngleCombination::MEAN_COSINE);
  bp.rupture_law = -1;
  // the exact neck split is the default: the only rule that knows unlike contact angles
  bp.transfer_rule = LiquidBridgeSettings::TRANSFER_NECK;
  bp.drop_mode = static_cast<int>(GL::DropShapeMode::PAPER_APPROX);
  bp.wetting = LiquidBridgeSettings::WETTING_DEFAULT;
  bp.viscous_volume = static_cast<int>(GL::ViscousBridgeVolume::FINITE);
  bp.viscous_tangential = static_cast<int>(GL::ViscousTangentialLaw::GOLDMAN_REDUCED_RADIUS);
  bp.viscous_overlap = 1;
  bp.surface_tension = -1.0;
  bp.theta_i = bp.theta_j = -1.0;
  bp.max_volume = -1.0;
  nangles = 0;

  if (iarg + 1 >= narg) error->all(FLERR, "{} liquid: missing the law (or none)", who);
  const std::string law = arg[iarg + 1];
  if (law == "none") {
    bp.wet = 0;
  } else {
    bp.force_law = choose(lmp, who + " liquid force law", arg, iarg + 1, FORCE_LAWS);
  }
  iarg += 2;

  while (iarg < narg) {
    const std::string kw = arg[iarg];
    const std::string what = who + " liquid " + kw;
    // the caller's own keywords first: it may also refuse one that does not apply to it
    const int taken = extra ? extra(iarg) : -1;
    if (taken >= 0) {
      iarg = taken;
      continue;
    }
    if (kw == "contact_angle") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: missing argument", what);
      nangles = (iarg + 2 < narg && utils::is_double(arg[iarg + 2])) ? 2 : 1;
      double angles[2];
      for (int m = 0; m < nangles; ++m) {
        angles[m] = utils::numeric(FLERR, arg[iarg + 1 + m], false, lmp);
        if (!(angles[m] >= 0.0 && angles[m] < 180.0))
          error->all(FLERR, iarg + 1 + m, "{}: contact_angle must be in [0, 180) degrees, got {}",
                     who + " liquid", arg[iarg + 1 + m]);
      }
      bp.theta_i = angles[0] * DEG2RAD;
      bp.theta_j = angles[nangles - 1] * DEG2RAD;
      iarg += 1 + nangles;
      continue;
    }
    if (kw == "viscosity" || kw == "min_gap") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: missing argument", what);
      const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (kw == "viscosity") {
        if (!(value >= 0.0) || !std::isfinite(value))
          error->all(FLERR, iarg + 1, "{}: viscosity must be >= 0, got {}", who + " liquid",
                     arg[iarg + 1]);
        bp.viscosity = value;
      } else {
        if (!(value > 0.0) || !std::isfinite(value))
          error->all(FLERR, iarg + 1, "{}: min_gap must be > 0, got {}", who + " liquid",
                     arg[iarg + 1]);
        bp.min_gap = value;
      }
      iarg += 2;
      continue;
    }
    if (kw == "surface_tension" || kw == "max_volume") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: missing argument", what);
      const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (kw == "surface_tension") {
        if (!(value >= 0.0) || !std::isfinite(value))
          error->all(FLERR, iarg + 1, "{}: surface_tension must be >= 0, got {}", who + " liquid",
                     arg[iarg + 1]);
        bp.surface_tension = value;
      } else {
        if (!(value > 0.0))
          error->all(FLERR, iarg + 1, "{}: max_volume must be > 0, got {}", who + " liquid",
                     arg[iarg + 1]);
        bp.max_volume = value;
      }
      iarg += 2;
      continue;
    }
    int *choice = nullptr;
    const Choices *choices = nullptr;
    if (kw == "rupture") {
      choice = &bp.rupture_law;
      choices = &RUPTURE_LAWS;
    } else if (kw == "transfer") {
      choice = &bp.transfer_rule;
      choices = &TRANSFER_RULES;
    } else if (kw == "angles") {
      choice = &bp.angle_combination;
      choices = &ANGLE_RULES;
    } else if (kw == "mikami_log") {
      choice = &bp.mikami_coefficients;
      choices = &MIKAMI_LOGS;
    } else if (kw == "drop") {
      choice = &bp.drop_mode;
      choices = &DROP_MODES;
    } else if (kw == "wetting") {
      choice = &bp.wetting;
      choices = &WETTINGS;
    } else if (kw == "viscous_volume") {
      choice = &bp.viscous_volume;
      choices = &VISCOUS_VOLUMES;
    } else if (kw == "viscous_tangential") {
      choice = &bp.viscous_tangential;
      choices = &VISCOUS_TANGENTIAL_LAWS;
    } else if (kw == "viscous_overlap") {
      choice = &bp.viscous_overlap;
      choices = &YES_NO;
    }
    if (choice) {
      if (iarg + 2 > narg) error->all(FLERR, "{}: missing argument", what);
      *choice = choose(lmp, what, arg, iarg + 1, *choices);
      iarg += 2;
      continue;
    }
    error->all(FLERR, iarg, "{}: unknown keyword {}", who + " liquid", kw);
  }

  if (bp.viscosity > 0.0 && !(bp.min_gap > 0.0))
    error->all(FLERR,
               "{} liquid {}: viscosity needs min_gap s0 > 0, the smallest gap of the "
               "lubrication film (e.g. the surface roughness)",
               who, law);
  if (bp.wet) {
    if (bp.surface_tension < 0.0)
      error->all(FLERR, "{} liquid {}: keyword surface_tension is required", who, law);
    if (bp.theta_i < 0.0)
      error->all(FLERR, "{} liquid {}: keyword contact_angle is required", who, law);
    // each force law comes with the rupture criterion fitted to the same data
    if (bp.rupture_law < 0) {
      if (bp.force_law == LiquidBridgeSettings::FORCE_YOUNG_LAPLACE)
        bp.rupture_law = LiquidBridgeSettings::RUPTURE_EXACT;
      else if (bp.force_law == static_cast<int>(GL::ForceLaw::MIKAMI))
        bp.rupture_law = static_cast<int>(GL::RuptureLaw::MIKAMI);
      else
        bp.rupture_law = static_cast<int>(GL::RuptureLaw::WILLETT);
    }
  }
  return iarg;
}
