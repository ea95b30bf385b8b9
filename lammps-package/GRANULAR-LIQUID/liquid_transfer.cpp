/* ----------------------------------------------------------------------
   GRANULAR-LIQUID package for LAMMPS.
   This software is distributed under the GNU General Public License v2.
------------------------------------------------------------------------- */

#include "liquid_transfer.h"

#include <algorithm>

using namespace GranularLiquid;

/* ----------------------------------------------------------------------
   smaller share g <= 1/2 of a weighted split and whether it belongs to i;
   computed from symmetric expressions so that i <-> j swaps the answer exactly
------------------------------------------------------------------------- */

static void smaller_share(double wi, double wj, double &g, bool &small_is_i)
{
  const double total = wi + wj;
  if (!(total > 0.0)) {
    g = 0.5;
    small_is_i = true;
    return;
  }
  small_is_i = wi <= wj;
  g = std::min(0.5, std::min(wi, wj) / total);
}

static void share_of_rule(TransferRule rule, const TransferInput &in, double &g, bool &small_is_i)
{
  switch (rule) {
    case TransferRule::CONTRIBUTION:
      smaller_share(std::max(0.0, in.contribution_i), std::max(0.0, in.contribution_j), g,
                    small_is_i);
      return;
    case TransferRule::RADIUS_CUBED:
      smaller_share(in.ri * in.ri * in.ri, in.rj * in.rj * in.rj, g, small_is_i);
      return;
    case TransferRule::NECK_SPLIT: {
      const double f = std::max(0.0, std::min(1.0, in.neck_fraction_i));
      small_is_i = f <= 0.5;
      g = small_is_i ? f : 1.0 - f;
      return;
    }
    case TransferRule::HALF:
    default:
      g = 0.5;
      small_is_i = true;
      return;
  }
}

/* ---------------------------------------------------------------------- */

double GranularLiquid::transfer_fraction(TransferRule rule, const TransferInput &in)
{
  double g;
  bool small_is_i;
  share_of_rule(rule, in, g, small_is_i);
  return small_is_i ? g : 1.0 - g;
}

void GranularLiquid::split_volume(double volume, double fraction_i, double &vi, double &vj)
{
  const double f = std::max(0.0, std::min(1.0, fraction_i));
  if (f <= 0.5) {
    vi = f * volume;
    vj = volume - vi;
  } else {
    vj = (1.0 - f) * volume;
    vi = volume - vj;
  }
}

void GranularLiquid::split_bridge(TransferRule rule, const TransferInput &in, double volume,
                                  double &vi, double &vj)
{
  double g;
  bool small_is_i;
  share_of_rule(rule, in, g, small_is_i);
  const double v_small = g * volume;
  const double v_large = volume - v_small;
  vi = small_is_i ? v_small : v_large;
  vj = small_is_i ? v_large : v_small;
}
