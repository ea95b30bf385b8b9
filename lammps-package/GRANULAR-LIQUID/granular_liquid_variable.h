/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

// A fix argument that is a number or v_name (an equal-style variable evaluated when the fix
// acts), as used by fix liquid/spray and fix liquid/evaporate.

#ifndef LMP_GRANULAR_LIQUID_VARIABLE_H
#define LMP_GRANULAR_LIQUID_VARIABLE_H

#include "error.h"
#include "input.h"
#include "lammps.h"
#include "utils.h"
#include "variable.h"

#include <string>

namespace LAMMPS_NS {

class LiquidFixParameter {
 public:
  // parse a number, or remember the name of v_name (checked by init())
  void parse(LAMMPS *lmp, const char *arg)
  {
    if (utils::strmatch(arg, "^v_")) {
      name = arg + 2;
      value = 0.0;
    } else {
      name.clear();
      value = utils::numeric(FLERR, arg, false, lmp);
    }
  }
  bool is_variable() const { return !name.empty(); }
  // who: "Fix liquid/spray: rate"
  void init(LAMMPS *lmp, const std::string &who)
  {
    if (!is_variable()) return;
    ivar = lmp->input->variable->find(name.c_str());
    if (ivar < 0) lmp->error->all(FLERR, "{}: variable {} does not exist", who, name);
    if (!lmp->input->variable->equalstyle(ivar))
      lmp->error->all(FLERR, "{}: variable {} must be equal-style", who, name);
  }
  // the current value (an equal-style variable is evaluated on every rank, no communication
  // unless the variable's own formula needs it)
  double evaluate(LAMMPS *lmp)
  {
    if (!is_variable()) return value;
    return lmp->input->variable->compute_equal(ivar);
  }
  double value = 0.0;
  std::string name;
  int ivar = -1;
};

}    // namespace LAMMPS_NS

#endif
