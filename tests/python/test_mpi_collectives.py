"""A wet step makes no more MPI collectives than a dry one: the same sheared bed with
pair_style granular/liquid (bridges forming and rupturing in most steps) and with dry
pair_style granular, on 2 and 4 ranks, counted per rank by a PMPI layer built with the tests
(tests/mpi/collective_counter.c). Per-step counts are differences between runs of two
lengths, so set-up and output cancel. Point-to-point messages and bytes per step are
reported (bridge events travel only to the neighbor ranks)."""
import os
import tempfile
import unittest

from granliq_testing import read_thermo, run_lammps
from test_pair_conservation import write_bed

COUNTER = os.environ.get("GRANLIQ_MPICOUNT_LIB", "")
SHORT, LONG = 100, 300


SPRAY_EVERY = 50


def counts(workdir, name, nprocs, wet, nsteps, spray=0):
    prefix = os.path.join(workdir, "count.%s" % name)
    os.environ["GRANLIQ_MPICOUNT_PREFIX"] = prefix
    log = run_lammps("in.collectives", nprocs, workdir, "log.%s" % name,
                     {"data": os.path.join(workdir, "data.collectives"), "wet": wet,
                      "nsteps": nsteps, "spray": spray},
                     preload=COUNTER)
    per_rank = []
    for rank in range(nprocs):
        with open("%s.%d" % (prefix, rank)) as handle:
            per_rank.append({k: float(v) for k, v in (line.split() for line in handle)})
    return per_rank, read_thermo(log)


@unittest.skipUnless(COUNTER and os.path.exists(COUNTER), "PMPI counter library not built")
class MpiCollectives(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        write_bed(os.path.join(cls.tmp.name, "data.collectives"), n=6, spacing=0.002)
        cls.per_step = {}
        cls.thermo = {}
        for nprocs in (2, 4):
            for wet in (0, 1, 2):
                short, _ = counts(cls.tmp.name, "s%d%d" % (nprocs, wet), nprocs, wet, SHORT)
                long_, rows = counts(cls.tmp.name, "l%d%d" % (nprocs, wet), nprocs, wet, LONG)
                cls.per_step[nprocs, wet] = [
                    {k: (b[k] - a[k]) / (LONG - SHORT) for k in a} for a, b in zip(short, long_)]
                cls.thermo[nprocs, wet] = rows
        # a spray nozzle acting every SPRAY_EVERY steps and drying every step, on 2 ranks
        short, _ = counts(cls.tmp.name, "spray_s", 2, 1, SHORT, SPRAY_EVERY)
        long_, _ = counts(cls.tmp.name, "spray_l", 2, 1, LONG, SPRAY_EVERY)
        cls.spray_per_step = [
            {k: (b[k] - a[k]) / (LONG - SHORT) for k in a} for a, b in zip(short, long_)]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def against_dry(self, wet):
        """(ranks, rank, counts per step of the run with this wet value, of the dry run) for
        every rank of the 2- and 4-rank runs; wet 1: bridges, 2: granular/liquid without
        liquid"""
        for nprocs in (2, 4):
            for rank in range(nprocs):
                yield nprocs, rank, self.per_step[nprocs, wet][rank], self.per_step[nprocs, 0][rank]

    def test_wet_step_adds_no_collective(self):
        for nprocs, rank, wet, dry in self.against_dry(1):
            print("%d ranks, rank %d: collectives per step wet %.3f dry %.3f; messages per "
                  "step wet %.2f dry %.2f; bytes per step wet %.0f dry %.0f" %
                  (nprocs, rank, wet["collectives"], dry["collectives"], wet["messages"],
                   dry["messages"], wet["message_bytes"], dry["message_bytes"]))
            self.assertLessEqual(wet["collectives"], dry["collectives"],
                                 "%d ranks, rank %d" % (nprocs, rank))
            self.assertEqual(wet["allgather"] + wet["allgatherv"], 0.0)

    def test_pair_style_without_liquid_sends_what_the_dry_one_sends(self):
        # no type pair forms bridges: no rank can find an event, so the step has no event
        # exchange (its reverse communication would add a message per swap with another
        # rank, 2 or more per step); the two runs may reneighbor at other steps (their
        # trajectories differ in the last bits), hence the tolerance of 0.5 per step
        for nprocs, rank, none, dry in self.against_dry(2):
            print("%d ranks, rank %d: messages per step granular/liquid without liquid %.2f, "
                  "granular %.2f" % (nprocs, rank, none["messages"], dry["messages"]))
            self.assertLess(abs(none["messages"] - dry["messages"]), 0.5,
                            "%d ranks, rank %d" % (nprocs, rank))
            self.assertLessEqual(none["collectives"], dry["collectives"])

    def test_spray_adds_one_allreduce_per_acting_step_and_drying_none(self):
        acting = (LONG - SHORT) // SPRAY_EVERY
        for rank in range(2):
            spray = self.spray_per_step[rank]
            wet = self.per_step[2, 1][rank]
            print("2 ranks, rank %d: collectives per step with spray every %d and drying %.3f, "
                  "without %.3f" % (rank, SPRAY_EVERY, spray["collectives"], wet["collectives"]))
            self.assertAlmostEqual(spray["collectives"] - wet["collectives"],
                                   acting / (LONG - SHORT), places=9)
            self.assertAlmostEqual(spray["allreduce"] - wet["allreduce"],
                                   acting / (LONG - SHORT), places=9)

    def test_bridges_form_and_rupture(self):
        for nprocs in (2, 4):
            last = self.thermo[nprocs, 1][-1]
            self.assertGreater(last["c_pb[3]"], 50, "bridges formed on %d ranks" % nprocs)
            self.assertGreater(last["c_pb[4]"], 10, "bridges ruptured on %d ranks" % nprocs)


if __name__ == "__main__":
    unittest.main()
