/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Bridge events of pair_style granular/liquid. Liquid is only ever moved by
   the owner of a particle: each owner applies the events of its particles in
   the order (ruptures, then formations) x partner ID, whatever rank found
   them, so that results do not depend on the neighbor order or the number of
   ranks.
------------------------------------------------------------------------- */

#include "granular_liquid_event_engine.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_liquid_bridge_events.h"
#include "fix_liquid_ledger.h"
#include "fix_neigh_history.h"
#include "granular_liquid_surface.h"
#include "math_extra.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_granular_liquid.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

BridgeEventEngine::BridgeEventEngine(LAMMPS *lmp, PairGranularLiquid &pair_in) :
    Pointers(lmp), pair(pair_in), nreleased(0.0)
{
}

/* ----------------------------------------------------------------------
   the events found by the master copies of the pairs go to the owners of the two particles
   (reverse communication through the neighbor ranks); each owner applies the events of its
   particles in the order (ruptures, then formations) x partner ID, whatever rank found them;
   the two owners of a new bridge's particles swap their contributions (exchange_contributions),
   so that every copy of the pair's history gets the bridge. No collective call
------------------------------------------------------------------------- */

void BridgeEventEngine::process_events()
{
  FixLiquidBridgeEvents *events_fix = pair.events_fix;
  FixLiquidLedger *ledger = pair.ledger;
  SurfaceLiquid &surface = pair.surface_liquid;
  events_fix->to_owners();

  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  owned_events.clear();
  for (int i : events_fix->atoms_with_records()) {
    if (i >= nlocal) continue;
    for (int k = events_fix->first(i); k >= 0; k = events_fix->next(k)) {
      const double *rec = events_fix->record(k);
      const auto lo = (tagint) ubuf(rec[1]).i, hi = (tagint) ubuf(rec[2]).i;
      const int kind = (rec[0] == FORMATION) ? 1 : 0;
      owned_events.push_back({{kind, tag[i] == lo ? hi : lo}, k});
    }
  }
  // by owned atom, then kind and partner ID
  std::sort(owned_events.begin(), owned_events.end(),
            [events_fix, tag](const auto &a, const auto &b) {
              const tagint ta = tag[events_fix->atom_of(a.second)],
                           tb = tag[events_fix->atom_of(b.second)];
              if (ta != tb) return ta < tb;
              return a.first < b.first;
            });

  contributions.clear();
  for (const auto &ev : owned_events) {
    const double *rec = events_fix->record(ev.second);
    const int i = events_fix->atom_of(ev.second);
    const auto lo = (tagint) ubuf(rec[1]).i, hi = (tagint) ubuf(rec[2]).i;
    const bool i_is_lo = tag[i] == lo;
    const int type_lo = (int) rec[8], type_hi = (int) rec[9];
    const double sign = i_is_lo ? 1.0 : -1.0;
    const double n_to_partner[3] = {sign * rec[3], sign * rec[4], sign * rec[5]};
    if (rec[0] == FORMATION) {
      const double c = surface.cap_contribution(i, n_to_partner, i_is_lo ? rec[7] : rec[6]);
      contributions.insert(contributions.end(), {ubuf(tag[i]).d, ubuf(i_is_lo ? hi : lo).d, c});
    } else {
      // the rank holding the master copy counts the rupture
      if (set_bridge(lo, hi, 0.0, 0.0, true) > 0) {
        ledger->book(FixLiquidLedger::BRIDGES_RUPTURED, 1.0);
        if (rec[0] > RUPTURE) ledger->book(FixLiquidLedger::BRIDGES_CLIPPED, 1.0);
      }
      if (i_is_lo)
        surface.deposit(i, n_to_partner, rec[6], pair.params[type_lo][type_hi].theta_i);
      else
        surface.deposit(i, n_to_partner, rec[7], pair.params[type_hi][type_lo].theta_i);
    }
  }

  // every copy of a new bridge needs both contributions
  exchange_contributions();
  for (size_t m = 0; m < contributions.size(); m += CONTRIBUTION_SIZE) {
    const auto self = (tagint) ubuf(contributions[m]).i;
    const auto partner = (tagint) ubuf(contributions[m + 1]).i;
    const double c_self = contributions[m + 2];
    const auto found = partner_contributions.find({partner, self});
    if (found == partner_contributions.end())
      error->one(FLERR,
                 "Pair style granular/liquid: the contribution of atom {} to its new bridge "
                 "with atom {} did not arrive",
                 partner, self);
    const double c_partner = found->second;
    const bool self_is_lo = self < partner;
    const double c_lo = self_is_lo ? c_self : c_partner, c_hi = self_is_lo ? c_partner : c_self;
    if (set_bridge(self_is_lo ? self : partner, self_is_lo ? partner : self, c_lo, c_hi, false) > 0)
      ledger->book(FixLiquidLedger::BRIDGES_FORMED, 1.0);
  }
}

