/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#include "granular_fast_contact_choice.h"

#include "comm.h"
#include "gran_sub_mod.h"
#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal.h"
#include "gran_sub_mod_rolling.h"
#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "lammps.h"
#include "utils.h"

using namespace LAMMPS_NS;
using namespace Granular_NS;
using GranularLiquid::FastContactLaw;

/* ----------------------------------------------------------------------
   the coefficients a sub-model derived in its init (mixing, material properties, the
   restitution coefficient's damping) are not public: they are read back by evaluating the
   sub-model at unit arguments, which returns them exactly (products with 1.0)
------------------------------------------------------------------------- */

bool GranularFastContact::choose(GranularModel *model, FastContactLaw &law, std::string &why_not)
{
  const std::string &normal = model->normal_model->name;
  const std::string &damping = model->damping_model->name;
  const std::string &tangential = model->tangential_model->name;
  const std::string &rolling = model->rolling_model->name;
  why_not.clear();
  if (normal != "hertz" && normal != "hertz/material")
    why_not = "normal " + normal;
  else if (damping != "viscoelastic" && damping != "tsuji" && damping != "coeff_restitution")
    why_not = "damping " + damping;
  else if (tangential != "linear_history" && tangential != "mindlin")
    why_not = "tangential " + tangential;
  else if (rolling != "none" && rolling != "sds")
    why_not = "rolling " + rolling;
  else if (model->sub_models[TWISTING]->name != "none")
    why_not = "twisting " + model->sub_models[TWISTING]->name;
  else if (model->sub_models[HEAT]->name != "none")
    why_not = "heat " + model->sub_models[HEAT]->name;
  else if (model->synchronized_verlet)
    why_not = "synchronized_verlet";
  else if (model->contact_type != PAIR && model->contact_type != WALL &&
           model->contact_type != WALLREGION)
    why_not = "contact type";
  if (!why_not.empty()) return false;

  // Hertz: F = k a delta
  model->contact_radius = 1.0;
  model->delta = 1.0;
  law.k_normal = model->normal_model->calculate_forces();

  // F_damp = -damp_prefactor vnnr, the prefactor damp m_eff a (viscoelastic) or
  // damp sqrt(m_eff F_normal / delta) (tsuji, coeff_restitution)
  law.damping = (damping == "viscoelastic") ? FastContactLaw::DAMPING_VISCOELASTIC
                                            : FastContactLaw::DAMPING_TSUJI;
  model->meff = 1.0;
  model->Fnormal = 1.0;
  model->vnnr = -1.0;
  law.damp = model->damping_model->calculate_forces();
  law.limit_damping = model->limit_damping != 0;

  // tangential coefficients as the sub-model's coeffs_to_local() sets them; mindlin with
  // NULL stiffness (-1) takes 8 G* of the normal model's material
  const double *ct = model->tangential_model->coeffs;
  law.tangential = (tangential == "mindlin") ? FastContactLaw::TANGENTIAL_MINDLIN
                                             : FastContactLaw::TANGENTIAL_LINEAR_HISTORY;
  law.k_tangential = ct[0];
  law.xt = ct[1];
  law.mu_tangential = ct[2];
  if (tangential == "mindlin" && ct[0] == -1) {
    const double e = model->normal_model->get_emod(), nu = model->normal_model->get_poiss();
    if (model->contact_type == PAIR) {
      const double compliance = 2 * (2 - nu) * (1 + nu) / e;
      law.k_tangential = 8.0 * (1 / (compliance + compliance));
    } else {
      law.k_tangential = 8.0 * (e / (4.0 * (2 - nu) * (1 + nu)));
    }
  }
  law.tangential_index = model->tangential_model->history_index;

  law.rolling = (rolling == "sds");
  if (law.rolling) {
    const double *cr = model->rolling_model->coeffs;
    law.k_rolling = cr[0];
    law.gamma_rolling = cr[1];
    law.mu_rolling = cr[2];
    law.rolling_index = model->rolling_model->history_index;
  }
  return true;
}

/* ---------------------------------------------------------------------- */

std::string GranularFastContact::describe(const GranularModel *model)
{
  std::string text = model->normal_model->name + ", " + model->damping_model->name + ", " +
      model->tangential_model->name;
  if (model->rolling_model->name != "none") text += ", rolling " + model->rolling_model->name;
  if (model->sub_models[TWISTING]->name != "none")
    text += ", twisting " + model->sub_models[TWISTING]->name;
  return text;
}

/* ---------------------------------------------------------------------- */

bool GranularFastContact::choose_and_report(GranularModel *model, bool allowed,
                                            const std::string &why_disallowed, FastContactLaw &law,
                                            std::string &report)
{
  std::string why_not = why_disallowed;
  const bool fast = allowed && choose(model, law, why_not);
  report = fmt::format("({}): {}", describe(model),
                       fast ? "inlined fast path" : "generic GranularModel (" + why_not + ")");
  return fast;
}

/* ---------------------------------------------------------------------- */

void GranularFastContact::log_if_changed(LAMMPS *lmp, const std::string &text, std::string &last)
{
  if (lmp->comm->me == 0 && text != last) utils::logmesg(lmp, text);
  last = text;
}
