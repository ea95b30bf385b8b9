/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifndef LMP_WALL_LIQUID_BRIDGES_H
#define LMP_WALL_LIQUID_BRIDGES_H

#include "granular_liquid_events.h"
#include "granular_liquid_settings.h"
#include "liquid_bridge_provider.h"
#include "liquid_evaporation.h"
#include "lmptype.h"

#include "granular_fast_contact.h"
#include <cstdio>
#include <functional>
#include <memory>

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
namespace Granular_NS {
  class GranularModel;
}

class PairGranularLiquid;

// The liquid-bridge sub-model of a granular wall, shared by fix wall/gran/liquid and
// fix wall/gran/region/liquid: settings, laws, the wall reservoir, counters and the
// deterministic processing of formation and rupture events (on the particle's owner; gathered
// from all ranks only for the shared reservoir of wall_liquid keep).
class WallLiquidBridges {
 public:
  // per-contact values appended to the wall history of the dry model: touching or bridged in
  // the last step, bridge volume, direction particle -> wall; with viscosity, the lubrication
  // coefficients while the film is held at min_gap (normal: the finite-bridge factor, > 0 once
  // computed; tangential: c_t), cleared when the bridge forms, when its volume changes and in
  // every setup, so that they follow changed volumes and settings
  enum {
    SLOT_TOUCH,
    SLOT_VOLUME,
    SLOT_NX,
    SLOT_NY,
    SLOT_NZ,
    SLOT_VISC_NORMAL,
    SLOT_VISC_TANGENTIAL,
    NSLOTS
  };
  // per-contact liquid slots in restart files of version 2 (before the viscous slots)
  static constexpr int NSLOTS_V2 = SLOT_VISC_NORMAL;
  enum { WALL_LIQUID_NONE, WALL_LIQUID_KEEP };
  enum { OUT_NBRIDGES, OUT_VBRIDGES, OUT_RESERVOIR, OUT_FORMED, OUT_RUPTURED, NOUTPUT };

  // index of the "liquid" keyword in arg: the wall/gran arguments end before it
  static int liquid_start(LAMMPS *lmp, const char *who, int narg, char **arg);

  WallLiquidBridges();
  ~WallLiquidBridges();
  // rigid-body masses of the owned atoms, as the granular wall fixes use them
  static void update_rigid_masses(LAMMPS *lmp, class Fix *fix_rigid, double *&mass_rigid, int &nmax,
                                  const char *name);
  void parse(LAMMPS *lmp, const std::string &who, int narg, char **arg, int iarg);
  // checks, and the exact sphere-plane tables (young/laplace, rupture exact) per particle type
  void init(LAMMPS *lmp, const std::string &who, bool dry_model_beyond_contact,
            const std::string &normal_model);

  bool wet() const { return settings.wet != 0; }
  // sphere-plane capillary force and rupture distance of a bridge of volume V to particle i
  double force(double gap, double volume, double radius, int type) const;
  double rupture_distance(double volume, double radius, int type) const;

  // forces of one wall contact of owned atom i, whose model (geometry, history, vj) is set
  // and checked: the dry law in contact (its torque added to torque_i), the capillary force
  // while bridged (r: centre-wall distance); false if the contact is neither touching nor
  // bridged, so there is nothing to apply
  bool contact_forces(Granular_NS::GranularModel *model, bool contact, bool history_update,
                      int dry_history, double r, double meff, double *vi, double *omegai,
                      double *torque_i, double radius, int type, double *forces) const;
  // after the dry model's init: the inlined dry law (granular_fast_contact.h) if the model
  // uses exactly the sub-models it covers and the pair style allows it; logged once
  void choose_fast_contact(LAMMPS *lmp, Granular_NS::GranularModel *model, const std::string &who);
  // the viscous force of the bridge (settings.viscosity > 0), added to forces and torque_i;
  // skip_normal: without the normal part (in overlap with viscous_overlap no); liq: the
  // contact's liquid slots, whose cache holds the coefficients while gap <= min_gap
  void add_viscous_force(double gap, double volume, double radius, const double *n,
                         const double *vi, const double *v_wall, const double *omegai,
                         double *forces, double *torque_i, bool skip_normal, double *liq) const;
  // per-atom restart data of a wall fix, as FixWallGran packs it: the n_stored values of one
  // contact copied into its history (dry_history + NSLOTS values); a file of version 2 has no
  // viscous slots (they are cleared), a size that does not fit the file's version is an error
  void unpack_history(LAMMPS *lmp, const std::string &who, const double *stored, int n_stored,
                      double *history, int dry_history) const;
  // drying of the bridge of one wall contact (liq: its liquid slots) of a particle of the
  // given radius and type by its free surface (liquid_evaporation.h, sphere and plane);
  // returns the volume removed. A bridge that dries up is gone; its contact stays
  double evaporate_bridge(double *liq, double radius, int type, double rate, double dt);
  // the row of the per-atom contacts array of fix wall/gran for that contact
  static void store_contact(double *row, const double *xi, const Granular_NS::GranularModel *model,
                            double radius, const double *forces, bool contact);

  // events found by the owner of particle tag; slot identifies the contact on the owner
  void add_formation(double tag, int slot, const double *n_to_wall);
  void add_rupture(double tag, int key, double volume, const double *n_to_wall);
  // applies all ranks' events in the order (ruptures, formations) x atom ID x key;
  // history(i, slot) returns the liquid slots of contact slot of owned atom i
  void process(LAMMPS *lmp, const std::function<double *(int, int)> &history);

  // restart record: version, reservoir, nformed, nruptured (doubles); the counters are the
  // sums over the ranks. write_restart is collective, rank 0 writes. Version 3: the per-atom
  // wall histories hold NSLOTS liquid slots per contact; version 2 (read too): NSLOTS_V2
  static constexpr int RESTART_VERSION = 3;
  static constexpr int RESTART_VERSION_READABLE = 2;
  static constexpr int NRESTART = 4;
  void write_restart(LAMMPS *lmp, FILE *fp) const;
  int restart_size() const { return NRESTART * sizeof(double); }
  void read_restart(LAMMPS *lmp, const char *buf, const std::string &who);
  // collective: number of bridges and their liquid from the local sums
  double output(LAMMPS *lmp, int n, double nbridges_local, double vbridges_local) const;

  LiquidBridgeSettings settings;
  double cos_wall_cap;          // cosine of the wall cap half angle
  double wall_cap_angle;        // radians
  int wall_liquid;              // WALL_LIQUID_*
  double wall_share;            // keep: share of a ruptured bridge the wall keeps
  double reservoir;             // liquid kept by the wall (identical on all ranks)
  double nformed, nruptured;    // counters since the fix was defined (this rank's part)
  PairGranularLiquid *pair;
  bool fast_contact = false;
  GranularLiquid::FastContactLaw fast_law;
  std::string fast_contact_report;

 private:
  // sphere-plane bridge laws per particle type, with the exact tables (shared through the
  // pair style's table cache) where configured
  std::vector<GranularLiquid::BridgeLawProvider> laws;
  // the toroidal free surface of the bridges per particle type, for their drying
  std::vector<std::unique_ptr<GranularLiquid::BridgeSurfaceTable>> surface_tables;
  void configure_laws(LAMMPS *lmp, const std::string &who);
  std::vector<double> events_local, events_all, replies_local, replies_all;
  int restart_version_read = RESTART_VERSION;    // of the restart file read, if any
  EventGather events;
};

}    // namespace LAMMPS_NS

#endif