/* ----------------------------------------------------------------------
   the copies of a pair are held only by the owners of its two particles (neighbor lists
   hold pairs of owned atoms), and both owners got the formation record. So each owner
   sends its contribution (self, partner, c) straight to the partner's owner and expects
   exactly as many from it as it sends: point-to-point messages between the ranks that share
   a new bridge in this step, none in a step without one, no collective
------------------------------------------------------------------------- */

void BridgeEventEngine::exchange_contributions()
{
  FixLiquidBridgeEvents *events_fix = pair.events_fix;
  const int me = comm->me;
  partner_contributions.clear();
  outgoing.clear();
  for (size_t m = 0; m < contributions.size(); m += CONTRIBUTION_SIZE) {
    const auto self = (tagint) ubuf(contributions[m]).i;
    const auto partner = (tagint) ubuf(contributions[m + 1]).i;
    const int j = atom->map(partner);
    if (j < 0)
      error->one(FLERR,
                 "Pair style granular/liquid: atom {} of a new bridge with atom {} is not on the "
                 "rank of its partner; is the ghost cutoff shorter than the pair cutoff?",
                 partner, self);
    const int rank = events_fix->rank_of(j);
    if (rank == me)
      partner_contributions[{self, partner}] = contributions[m + 2];
    else
      outgoing[rank].insert(outgoing[rank].end(), contributions.begin() + m,
                            contributions.begin() + m + CONTRIBUTION_SIZE);
  }
  if (outgoing.empty()) return;

  incoming.resize(outgoing.size());
  requests.resize(2 * outgoing.size());
  int n = 0;
  for (auto &peer : outgoing) {
    incoming[n].resize(peer.second.size());
    MPI_Irecv(incoming[n].data(), (int) incoming[n].size(), MPI_DOUBLE, peer.first,
              CONTRIBUTION_TAG, world, &requests[2 * n]);
    MPI_Isend(peer.second.data(), (int) peer.second.size(), MPI_DOUBLE, peer.first,
              CONTRIBUTION_TAG, world, &requests[2 * n + 1]);
    ++n;
  }
  statuses.resize(requests.size());
  MPI_Waitall((int) requests.size(), requests.data(), statuses.data());
  n = 0;
  for (const auto &peer : outgoing) {
    // both owners hold the same records, so a partner rank sends as many as it gets
    int count = 0;
    MPI_Get_count(&statuses[2 * n], MPI_DOUBLE, &count);
    if (count != (int) peer.second.size())
      error->one(FLERR,
                 "Pair style granular/liquid: rank {} sent {} contributions to new bridges, "
                 "{} were expected",
                 peer.first, count / CONTRIBUTION_SIZE, peer.second.size() / CONTRIBUTION_SIZE);
    const std::vector<double> &message = incoming[n++];
    for (size_t m = 0; m < message.size(); m += CONTRIBUTION_SIZE)
      partner_contributions[{(tagint) ubuf(message[m]).i, (tagint) ubuf(message[m + 1]).i}] =
          message[m + 2];
  }
}

/* ----------------------------------------------------------------------
   set the bridge liquid in every copy of pair (lo, hi) held by this rank;
   zero_all: the bridge ruptured, clear the whole history and the touch flag
------------------------------------------------------------------------- */

int BridgeEventEngine::set_bridge(tagint lo, tagint hi, double c_lo, double c_hi, bool zero_all)
{
  NeighList *list = pair.list;
  FixNeighHistory *fix_history = pair.fix_history;
  const int size_history = pair.size_history, granular_history = pair.granular_history;
  int nchanged = 0;
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  double **x = atom->x;
  for (const tagint self : {lo, hi}) {
    const int i = atom->map(self);
    if (i < 0 || i >= nlocal) continue;
    const tagint other = (self == lo) ? hi : lo;
    int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (tag[j] != other) continue;
      double *history = &fix_history->firstvalue[i][size_history * jj];
      const double *held = history + granular_history;
      const bool was_bridged =
          held[PairGranularLiquid::SLOT_LO] + held[PairGranularLiquid::SLOT_HI] > 0.0;
      const bool master = pair.is_master_copy(i, j);
      if (zero_all) {
        if (master && was_bridged) ++nchanged;
        for (int k = 0; k < size_history; ++k) history[k] = 0.0;
        fix_history->firstflag[i][jj] = 0;
      } else {
        double *liq = history + granular_history;
        liq[PairGranularLiquid::SLOT_LO] = c_lo;
        liq[PairGranularLiquid::SLOT_HI] = c_hi;
        // a new bridge (or none): new coefficients
        liq[PairGranularLiquid::SLOT_VISC_NORMAL] = 0.0;
        const double vbridge = c_lo + c_hi;
        if (master && !was_bridged && vbridge > 0.0) ++nchanged;
        if (vbridge > 0.0) {
          const bool i_is_lo = self == lo;
          pair.set_bridge_constants(i, j, i_is_lo, liq);
          const double sign = i_is_lo ? -1.0 : 1.0;
          double dx[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
          const double rinv = 1.0 / sqrt(MathExtra::lensq3(dx));
          for (int d = 0; d < 3; ++d) liq[PairGranularLiquid::SLOT_NX + d] = sign * dx[d] * rinv;
        }
      }
    }
  }
  return nchanged;
}

