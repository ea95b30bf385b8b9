/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifndef LMP_GRANULAR_FAST_CONTACT_CHOICE_H
#define LMP_GRANULAR_FAST_CONTACT_CHOICE_H

#include "granular_fast_contact.h"

#include <string>

namespace LAMMPS_NS {
namespace Granular_NS {
  class GranularModel;
}

namespace GranularFastContact {
  // true if the model (initialized) uses exactly sub-models the inlined laws cover; law then
  // holds its coefficients. Otherwise why_not names the first sub-model or option that is not
  // covered. Called at init, never per contact.
  bool choose(Granular_NS::GranularModel *model, GranularLiquid::FastContactLaw &law,
              std::string &why_not);
  // "hertz/material, coeff_restitution, mindlin, sds": the model's sub-models for the log
  std::string describe(const Granular_NS::GranularModel *model);
}    // namespace GranularFastContact

}    // namespace LAMMPS_NS

#endif
