"""The Python package against the command line (CTest label `python`, python/CMakeLists.txt).

The truth is the `ahtsim` binary built from the same sources: the same inputs must give the
same numbers to the last bit (the package calls the functions the CLI calls), and a bad input
the same message. Environment: AHTSIM_CLI (the binary), AHTSIM_SOURCE_DIR (the checkout),
PYTHONPATH with the build tree's python/ folder.
"""
import json
import math
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np

import ahtsim

CLI = os.environ["AHTSIM_CLI"]
SOURCE = os.environ["AHTSIM_SOURCE_DIR"]
STUDY = os.path.join(SOURCE, "examples", "studies", "d-combined-4.5mo.toml")

# summary.json keys that depend on the wall clock (or the machine) rather than on the inputs.
WALL_CLOCK_KEYS = {"wall_time_s"}


def drop_wall_clock(value):
    if isinstance(value, dict):
        return {k: drop_wall_clock(v) for k, v in value.items() if k not in WALL_CLOCK_KEYS}
    if isinstance(value, list):
        return [drop_wall_clock(v) for v in value]
    return value


def cli(*args, cwd=None):
    return subprocess.run([CLI, *args], cwd=cwd, capture_output=True, text=True)


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="ahtsim-python-test-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)


class Models(TempDirTest):
    def test_lists_the_shipped_models_as_the_cli(self):
        names = [n for n, _ in ahtsim.list_models()]
        printed = [line.split()[0] for line in cli("model", "list").stdout.splitlines() if line.strip()]
        self.assertEqual(names, printed)
        self.assertIn("infant-4.5mo", names)

    def test_fields_get_set_and_save_round_trip(self):
        m = ahtsim.Model("infant-4.5mo")
        fields = m.fields()
        self.assertIn("bodies.head.mass_kg", fields)
        self.assertEqual(m.get("bodies.head.mass_kg"), fields["bodies.head.mass_kg"])
        m.set("bodies.head.mass_kg", 2.5)
        self.assertEqual(m["bodies.head.mass_kg"], 2.5)
        path = m.save(os.path.join(self.dir, "m.toml"))
        again = ahtsim.Model(path)
        self.assertEqual(again.get("bodies.head.mass_kg"), 2.5)
        # The saved file names the override as the source of the new value.
        self.assertIn("override --set bodies.head.mass_kg=2.5", again.text())

    def test_unknown_field_raises_the_cli_message(self):
        with self.assertRaises(ahtsim.Error) as e:
            ahtsim.Model("infant-4.5mo").set("no_such_parameter", 1.0)
        r = cli("simulate", "--set", "no_such_parameter=1", "--out", os.path.join(self.dir, "x"))
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr.strip().splitlines()[-1], "ahtsim: error: " + str(e.exception))


