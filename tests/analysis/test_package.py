"""The solvo_analysis package on a hand-made run (handmade.py: answers known by construction)
and on bad input (clear errors naming the file and what is missing).

usage: python3 test_package.py WORK_DIR
"""
import math
import os
import shutil
import sys
import tempfile
import unittest

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "python"))
sys.path.insert(0, here)
import handmade  # noqa: E402
import solvo_analysis as sa  # noqa: E402

WORK = sys.argv.pop(1) if len(sys.argv) > 1 else tempfile.mkdtemp()


def folder(name, **kw):
    path = os.path.join(WORK, name)
    shutil.rmtree(path, ignore_errors=True)
    handmade.write(path, **kw)
    return path


class Measures(unittest.TestCase):
    """Known answers of the hand-made run."""

    @classmethod
    def setUpClass(cls):
        cls.path = folder("handmade")

    def test_steps_in_order(self):
        with sa.open_run(self.path) as run:
            self.assertEqual(len(run), 3)
            self.assertEqual([s.time for s in run], handmade.TIMES)
            self.assertEqual([s.step for s in run], [0, 500, 1000])
            self.assertEqual(run.units["position"], "m")
            self.assertEqual(run.solid_names(), ["crystal", "pebble"])  # from the scene text

    def test_opens_by_folder_file_or_index(self):
        # The writer's `file: solids` names the file solids.h5 (and solids.xdmf).
        other = os.path.join(WORK, "named")
        shutil.rmtree(other, ignore_errors=True)
        os.makedirs(other)
        shutil.copy(os.path.join(self.path, "particles.h5"), os.path.join(other, "solids.h5"))
        open(os.path.join(other, "solids.xdmf"), "w").write("<Xdmf/>\n")
        for path in (other, os.path.join(other, "solids.h5"), os.path.join(other, "solids.xdmf")):
            with sa.open_run(path) as run:
                self.assertEqual(run.path, os.path.join(other, "solids.h5"))
                self.assertEqual(len(run), 3)

    def test_phases_by_name_from_the_file(self):
        with sa.open_run(self.path) as run:
            self.assertEqual(run.phases, {"fluid": 0, "boundary": 1, "solid": 2, "bubble": 3})
            last = run.step(-1)
            self.assertEqual(int(last.select("wall").sum()), 2)
            self.assertEqual(int(last.select("solid").sum()), 2)  # 103 and 201
            self.assertEqual(int(last.select("bubble").sum()), 0)
            self.assertEqual(sorted(last["id"][last.select("dissolved")]), [100, 101, 102, 200])
            self.assertEqual(int(last.select("fluid").sum()), 18 + 4)

    def test_other_phase_numbers_are_read_not_assumed(self):
        # The same run with solid written as 7: the package must follow the attribute.
        path = folder("renumbered", phase_values="0 fluid, 1 boundary, 7 solid, 3 bubble")
        with sa.open_run(path) as run:
            self.assertEqual(run.phase_value("solid"), 7)
            self.assertEqual(int(run.step(0).select("solid").sum()), 0)

    def test_follow_by_id(self):
        with sa.open_run(self.path) as run:
            t, x = run.follow([101, 15], "position")
            self.assertEqual(x.shape, (3, 2, 3))
            self.assertTrue(all(abs(v - 0.2) < 1e-6 for v in x[:, 0, 0]))  # 101 stays at x = 0.2; 15 is the lone spray
            self.assertTrue(all(abs(x[k, 1, 0] - (handmade.TOE[k] + 0.55)) < 1e-6 for k in range(3)))
            _, phase = run.follow([101], "phase")
            self.assertEqual(phase[:, 0].tolist(), [2, 0, 0])
            _, missing = run.follow([999], "phase")
            self.assertTrue(math.isnan(missing[0, 0]))

    def test_remaining_solid_by_id(self):
        with sa.open_run(self.path) as run:
            left = sa.remaining_solid(run)
        self.assertEqual(left.names, ["crystal", "pebble"])
        for name in left.names:
            n, f = left.of(name)
            self.assertEqual(n.tolist(), handmade.REMAINING[name])
            self.assertEqual(f.tolist(), handmade.FRACTION[name])  # exact: n / N0

    def test_remaining_solid_by_body(self):
        with sa.open_run(self.path) as run:
            left = sa.remaining_solid(run, by="body")
        self.assertEqual(left.names, ["body_0", "body_1"])
        self.assertEqual(left.particles[:, 0].tolist(), handmade.REMAINING["crystal"])

    def test_log_reads_the_same(self):
        path = folder("with_log", log=True)
        log = sa.read_dissolution_log(path)
        with sa.open_run(path) as run:
            left = sa.remaining_solid(run)
            self.assertEqual(run.solid_names(), ["crystal", "pebble"])  # from the log's header
        self.assertEqual(log.names, left.names)
        self.assertEqual(log.particles.tolist(), left.particles.tolist())
        self.assertTrue(abs(log.fraction - left.fraction).max() < 1e-6)  # the log's %.6f

    def test_surge_front(self):
        with sa.open_run(self.path) as run:
            front = sa.surge_front(run)
        self.assertAlmostEqual(front.spacing, handmade.D, places=6)  # float32 positions
        for k in range(3):
            self.assertAlmostEqual(float(front.toe[k]), handmade.TOE[k], places=6)
            self.assertAlmostEqual(float(front.front[k]), handmade.FRONT[k], places=6)

    def test_excitation_ratio(self):
        with sa.open_run(self.path) as run:
            for k, step in enumerate(run):
                ratio = sa.excitation_ratio(step)
                by_id = dict(zip(step["id"].tolist(), ratio.tolist()))
                solid = set(step["id"][step.select("solid")].tolist())
                for pid, r in by_id.items():
                    if pid not in solid:
                        self.assertTrue(math.isnan(r), f"t={step.time}: particle {pid}")
                if k == 0:
                    for pid, e in handmade.EXCITATION0.items():
                        self.assertAlmostEqual(by_id[pid], e / handmade.E0, places=6)
                if k == 2:
                    self.assertEqual(sorted(solid), [103, 201])
                    self.assertAlmostEqual(by_id[103], 0.5, places=6)


