/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(rsd,ComputeRSD);
// clang-format on
#else

#ifndef LMP_COMPUTE_RSD_H
#define LMP_COMPUTE_RSD_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeRSD : public Compute {
 public:
  ComputeRSD(class LAMMPS *, int, char **);
  ~ComputeRSD() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  double memory_usage() override;

 private:
  int sample_style;     // RANDOM, CHUNK or REGIONS
  int component_bit;    // group bit of the component (the additive)
  std::string component_name;
  double q_target;
  bigint min_count;    // samples with fewer particles are excluded
  double density;      // liquid density for the per-sample loading, <= 0: no loading
  int attribution;     // LiquidHolder::Attribution of bridge liquid in the loading

  // RANDOM: fixed sample spheres drawn once at construction
  int nrandom;
  double sample_radius;
  std::vector<double> centres;    // x, y, z of each sample
  // CHUNK
  std::string chunk_id;
  class ComputeChunkAtom *cchunk;
  // REGIONS
  std::vector<std::string> region_ids;
  std::vector<class Region *> regions;

  int nsamples, maxsamples;
  bigint *count_local, *count_all;    // particles, component particles per sample
  double *sum_local, *sum_all;        // liquid volume, particle mass per sample
  double *stats;
  double **per_sample;
  int nmax;
  double *attributed;

  void place_random_samples(const char *region_id, int seed, int maxtry, bool overlap);
  void lookup_samples();
  void grow_samples(int);
  void count_samples();
  void assign(int sample, int i, const double *liquid_volume);
};

}    // namespace LAMMPS_NS

#endif
#endif
