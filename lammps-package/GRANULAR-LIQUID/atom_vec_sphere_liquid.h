/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This file is part of the GRANULAR-LIQUID package, distributed under
   the GNU General Public License version 2.
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(sphere/liquid,AtomVecSphereLiquid);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_SPHERE_LIQUID_H
#define LMP_ATOM_VEC_SPHERE_LIQUID_H

#include "atom_vec_sphere.h"

#include <vector>

namespace LAMMPS_NS {

class AtomVecSphereLiquid : public AtomVecSphere {
 public:
  // largest lattice size accepted by the style (must match GranularLiquid::FibonacciLattice)
  static constexpr int MAX_LATTICE_POINTS = 10001;

  AtomVecSphereLiquid(class LAMMPS *);
  ~AtomVecSphereLiquid() override;
  void process_args(int, char **) override;

  void grow_pointers() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;

  int get_npoints() const { return npoints; }
  double **get_liquid() const { return liquid; }

  // local indices of the particles read by read_data (Atoms section) that still wait for the
  // Liquid section of their file; emptied by fix LIQUID_DATA when that read_data ends
  std::vector<int> &pending_data_atoms() { return data_atoms; }

  // ID of the fix that reads and writes the Liquid section of data files
  static constexpr const char *DATA_FIX_ID = "sphere_liquid";

  // the style of this LAMMPS instance, or an error naming the command that needs it
  static AtomVecSphereLiquid *require(class LAMMPS *, const std::string &who);

  // liquid leaving the system is booked in the liquid ledger: atoms removed from a rank
  // without being packed for migration are deleted; atoms packed for migration while
  // outside a non-periodic boundary are booked as lost (and unbooked if a rank takes them)
  void init() override;
  // the ghosts' positions, velocities and spins of every step, written out for fixed radii
  // (else LAMMPS's generic field loop)
  int pack_comm_vel(int, int *, double *, int, int *) override;
  void unpack_comm_vel(int, int, double *) override;
  // newton on: force and torque of each ghost in one record
  int pack_reverse(int, int, double *) override;
  void unpack_reverse(int, int *, double *) override;
  void copy(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(double *) override;
  // the liquid atom i carries: its lattice points and its shares of the bridges it holds
  double carried_liquid(int i);

 protected:
  int npoints;                // lattice points per particle, N'
  double **liquid;            // liquid volume on each body-frame lattice point
  double **quat;              // body -> world orientation (w, x, y, z)
  int packed_for_exchange;    // the atom pack_exchange() saw last, -1 if none

  bool outside_nonperiodic_box(int i) const;

  // the liquid array is also the custom per-atom array d2_liquid (index in Atom's list of
  // custom double arrays, -1 while not registered): Atom::extract(), dump custom, compute
  // property/atom, set and variables find it; the memory stays this style's own
  int custom_liquid;
  std::vector<int> data_atoms;
  // the Atom instance of this style: replicate deletes a style after lmp->atom was replaced
  class Atom *owner;

  void register_custom_liquid();
  void remove_custom_liquid();
};

}    // namespace LAMMPS_NS

#endif
#endif