class Deposits(unittest.TestCase):
    """deposits_around: known counts in each box of a 1 x 0.4 m channel around a 0.1 x 0.1 m
    obstacle at x 0.4-0.5, z 0.15-0.25 (wake x 0.5-0.7, front 0.2-0.4, beside z < 0.1 and
    z > 0.3, the band away x < 0.2 and x > 0.7)."""

    def test_counts_and_areas(self):
        pts = ([(0.6, 0, 0.2)] * 6 + [(0.3, 0, 0.2)] * 3 + [(0.6, 0, 0.05), (0.6, 0, 0.35)] +
               [(0.1, 0, 0.2), (0.9, 0, 0.2)] + [(0.45, 0, 0.2)] +  # in the footprint
               [(0.6, 0, 0.12)])  # between the wake and the strip beside it: no box but the channel's
        r = sa.deposits_around(pts, (0.4, 0.5, 0.15, 0.25), (0.0, 1.0, 0.0, 0.4))
        self.assertEqual(r.counts, {"wake": 6, "front": 3, "beside the wake": 2,
                                    "the band away from the obstacle": 2, "channel": 14})
        self.assertAlmostEqual(r.areas["wake"], 0.02)
        self.assertAlmostEqual(r.areas["beside the wake"], 2 * 0.2 * 0.1)
        self.assertAlmostEqual(r.areas["the band away from the obstacle"], 0.5 * 0.1)
        self.assertAlmostEqual(r.areas["channel"], 0.4 - 0.01)
        self.assertAlmostEqual(r.per_area("wake"), 300.0)
        self.assertAlmostEqual(r.wake_ratio("beside the wake"), 300.0 / 50.0)
        self.assertAlmostEqual(r.wake_ratio("the band away from the obstacle"), 300.0 / 40.0)
        # x, z pairs are taken as well as positions.
        self.assertEqual(sa.deposits_around([(p[0], p[2]) for p in pts], r.obstacle,
                                            r.channel).counts, r.counts)

    def test_strata_by_e0(self):
        # E0 varying with each particle's volume mass: a soft bed near 1, a rock near 100, a
        # boulder at 1e5; the fluid's E0 (here 0) is not looked at.
        e0 = np.array([1.0, 1.3, 2.9, 100.0, 140.0, 999.0, 1e5, 0.0])
        solid = np.array([True] * 7 + [False])
        soft, rock, obstacle = sa.strata_by_e0(e0, solid)
        self.assertEqual(soft.tolist(), [True] * 3 + [False] * 5)
        self.assertEqual(rock.tolist(), [False] * 3 + [True] * 3 + [False] * 2)
        self.assertEqual(obstacle.tolist(), [False] * 6 + [True, False])
        self.assertEqual(sa.footprint([(0.1, 5, 0.2), (0.3, -1, 0.15)]), (0.1, 0.3, 0.15, 0.2))


