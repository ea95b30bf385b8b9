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
class LAMMPS;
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
  // choose() where the style allows the inlined laws (else why_disallowed is the reason),
  // and the choice as the log says it: "(<describe()>): inlined fast path" or
  // "(<describe()>): generic GranularModel (<why not>)"
  bool choose_and_report(Granular_NS::GranularModel *model, bool allowed,
                         const std::string &why_disallowed, GranularLiquid::FastContactLaw &law,
                         std::string &report);
  // logs text on rank 0 unless it is the text logged last time (last, then set to text):
  // a run after another with the same models does not repeat it
  void log_if_changed(LAMMPS *lmp, const std::string &text, std::string &last);
}    // namespace GranularFastContact

}    // namespace LAMMPS_NS

#endif