/* ---------------------------------------------------------------------- */

void BridgeEventEngine::swap_bridge_sides(double *values) const
{
  double *liq = values + pair.granular_history;
  const double vbridge = liq[PairGranularLiquid::SLOT_LO] + liq[PairGranularLiquid::SLOT_HI];
  std::swap(liq[PairGranularLiquid::SLOT_LO], liq[PairGranularLiquid::SLOT_HI]);
  liq[PairGranularLiquid::SLOT_SHARE_LO] = vbridge - liq[PairGranularLiquid::SLOT_SHARE_LO];
  for (int d = 0; d < 3; ++d)
    liq[PairGranularLiquid::SLOT_NX + d] = -liq[PairGranularLiquid::SLOT_NX + d];
}

/* ----------------------------------------------------------------------
   queue owned atom i's share of the bridge in history entry values; the drop lands towards
   where the partner was last seen. Queued releases are applied in ID order by
   release_unreachable_bridges(), so that the result does not depend on the entry order
------------------------------------------------------------------------- */

void BridgeEventEngine::release_bridge_side(int i, tagint partner_tag, double *values, bool i_is_lo)
{
  const int size_history = pair.size_history, granular_history = pair.granular_history;
  double *liq = values + granular_history;
  const double vbridge = liq[PairGranularLiquid::SLOT_LO] + liq[PairGranularLiquid::SLOT_HI];
  if (!(vbridge > 0.0)) return;
  Release r;
  r.i = i;
  r.self = atom->tag[i];
  r.partner = partner_tag;
  r.volume = i_is_lo ? liq[PairGranularLiquid::SLOT_SHARE_LO]
                     : vbridge - liq[PairGranularLiquid::SLOT_SHARE_LO];
  for (int d = 0; d < 3; ++d)
    r.n[d] = (i_is_lo ? 1.0 : -1.0) * liq[PairGranularLiquid::SLOT_NX + d];
  releases.push_back(r);
  for (int k = granular_history; k < size_history; ++k) values[k] = 0.0;
}

/* ---------------------------------------------------------------------- */

void BridgeEventEngine::release_unreachable_bridges()
{
  FixNeighHistory *fix_history = pair.fix_history;
  if (!fix_history || !fix_history->get_npartner() || !pair.params) {
    releases.clear();
    return;
  }
  int *npartner = fix_history->get_npartner();
  tagint **partner = fix_history->get_partner();
  double **values = fix_history->get_valuepartner();
  const int dnum = fix_history->get_dnum();
  const int granular_history = pair.granular_history;
  double **x = atom->x;
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    for (int m = 0; m < npartner[i]; ++m) {
      double *entry = values[i] + dnum * m;
      const double *liq = entry + granular_history;
      if (!(liq[PairGranularLiquid::SLOT_LO] + liq[PairGranularLiquid::SLOT_HI] > 0.0)) continue;
      const tagint p = partner[i][m];
      int j = (p > 0) ? atom->map(p) : -1;
      if (j >= 0) {
        // every pair within the neighbor cutoff is in the new list: its bridge goes on
        j = domain->closest_image(i, j);
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        if (dx * dx + dy * dy + dz * dz < neighbor->cutneighsq[type[i]][type[j]]) continue;
      }
      release_bridge_side(i, p, entry, tag[i] < p);
    }
  }
  if (releases.empty()) return;
  std::sort(releases.begin(), releases.end(), [](const Release &a, const Release &b) {
    return std::make_pair(a.self, a.partner) < std::make_pair(b.self, b.partner);
  });
  for (const Release &r : releases) {
    const int itype = atom->type[r.i];
    pair.surface_liquid.deposit(r.i, r.n, r.volume, pair.params[itype][itype].theta_i);
    nreleased += 1.0;
  }
  releases.clear();
}

/* ---------------------------------------------------------------------- */

double BridgeEventEngine::memory_usage() const
{
  return (double) contributions.capacity() * sizeof(double);
}