class BadInput(unittest.TestCase):
    """Each error is a SolvoError whose message names the file and what is missing."""

    def test_not_a_folder(self):
        path = os.path.join(WORK, "no_such_run")
        with self.assertRaises(sa.NotARunError) as e:
            sa.open_run(path)
        self.assertIn(path, str(e.exception))

    def test_folder_that_is_not_a_run(self):
        path = os.path.join(WORK, "not_a_run")
        os.makedirs(path, exist_ok=True)
        open(os.path.join(path, "notes.txt"), "w").write("hello\n")
        with self.assertRaises(sa.NotARunError) as e:
            sa.open_run(path)
        self.assertIn(os.path.join(path, "particles.h5"), str(e.exception))
        self.assertIn("notes.txt", str(e.exception))

    def test_particles_h5_that_is_not_hdf5(self):
        path = os.path.join(WORK, "text_h5")
        os.makedirs(path, exist_ok=True)
        open(os.path.join(path, "particles.h5"), "w").write("not hdf5\n")
        with self.assertRaises(sa.NotARunError) as e:
            sa.open_run(path)
        self.assertIn("not an HDF5 file", str(e.exception))

    def test_older_layout_without_phase_values(self):
        path = folder("no_phase_values", phase_values=None)
        with self.assertRaises(sa.LayoutError) as e:
            sa.open_run(path)
        self.assertIn(os.path.join(path, "particles.h5"), str(e.exception))
        self.assertIn("phase_values", str(e.exception))

    def test_missing_column(self):
        path = folder("no_id", drop=("id",))
        with sa.open_run(path) as run, self.assertRaises(sa.LayoutError) as e:
            sa.remaining_solid(run)
        self.assertIn("no column 'id'", str(e.exception))
        self.assertIn("particles.h5", str(e.exception))

    def test_no_activation_energy(self):
        path = folder("no_e0", drop=("activation_energy",))
        with sa.open_run(path) as run, self.assertRaises(sa.LayoutError) as e:
            sa.excitation_ratio(run.step(0))
        self.assertIn("activation_energy", str(e.exception))

    def test_run_without_solid(self):
        path = folder("no_solid", solid=False)
        with sa.open_run(path) as run, self.assertRaises(sa.NoSolidError) as e:
            sa.remaining_solid(run)
        self.assertIn(os.path.join(path, "particles.h5"), str(e.exception))
        self.assertIn("no solid particles", str(e.exception))

    def test_unknown_phase_lists_the_known_ones(self):
        path = folder("handmade_phase")
        with sa.open_run(path) as run, self.assertRaises(sa.UnknownPhaseError) as e:
            run.step(0).select("melted")
        for name in ("fluid", "boundary", "wall", "solid", "bubble", "dissolved"):
            self.assertIn(name, str(e.exception))

    def test_bad_log(self):
        path = os.path.join(WORK, "bad_log")
        os.makedirs(path, exist_ok=True)
        open(os.path.join(path, "dissolution.csv"), "w").write("time_s,a_particles,a_fraction\n0,4\n")
        with self.assertRaises(sa.LayoutError) as e:
            sa.read_dissolution_log(path)
        self.assertIn("dissolution.csv:2", str(e.exception))


if __name__ == "__main__":
    unittest.main(verbosity=2)
