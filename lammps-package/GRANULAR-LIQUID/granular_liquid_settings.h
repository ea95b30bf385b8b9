/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// Settings of the liquid-bridge sub-model ("liquid <law> keyword value ..."), shared by
// pair_style granular/liquid and the liquid wall fixes, and their parser.

#ifndef LMP_GRANULAR_LIQUID_SETTINGS_H
#define LMP_GRANULAR_LIQUID_SETTINGS_H

#include "liquid_bridge_laws.h"
#include "liquid_viscous.h"

#include <functional>
#include <string>

namespace LAMMPS_NS {

class LAMMPS;

struct LiquidBridgeSettings {
  // values beyond the kernel enums: the exact Young-Laplace tables
  static constexpr int FORCE_YOUNG_LAPLACE = 100;
  static constexpr int RUPTURE_EXACT = 100;
  static constexpr int TRANSFER_NECK = 100;
  enum { WETTING_DEFAULT, WETTING_FILM, WETTING_LATTICE };

  int set;                    // 1 if given by the input, 2 if mixed, 0 if not defined
  int wet;                    // 0 = "liquid none": no bridges
  int force_law;              // GranularLiquid::ForceLaw or FORCE_YOUNG_LAPLACE
  int mikami_coefficients;    // GranularLiquid::MikamiCoefficients
  int angle_combination;      // GranularLiquid::AngleCombination
  int rupture_law;            // GranularLiquid::RuptureLaw or RUPTURE_EXACT
  int transfer_rule;          // GranularLiquid::TransferRule or TRANSFER_NECK
  int drop_mode;              // GranularLiquid::DropShapeMode
  int wetting;                // WETTING_*: film or lattice for the first type
  int viscous_volume;         // GranularLiquid::ViscousBridgeVolume (finite-bridge factor)
  int viscous_tangential;     // GranularLiquid::ViscousTangentialLaw
  int viscous_overlap;        // 1: normal lubrication also while the bodies overlap
  double surface_tension;     // gamma (force/length)
  double theta_i, theta_j;    // contact angles of the two surfaces (radians)
  double max_volume;          // largest bridge the neighbor cutoff must cover (< 0: auto)
  double viscosity;           // dynamic viscosity of the liquid (0: no viscous force)
  double min_gap;             // smallest gap of the lubrication film (roughness scale)

  GranularLiquid::BridgeLawOptions law_options() const;
  GranularLiquid::ViscousOptions viscous_options() const
  {
    GranularLiquid::ViscousOptions options;
    options.volume_correction = static_cast<GranularLiquid::ViscousBridgeVolume>(viscous_volume);
    options.tangential_law = static_cast<GranularLiquid::ViscousTangentialLaw>(viscous_tangential);
    return options;
  }
  bool uses_tables() const
  {
    return force_law == FORCE_YOUNG_LAPLACE || rupture_law == RUPTURE_EXACT ||
        transfer_rule == TRANSFER_NECK;
  }
  // the same physical law (everything but the contact angles and max_volume)
  bool same_law(const LiquidBridgeSettings &other) const { return law_differences(other).empty(); }
  // the names of the keywords in which the two laws differ, comma separated (empty: none)
  std::string law_differences(const LiquidBridgeSettings &other) const;

  // restart record: the int members, then the double members, each in the order declared
  // above; a change of members or order needs a new RESTART_VERSION
  static constexpr int RESTART_VERSION = 3;
  static constexpr int RESTART_INTS = 12;
  static constexpr int RESTART_DOUBLES = 6;
  void pack_restart(int *ints, double *doubles) const;
  void unpack_restart(const int *ints, const double *doubles);
};

// registers the package's citation (Schmelzle et al. 2018) with LAMMPS's citeme
void cite_granular_liquid(LAMMPS *lmp);

// Parses "liquid <law> keyword value ..." starting at arg[iarg] == "liquid". Every keyword is
// first handed to extra(iarg), which returns the index after it if it took (or refused) the
// keyword, or -1 to leave it to the common parser. who starts every error message: the style's
// prefix, e.g. "Pair style granular/liquid: pair_coeff" or "Fix wall/gran/liquid:".
// nangles = number of contact angles given (1 or 2). Returns narg.
int parse_liquid_settings(LAMMPS *lmp, const std::string &who, int narg, char **arg, int iarg,
                          LiquidBridgeSettings &settings, int &nangles,
                          const std::function<int(int)> &extra = nullptr);

}    // namespace LAMMPS_NS

#endif
