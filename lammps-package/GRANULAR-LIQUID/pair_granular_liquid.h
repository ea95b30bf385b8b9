/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(granular/liquid,PairGranularLiquid);
// clang-format on
#else

#ifndef LMP_PAIR_GRANULAR_LIQUID_H
#define LMP_PAIR_GRANULAR_LIQUID_H

#include "atom.h"
#include "force.h"
#include "granular_fast_contact.h"
#include "granular_liquid_event_engine.h"
#include "granular_liquid_settings.h"
#include "granular_liquid_surface.h"
#include "liquid_bridge_provider.h"
#include "liquid_evaporation.h"
#include "liquid_holder.h"
#include "math_extra.h"
#include "pair_granular.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairGranularLiquid : public PairGranular, public LiquidHolder {
  // the event engine works on the pair style's neighbor list, history and settings
  friend class BridgeEventEngine;

 public:
  PairGranularLiquid(class LAMMPS *);
  ~PairGranularLiquid() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double *, int, int) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // neighbor list and per-pair history rebuilt for atoms that migrated since the last run
  void rebuild_history_after_migration();

  double liquid_held() override;
  void attribute_liquid(double *, Attribution) override;
  double departing_liquid(int) override;
  double evaporate_bridges(int groupbit, double rate, double dt) override;

  // bridges whose partner left the simulation or lies beyond the neighbor cutoff (moved
  // between runs): each owned atom takes back its own share as a drop towards where the
  // partner was, as at a rupture; called after every neighbor list build, before the
  // history fix restores the per-pair values from the per-atom ones
  void release_unreachable_bridges() { event_engine.release_unreachable_bridges(); }
  // one side's release of a bridge held in a per-atom history entry (values) of owned atom
  // i with partner_tag: i takes its share (applied by the next
  // release_unreachable_bridges()); the entry's liquid is cleared
  void release_bridge_side(int i, tagint partner_tag, double *values, bool i_is_lo)
  {
    event_engine.release_bridge_side(i, partner_tag, values, i_is_lo);
  }
  // the liquid values of a history entry after the two atoms' IDs changed order
  void swap_bridge_sides(double *values) const { event_engine.swap_bridge_sides(values); }
  class FixNeighHistory *history_fix() const { return fix_history; }
  // at the end of a run: warn if bridges ruptured at the neighbor cutoff during it
  void report_clipped_bridges();

  // liquid-bridge model of one type pair (theta_i: surface of the first type)
  using BridgeParams = LiquidBridgeSettings;

  // particle-side liquid operations (granular_liquid_surface.h), also used by the liquid
  // wall fixes and fix liquid/spray (owned atoms only):
  // take the liquid of the cap of half angle alpha (cos_alpha) around world direction n
  // (lattice) or the cap's share (1 - cos alpha)/2 of every point (film); return it
  double take_cap(int i, const double *n_world, double cos_alpha)
  {
    return surface_liquid.take_cap(i, n_world, cos_alpha);
  }
  // add volume as a drop around world direction n (lattice, theta > 0) or spread it evenly
  void deposit(int i, const double *n_world, double volume, double theta)
  {
    surface_liquid.deposit(i, n_world, volume, theta);
  }
  // per-type particle properties given in the I I pair_coeff
  bool uses_lattice(int type) const { return surface_liquid.uses_lattice(type); }
  double particle_contact_angle(int type) const { return params[type][type].theta_i; }
  int lattice_points() const { return surface_liquid.lattice_points(); }
  // the liquid settings of type pair (i, j) and the wetting of a type, as used by the run
  // (the default wetting before any pair_coeff)
  const BridgeParams &liquid_settings(int i, int j) const { return params[i][j]; }
  int wetting_of(int type) const { return wetting ? wetting[type] : BridgeParams::WETTING_DEFAULT; }
  // the exact Young-Laplace tables of this run, shared with the liquid wall fixes
  GranularLiquid::BridgeTableCache &bridge_tables() { return table_cache; }
  // solves the rows of a new exact table on all ranks in turn (collective, set-up only)
  GranularLiquid::BridgeTable::RowDistributor table_row_distributor() const;
  // per type, over all ranks at the last init: the smallest and the largest radius of the
  // atoms present (1e300 and 0 if none) and the largest surface liquid of one atom
  double min_atom_radius(int type) const { return minrad_type[type]; }
  double max_atom_radius(int type) const { return maxrad_atoms_type[type]; }
  double max_surface_liquid(int type) const { return max_surface_liquid_type[type]; }
  // pair_style keyword fast_contact (default yes): the inlined dry laws where they apply, in
  // the pair style and in the liquid wall fixes
  bool fast_contact_allowed() const { return fast_contact_enabled; }

 protected:
  // history values of a bridge after those of the dry model: the liquid given by the lower and
  // the higher atom ID; fixed for the bridge's life since its volume is: the capillary
  // force in contact, the rupture distance, 1 if the exact table did not cover it, the
  // volume the lower ID gets back at rupture; and the direction from the lower to the higher
  // ID in the last step (where a partner that leaves was last seen); with viscosity, the
  // lubrication coefficients while the film is held at min_gap (normal > 0 once computed;
  // cleared when a bridge forms and in every setup, so that they follow changed coefficients)
  enum {
    SLOT_LO,
    SLOT_HI,
    SLOT_FORCE_CONTACT,
    SLOT_RUPTURE,
    SLOT_OUTSIDE,
    SLOT_SHARE_LO,
    SLOT_NX,
    SLOT_NY,
    SLOT_NZ,
    SLOT_VISC_NORMAL,
    SLOT_VISC_TANGENTIAL,
    LIQUID_SLOTS
  };

  BridgeParams **params;
  int *wetting;               // per type: film or lattice
  int granular_history;       // history values of the dry contact model (before ours)
  double *max_liquid_type;    // largest liquid on one particle, per type, at init
  char *id_guard;             // internal fix that keeps write_restart from losing bridges

  // bridge event counters are kept by the liquid ledger (restart files); clipped ruptures
  // at the start of the current run (global), for the warning at its end
  class FixLiquidLedger *ledger;
  class FixLiquidBridgeEvents *events_fix;
  char *id_events;
  double nclipped_run_start;

  // the particles' surface liquid (film or lattice): taken by new bridges, given back by
  // ruptured ones
  SurfaceLiquid surface_liquid;
  // applies the bridge events that the force pass of compute() finds; releases unreachable bridges
  BridgeEventEngine event_engine;

  double *attribution;    // per-atom scratch for attribute_liquid()
  int nmax_attribution;

  void allocate_liquid();
  void parse_liquid(int, char **, int, int, int, int, int);
  // the bridge laws of every ordered type pair (index i * (ntypes + 1) + j), configured at
  // init; the exact tables they use come from table_cache, kept across runs while in use
  std::vector<GranularLiquid::BridgeLawProvider> laws;
  GranularLiquid::BridgeTableCache table_cache;
  std::vector<double> minrad_type, maxrad_atoms_type, max_surface_liquid_type;
  const GranularLiquid::BridgeLawProvider &law(int itype, int jtype) const
  {
    return laws[static_cast<size_t>(itype) * (atom->ntypes + 1) + jtype];
  }
  void configure_laws(int i, int j, double ri, double rj, double vmax);

  // the bridge laws of a type pair: exact tables where configured and in range, else the
  // closed-form laws (outside = true when a table was configured but did not cover V)
  double capillary_force(int itype, int jtype, double gap, double volume, double ri, double rj,
                         bool &outside) const
  {
    return law(itype, jtype).force(gap, volume, ri, rj, outside);
  }
  double rupture_distance(int itype, int jtype, double volume, double ri, double rj) const
  {
    return law(itype, jtype).rupture_distance(volume, ri, rj);
  }
  void split(int itype, int jtype, double volume, double ri, double rj, double ci, double cj,
             double &vi, double &vj) const
  {
    law(itype, jtype).split(volume, ri, rj, ci, cj, vi, vj);
  }
  // an event record of the pair i, j for the owners of both particles (force pass)
  void attach_event(double kind, int i, int j, double r, double delx, double dely, double delz,
                    double a_lo, double a_hi);
  // the force fpair on i (-fpair on j, if newton or owned), scaled by factor_lj, and its virial
  void apply_pair_force(int i, int j, double factor_lj, double *fpair, const double *dx)
  {
    double **f = atom->f;
    const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
    MathExtra::scale3(factor_lj, fpair);
    MathExtra::add3(f[i], fpair, f[i]);
    if (newton_pair || j < nlocal) MathExtra::sub3(f[j], fpair, f[j]);
    if (evflag)
      ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fpair[0], fpair[1], fpair[2], dx[0], dx[1],
                   dx[2]);
  }
  // the lubrication coefficients of a bridge (gap: surface gap, 0 in contact; cache: its two
  // history slots)
  void viscous_coefficients(const BridgeParams &, double gap, double volume, double ri, double rj,
                            double *cache, double &c_normal, double &c_tangential) const;
  // the viscous force of a bridge (unit: from j to i; ri, rj: radii; delta: the overlap, 0
  // apart), added to fpair and the torques
  void add_viscous_force(const BridgeParams &, int i, int j, double ri, double rj,
                         const double *unit, double gap, double delta, double volume, double *cache,
                         double *fpair, double *torque_i, double *torque_j, double factor_lj,
                         bool skip_normal) const;

  // the pairs of the neighbor list that can touch or hold a bridge before its next rebuild:
  // those touching, or within the skin of contact, when it was built (no atom moves more
  // than half the skin in between). The force pass visits only these; the rest of the longer
  // wet list (kept for the pairs that separate with a bridge) costs only at the rebuild.
  // Candidates candidate_start[ii] .. candidate_start[ii + 1] - 1; candidate c is the pair
  // (jj, jlist[jj]) at candidate_jj[2 c], candidate_jj[2 c + 1] (j with its special bits), so
  // that the loop needs no second load through the neighbor list
  std::vector<int> candidate_start, candidate_jj;
  // the contacts of this step that were not touching in the last one (ii, jj): where bridges
  // form, whose force is added after the events
  std::vector<int> new_contacts;
  void find_candidates();
  // the settings and tallies of one force pass shared by both paths of compute()
  struct ForcePass {
    bool history_update, tally_bridges, viscous_pairs;
    double nbridges = 0.0, vbridges = 0.0, noutside = 0.0;
  };
  void compute_general_pair(ForcePass &pass, int ii, int c, double delx, double dely, double delz,
                            double rsq, double radsum, bool apart);
  // the toroidal free surface of the bridges per ordered type pair, for their drying
  std::vector<std::unique_ptr<GranularLiquid::BridgeSurfaceTable>> surface_tables;
  // the values of a bridge fixed while its volume is (also used by the event engine)
  void set_bridge_constants(int i, int j, bool i_is_lo, double *liq) const;
  // one copy of each pair decides on events: with newton off a pair of an owned and a ghost
  // atom is held by two ranks, and the one owning the lower ID decides
  bool is_master_copy(int i, int j) const
  {
    return newton_pair_now || j < atom->nlocal || atom->tag[i] < atom->tag[j];
  }
  int newton_pair_now;

  // inlined dry contact laws (granular_fast_contact.h), per granular model: chosen at the
  // first force computation after init, once all mixed models exist
  bool fast_contact_enabled;
  bool fast_contact_pending;
  std::vector<char> model_is_fast;
  std::vector<GranularLiquid::FastContactLaw> fast_laws;
  std::string fast_contact_report;    // last one logged: printed again only if it changes
  // some type pair's bridges have a viscous force (set with the choice of the laws)
  bool any_viscous;
  // some type pair forms bridges: without one no event can be found on any rank (the same
  // settings everywhere), so the event exchange is skipped
  bool any_wet;
  void choose_fast_contact();
};

}    // namespace LAMMPS_NS

#endif
#endif