class Simulate(TempDirTest):
    ARGS = dict(model="infant-4.5mo", shake="linear", frequency=2.5, duration=2.0, set={"damping": 0.3})
    CLI_ARGS = ["--model", "infant-4.5mo", "--shake", "linear", "--frequency", "2.5", "--duration", "2",
                "--set", "damping=0.3"]

    def test_summary_and_timeseries_equal_the_cli_to_the_last_bit(self):
        out = os.path.join(self.dir, "cli")
        r = cli("simulate", *self.CLI_ARGS, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            expected = json.load(f)
        run = ahtsim.simulate(**self.ARGS)
        for key in ("peak_angular_velocity_rad_per_s", "peak_angular_acceleration_rad_per_s2",
                    "peak_linear_acceleration_mps2", "max_contact_force_N", "peak_angular_velocity_time_s"):
            self.assertEqual(run.summary[key], expected[key], key)  # exact: no tolerance
        self.assertEqual(drop_wall_clock(run.summary), drop_wall_clock(expected))
        # Every column of timeseries.csv, value for value (the CSV holds shortest round-trip numbers).
        table = np.genfromtxt(os.path.join(out, "timeseries.csv"), delimiter=",", names=True, deletechars="")
        with open(os.path.join(out, "timeseries.csv")) as f:
            header = f.readline().strip().split(",")
        self.assertTrue(np.array_equal(run.timeseries.time_s, table[table.dtype.names[0]]))
        for k, cell in enumerate(header[1:], start=1):
            name = cell.split(" [")[0]
            self.assertTrue(np.array_equal(run.timeseries[name], table[table.dtype.names[k]]), name)
            unit = cell[len(name) + 2:-1] if " [" in cell else ""
            self.assertEqual(run.timeseries.units[name], unit, name)

    def test_written_outputs_equal_the_cli_files(self):
        out_cli, out_py = os.path.join(self.dir, "cli"), os.path.join(self.dir, "py")
        self.assertEqual(cli("simulate", *self.CLI_ARGS, "--out", out_cli).returncode, 0)
        ahtsim.simulate(**self.ARGS, out=out_py)
        for name in ("timeseries.csv", "timeseries.sto"):
            with open(os.path.join(out_cli, name)) as a, open(os.path.join(out_py, name)) as b:
                self.assertEqual(a.read(), b.read(), name)

    def test_a_model_object_runs_as_the_cli_with_set(self):
        m = ahtsim.Model("infant-4.5mo").set("damping", 0.3)
        run = ahtsim.simulate(m, "linear", frequency=2.5, duration=2.0)
        self.assertEqual(drop_wall_clock(run.summary), drop_wall_clock(ahtsim.simulate(**self.ARGS).summary))

    def test_pandas_frame_has_the_csv_header(self):
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.skipTest("pandas is not installed")
        run = ahtsim.simulate(duration=0.5)
        df = run.timeseries.to_pandas()
        self.assertEqual(len(df), len(run.timeseries))
        self.assertEqual(df.index.name, "time [s]")
        self.assertIn("head_angular_velocity_z [rad/s]", df.columns)

    def test_bad_inputs_raise_the_cli_messages(self):
        cases = [
            (dict(model="no-such-model"), ["--model", "no-such-model"]),
            (dict(set={"no_such_parameter": 1.0}), ["--set", "no_such_parameter=1"]),
            (dict(base_csv=os.path.join(SOURCE, "examples", "base-motion-sway.csv"), duration=100.0),
             ["--base-csv", os.path.join(SOURCE, "examples", "base-motion-sway.csv"), "--duration", "100"]),
            # QLV laws carry internal states the spatial chain engine does not integrate.
            (dict(model=os.path.join(SOURCE, "examples", "models", "infant-4.5mo-qlv.toml"), engine="spatial", duration=0.2),
             ["--model", os.path.join(SOURCE, "examples", "models", "infant-4.5mo-qlv.toml"), "--engine", "spatial",
              "--duration", "0.2"]),
        ]
        for kwargs, args in cases:
            with self.subTest(args=args):
                with self.assertRaises(ahtsim.Error) as e:
                    ahtsim.simulate(**kwargs)
                r = cli("simulate", *args, "--out", os.path.join(self.dir, "never"))
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(r.stderr.strip().splitlines()[-1], "ahtsim: error: " + str(e.exception))
                self.assertFalse(os.path.exists(os.path.join(self.dir, "never")))

    def test_the_spatial_engine_runs_a_planar_model(self):
        run = ahtsim.simulate(engine="spatial", duration=0.3)
        self.assertEqual(run.summary["engine"], "spatial")
        self.assertEqual(run.engine_note, "spatial (requested)")

    def test_the_gil_is_released_during_a_run(self):
        # The main thread sleeps in 1 ms naps while another thread runs a simulation: each nap
        # needs the GIL back to count, so with the GIL held for the whole run it would count at
        # most once or twice; released, it counts throughout (a Simbody run of seconds).
        state = {"in_call": False, "done": False}

        def work():
            state["in_call"] = True
            try:
                ahtsim._ahtsim.simulate(model="infant-4.5mo", shaker="adult-male-50th", shake="arc", frequency_hz=None,
                                        amplitudes_rad=None, phase_rad=None, sets=[], duration_s=1.0, accuracy=1e-6,
                                        integrator="cpodes", output_step_s=1e-3, base_csv="", base_motion="", base_columns=None,
                                        base_cutoff_hz=10.0, base_extend="none", still_base=False, head_body="", base_body="",
                                        engine="simbody", max_steps=1000000, max_wall_time_s=3600.0, strength_factor=1.0,
                                        kinetics_with_neck_load=False)
            finally:  # a failed call ends the main thread's count too
                state["in_call"] = False
                state["done"] = True

        t = threading.Thread(target=work)
        t.start()
        while not state["in_call"] and not state["done"]:
            time.sleep(0.0005)
        naps = 0
        while state["in_call"]:
            time.sleep(0.001)
            naps += 1
        t.join()
        self.assertGreater(naps, 20)

    def test_an_unknown_option_of_the_extension_is_an_error(self):
        # The package passes options by their struct's field names; a name the struct lacks is refused.
        with self.assertRaises(ahtsim.Error) as e:
            ahtsim._ahtsim.ik(setup="none.xml", outt="x")
        self.assertEqual(str(e.exception), "unknown keyword argument outt")

    def test_thresholds_equal_the_cli_json(self):
        for py_args, cli_args in ((dict(), []), (dict(age="newborn"), ["--age", "newborn"]),
                                  (dict(brain_mass=0.7), ["--brain-mass", "0.7"])):
            expected = json.loads(cli("thresholds", "--json", *cli_args).stdout)
            got = ahtsim.thresholds(**py_args)
            self.assertEqual(got, expected)
        with self.assertRaises(ahtsim.Error) as e:
            ahtsim.thresholds(age="adult")
        self.assertEqual(cli("thresholds", "--age", "adult").stderr.strip(), "ahtsim: error: " + str(e.exception))


class Studies(TempDirTest):
    def test_a_small_study_stores_the_cli_rows_to_the_last_bit(self):
        a, b = os.path.join(self.dir, "cli.sqlite"), os.path.join(self.dir, "py.sqlite")
        r = cli("study", "run", STUDY, "--trials", "24", "--threads", "2", "--store", a)
        self.assertEqual(r.returncode, 0, r.stderr)
        store = ahtsim.run_study(STUDY, trials=24, threads=1, store=b)
        self.assertEqual(store.last_run["trials_run"], 24)
        self.assertEqual(store.meta["results_digest"], ahtsim.open_store(a).meta["results_digest"])
        csv_cli = os.path.join(self.dir, "cli.csv")
        self.assertEqual(cli("study", "export", a, "--out", csv_cli).returncode, 0)
        with open(csv_cli) as f:
            self.assertEqual(store.trials_csv(), f.read())
        trials = store.trials()
        self.assertEqual(list(trials["trial"]), list(range(24)))
        # The summary's values are the stored trials' (ok ones), and its text is the CLI's.
        s = store.summary()
        ok = trials["status"] == "ok"
        self.assertTrue(np.array_equal(np.sort(s["all"]["values"]["peak_angular_velocity_rad_per_s"]),
                                       np.sort(trials["peak_angular_velocity_rad_per_s"][ok])))
        self.assertEqual(s["text"], cli("study", "summary", b).stdout)
        # Resuming runs nothing; growing runs only the new trials.
        self.assertEqual(ahtsim.run_study(STUDY, trials=24, threads=1, store=b).last_run["trials_run"], 0)
        self.assertEqual(ahtsim.run_study(STUDY, trials=30, threads=2, store=b).last_run["trials_run"], 6)

    def test_set_stores_the_cli_rows_and_refuses_another(self):
        a, b = os.path.join(self.dir, "cli.sqlite"), os.path.join(self.dir, "py.sqlite")
        r = cli("study", "run", STUDY, "--trials", "6", "--threads", "2", "--store", a,
                "--set", "model=infant-4.5mo-calibrated", "--set", "kinetic_filter.enabled=true")
        self.assertEqual(r.returncode, 0, r.stderr)
        store = ahtsim.run_study(STUDY, trials=6, threads=1, store=b,
                                 set={"model": "infant-4.5mo-calibrated", "kinetic_filter.enabled": True})
        self.assertEqual(store.meta["results_digest"], ahtsim.open_store(a).meta["results_digest"])
        self.assertEqual(store.meta["study_overrides"], "kinetic_filter.enabled=true\nmodel=infant-4.5mo-calibrated")
        with self.assertRaises(ahtsim.Error) as e:
            ahtsim.run_study(STUDY, trials=6, threads=1, store=b, set={"model": "infant-4.5mo"})
        self.assertIn("this run has --set model=infant-4.5mo", str(e.exception))
        with self.assertRaises(ahtsim.Error) as e:
            ahtsim.run_study(STUDY, trials=6, threads=1, store=b, set=[("solver.accuracy", 5)])
        r = cli("study", "run", STUDY, "--store", b, "--set", "solver.accuracy=5")
        self.assertEqual(r.stderr.strip(), "ahtsim: error: " + str(e.exception))

    def test_a_missing_store_raises_naming_it(self):
        with self.assertRaises(ahtsim.Error) as e:
            ahtsim.open_store(os.path.join(self.dir, "none.sqlite"))
        self.assertIn("none.sqlite", str(e.exception))


class Tools(TempDirTest):
    def test_imu_analysis_equals_the_cli_json(self):
        setup = os.path.join(SOURCE, "examples", "imu", "lamb1-shake.toml")
        a, b = os.path.join(self.dir, "cli"), os.path.join(self.dir, "py")
        r = cli("imu", "analyze", setup, "--out", a)
        self.assertEqual(r.returncode, 0, r.stderr)
        got = ahtsim.imu_analyze(setup, out=b)
        with open(os.path.join(a, "imu-analysis.json")) as f:
            self.assertEqual(got["result"], json.load(f))
        self.assertEqual(r.stdout.split("wrote")[0], got["text"])

    def test_inverse_kinematics_writes_the_cli_motion(self):
        setup = os.path.join(SOURCE, "..", "shared", "data", "opensim-models", "arm26_Setup_InverseKinematics.xml")
        if not os.path.exists(setup):
            self.skipTest("../shared/data is not there")
        a, b = os.path.join(self.dir, "cli.mot"), os.path.join(self.dir, "py.mot")
        r = cli("ik", setup, "--out", a)
        self.assertEqual(r.returncode, 0, r.stderr)
        got = ahtsim.ik(setup, out=b)
        self.assertIn(b, got["written"])
        with open(a) as fa, open(b) as fb:
            self.assertEqual(fa.read(), fb.read())


class Anatomy(TempDirTest):
    GEOMETRY = os.path.join(SOURCE, "..", "shared", "data", "opensim-models", "Geometry")

    def test_register_reports_the_cli_json(self):
        a, b = os.path.join(self.GEOMETRY, "cerv3.vtp"), os.path.join(self.GEOMETRY, "cerv3sm.vtp")
        if not os.path.exists(a):
            self.skipTest("../shared/data is not there")
        out = os.path.join(self.dir, "reg.json")
        r = cli("anatomy", "register", a, b, "--method", "plane", "--out-json", out)
        self.assertIn(r.returncode, (0, 1), r.stderr)
        with open(out) as f:
            self.assertEqual(ahtsim.anatomy_register(a, b, method="plane"), json.load(f))

    def test_build_writes_the_cli_model_file(self):
        spec = os.path.join(SOURCE, "examples", "anatomy", "adult-C3-C7.toml")
        a, b = os.path.join(self.dir, "cli.toml"), os.path.join(self.dir, "py.toml")
        r = cli("anatomy", "build", spec, "--out", a)
        self.assertEqual(r.returncode, 0, r.stderr)
        model = ahtsim.anatomy_build(spec, b)
        with open(a) as fa, open(b) as fb:
            self.assertEqual(fa.read(), fb.read())
        self.assertEqual(model.fields(), ahtsim.Model(a).fields())

    def test_frames_are_the_cli_json(self):
        spec = os.path.join(SOURCE, "examples", "anatomy", "adult-C3-C7.toml")
        out = os.path.join(self.dir, "frames.json")
        r = cli("anatomy", "frames", spec, "--json", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        got = ahtsim.anatomy_frames(spec)
        with open(out) as f:
            self.assertEqual(got, json.load(f))
        # Each bone's frame is a rotation: orthonormal axes, right-handed.
        for bone in got["bones"]:
            axes = np.array(bone["frame_in_common"]["axes_as_columns"])
            self.assertTrue(np.allclose(axes.T @ axes, np.eye(3), atol=1e-12), bone["name"])
            self.assertAlmostEqual(np.linalg.det(axes), 1.0, places=12)

    def test_inertia_of_a_box_is_the_closed_form_and_the_cli_json(self):
        got = ahtsim.anatomy_inertia(box=(0.1, 0.2, 0.3), mass=2.0)
        inertia = np.array(got["box"]["inertia_about_com_kgm2"])
        # A solid box of mass m and sides a, b, c: Ixx = m (b² + c²) / 12, and so on.
        self.assertTrue(np.allclose(np.diag(inertia), [2.0 * (0.04 + 0.09) / 12, 2.0 * (0.01 + 0.09) / 12,
                                                       2.0 * (0.01 + 0.04) / 12], rtol=1e-12, atol=0))
        self.assertEqual(got["box"]["mass_kg"], 2.0)
        out = os.path.join(self.dir, "box.json")
        r = cli("anatomy", "inertia", "--box", "0.1", "0.2", "0.3", "--mass", "2", "--json", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            self.assertEqual(got, json.load(f))
        with self.assertRaises(ahtsim.Error) as e:
            ahtsim.anatomy_inertia(box=(0.1, 0.2, 0.3))
        self.assertEqual(cli("anatomy", "inertia", "--box", "0.1", "0.2", "0.3").stderr.strip(),
                         "ahtsim: error: " + str(e.exception))

    def test_inertia_of_meshes_is_the_cli_json(self):
        mesh = os.path.join(self.GEOMETRY, "cerv3.vtp")
        if not os.path.exists(mesh):
            self.skipTest("../shared/data is not there")
        out = os.path.join(self.dir, "mesh.json")
        r = cli("anatomy", "inertia", mesh, "--density", "1400", "--allow-open", "--json", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out) as f:
            self.assertEqual(ahtsim.anatomy_inertia([mesh], density=1400, allow_open=True), json.load(f))

    def test_average_of_one_mesh_twice_is_that_mesh_and_the_cli_output(self):
        mesh = os.path.join(self.GEOMETRY, "cerv3.vtp")
        if not os.path.exists(mesh):
            self.skipTest("../shared/data is not there")
        a, b = os.path.join(self.dir, "cli.vtp"), os.path.join(self.dir, "py.vtp")
        aj = os.path.join(self.dir, "cli.json")
        r = cli("anatomy", "average", mesh, mesh, "--out", a, "--json", aj)
        self.assertEqual(r.returncode, 0, r.stderr)
        got = ahtsim.anatomy_average([mesh, mesh], b)
        self.assertTrue(got["all_aligned"])
        with open(aj) as f:
            self.assertEqual(got, json.load(f))
        with open(a, "rb") as fa, open(b, "rb") as fb:
            self.assertEqual(fa.read(), fb.read())
        # The same mesh twice: nothing to align and no spread.
        self.assertLess(got["spread_max_m"], 1e-12)


if __name__ == "__main__":
    unittest.main()
