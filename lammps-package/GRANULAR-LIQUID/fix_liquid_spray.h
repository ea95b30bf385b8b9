/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(liquid/spray,FixLiquidSpray);
// clang-format on
#else

#ifndef LMP_FIX_LIQUID_SPRAY_H
#define LMP_FIX_LIQUID_SPRAY_H

#include "fix.h"
#include "granular_liquid_variable.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace GranularLiquid {
class FibonacciLattice;
}

namespace LAMMPS_NS {

// A spray nozzle: every N steps the liquid due since the last time (rate * N dt plus what was
// carried) leaves as drops of one volume along rays of a cone or a flat fan drawn from a
// counter-based random stream; each drop lands on the first particle of the group its ray
// meets, as a drop of the drop model around the hit point, or is caught by the walls.
// Every rank draws the same rays and intersects them with its own atoms; one MPI_Allreduce
// per acting step (minimum ray parameter per ray, ties to the lower atom ID) finds the first
// hit, and the owner of that atom applies the drop. No communication on other steps.
class FixLiquidSpray : public Fix {
 public:
  FixLiquidSpray(class LAMMPS *, int, char **);
  ~FixLiquidSpray() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  enum { CONE, FAN };
  LiquidFixParameter rate, nozzle[3], direction[3];
  double drop_volume;
  std::uint64_t seed;
  int pattern;
  double half_angle;    // radians
  double fan_vector[3];
  double theta_own;    // contact angle without pair_style granular/liquid (radians)
  int drop_mode;       // drop shape without pair_style granular/liquid
  bigint max_drops;
  int periodic_images;    // periodic images followed per periodic direction (keyword images)

  // state (restart files): random numbers drawn, liquid due but not yet sprayed, counters
  std::uint64_t ndrawn;
  double carry;
  bigint ndrops, nhit, nmiss;
  // timing of the acting steps of the current run (rank 0's wall clock)
  double time_acting;
  bigint nacting, ndrops_run;

  class FixLiquidLedger *ledger;
  class PairGranularLiquid *pair;
  class AtomVecSphereLiquid *avec;
  std::unique_ptr<GranularLiquid::FibonacciLattice> lattice;
  std::vector<int> scratch_indices, candidates, candidate_image, best_image, order;
  std::vector<double> image_shifts;    // 3 per periodic image, the own box (0, 0, 0) among them
  std::vector<double> scratch_weights, rays, best_local, best_global, near_bound;
  std::vector<int> best_index;
  MPI_Datatype pair_type;
  MPI_Op min_op;

  void deposit(int i, const double *hit, double volume);
};

}    // namespace LAMMPS_NS

#endif
#endif
