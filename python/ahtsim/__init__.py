"""ahtsim: head–neck kinematics of shaken infants, animal models and phantoms, from Python.

A thin shell over ahtsim's C++ library, like the command line: every function here calls the
library functions the matching ``ahtsim`` command calls, so the same inputs give the same
numbers to the last bit (README "Python"). Units are SI and in every name, as
docs/vocabulary.md says (``peak_angular_velocity_rad_per_s``, ``time_s``, ...).

Runs release the GIL; bad input raises :class:`ahtsim.Error` with the message the command line
prints after ``ahtsim: error:``.

>>> import ahtsim
>>> run = ahtsim.simulate(model="infant-4.5mo", shake="arc")
>>> run.summary["peak_angular_velocity_rad_per_s"]           # doctest: +SKIP
>>> run.timeseries["head_angular_velocity_z"], run.timeseries.units["head_angular_velocity_z"]  # doctest: +SKIP
"""
from __future__ import annotations

import csv
import io as _io
import json
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ahtsim
from ._ahtsim import Error

__version__: str = _ahtsim.__version__
__all__ = [
    "Error", "Model", "TimeSeries", "SimulationResult", "StudyStore", "list_models", "simulate", "thresholds",
    "classify", "run_study", "open_store", "identify", "sensitivity", "imu_analyze", "ik", "id",
    "anatomy_build", "anatomy_register", "anatomy_frames", "anatomy_inertia", "anatomy_average",
]


# ---------------------------------------------------------------- models (`ahtsim model ...`)

def list_models() -> List[Tuple[str, str]]:
    """The shipped reference models as (name, description) pairs (``ahtsim model list``)."""
    return [tuple(x) for x in _ahtsim.list_models()]


class Model:
    """A model: a shipped reference model or a model file (.toml or OpenSim .osim).

    Fields are read and set by the schema's paths (``bodies.head.mass_kg``,
    ``laws.C2C0_passive.k_flexion_Nm``, ...) or by parameter name (``damping``, ``head_mass``),
    exactly as ``ahtsim simulate --set`` takes them. A value set here is recorded as an override
    (what it replaced and that value's source), and :func:`simulate` applies the same
    ``--set``\\ s to the model it loads, so provenance reads as for the command line.
    """

    def __init__(self, name_or_file: str):
        self._origin = os.fspath(name_or_file)
        self._cpp = _ahtsim.Model.load(self._origin)
        self._sets: List[Tuple[str, float]] = []

    @property
    def origin(self) -> str:
        """The shipped name or the file the model was loaded from."""
        return self._origin

    @property
    def name(self) -> str:
        return self._cpp.name

    @property
    def description(self) -> str:
        return self._cpp.description

    @property
    def head_body(self) -> str:
        return self._cpp.head_body

    @property
    def base_body(self) -> str:
        return self._cpp.base_body

    @property
    def overrides(self) -> List[Tuple[str, float]]:
        """The (name or path, value) pairs set since loading, in order (``--set`` equivalents)."""
        return list(self._sets)

    def fields(self) -> Dict[str, float]:
        """Every scalar field by path, in file order (``ahtsim model show --fields``); SI units."""
        return {path: value for path, value, _ in self._cpp.fields()}

    def field_parameters(self) -> Dict[str, str]:
        """The field paths bound to a named parameter, with that parameter's name."""
        return {path: p for path, _, p in self._cpp.fields() if p is not None}

    def parameters(self) -> List[Dict[str, Any]]:
        """The model's named parameters: name, value, standard deviation (or None), unit, source."""
        return [dict(name=n, value=v, sd=sd, unit=u, source=s) for n, v, sd, u, s in self._cpp.parameters()]

    def get(self, name_or_path: str) -> float:
        """A parameter's value or a field's value (SI, the unit in the path's name)."""
        return self._cpp.get(name_or_path)

    def set(self, name_or_path: str, value: float) -> "Model":
        """Sets a parameter (and every field bound to it) or one field; returns the model."""
        self._cpp.set(name_or_path, float(value))
        self._sets.append((name_or_path, float(value)))
        return self

    __getitem__ = get

    def __setitem__(self, name_or_path: str, value: float) -> None:
        self.set(name_or_path, value)

    def text(self) -> str:
        """The model as ahtsim model-file text (TOML), overrides' sources included."""
        return self._cpp.text()

    def save(self, path: Union[str, os.PathLike], format: Optional[str] = None) -> str:
        """Writes the model (``ahtsim model export``): format "toml" or "osim" (default: by the
        file's extension, else toml). Written atomically; returns the path."""
        path = os.fspath(path)
        if format is None:
            format = "osim" if path.endswith(".osim") else "toml"
        self._cpp.save(path, format)
        return path

    def copy(self) -> "Model":
        m = Model.__new__(Model)
        m._origin, m._cpp, m._sets = self._origin, self._cpp.copy(), list(self._sets)
        return m

    def __repr__(self) -> str:
        return f"ahtsim.Model({self._origin!r}{', %d overrides' % len(self._sets) if self._sets else ''})"


# ---------------------------------------------------------------- simulate (`ahtsim simulate`)

class TimeSeries:
    """Outputs on the output grid from t = 0: ``time_s`` and one NumPy array per column.

    ``ts[name]`` is a column (the recorder's name, as in timeseries.csv's header without the
    unit), ``ts.units[name]`` its unit ("rad/s", "rad/s^2", "N", ...; "" when dimensionless).
    """

    def __init__(self, time_s: np.ndarray, columns: Sequence[Tuple[str, str, np.ndarray]]):
        self.time_s: np.ndarray = time_s
        self.columns: Dict[str, np.ndarray] = {n: v for n, _, v in columns}
        self.units: Dict[str, str] = {n: u for n, u, _ in columns}

    def __getitem__(self, name: str) -> np.ndarray:
        if name in ("time", "time_s"):
            return self.time_s
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"{name}: no such column; columns: {', '.join(self.columns)}") from None

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    def names(self) -> List[str]:
        return list(self.columns)

    def __len__(self) -> int:
        return len(self.time_s)

    def to_pandas(self):
        """A pandas DataFrame indexed by ``time [s]``, columns named as timeseries.csv's header
        ("name [unit]"); needs pandas (Debian python3-pandas)."""
        import pandas as pd
        data = {(f"{n} [{u}]" if u else n): v for (n, v), u in zip(self.columns.items(), self.units.values())}
        return pd.DataFrame(data, index=pd.Index(self.time_s, name="time [s]"))


class SimulationResult:
    """One run: ``summary`` (summary.json's keys and values), ``timeseries`` (:class:`TimeSeries`)."""

    def __init__(self, cpp_run):
        self._cpp = cpp_run
        self.summary_json: str = cpp_run.summary_json()
        self.summary: Dict[str, Any] = json.loads(self.summary_json)
        self.timeseries = TimeSeries(*cpp_run.series())
        self.engine_note: str = cpp_run.engine_note

    def write(self, out: Union[str, os.PathLike]) -> List[str]:
        """Writes OUT/timeseries.csv, OUT/timeseries.sto and OUT/summary.json as ``ahtsim simulate
        --out OUT`` does (atomically); returns the paths."""
        return list(self._cpp.write(os.fspath(out)))

    def write_animation(self, out: Union[str, os.PathLike]) -> str:
        """Writes OUT/animation.html as ``ahtsim simulate --html --out OUT`` does: the skeleton,
        the shaker's arm and the contact force animated beside ω and α, with a three.js 3-D view
        where the model moves out of the sagittal plane (offline, one file); returns its path."""
        return self._cpp.write_animation(os.fspath(out))

    def __repr__(self) -> str:
        s = self.summary
        return (f"<ahtsim.SimulationResult {s.get('model', {}).get('name', '') if isinstance(s.get('model'), dict) else ''} "
                f"peak ω {s['peak_angular_velocity_rad_per_s']:.4g} rad/s, "
                f"peak α {s['peak_angular_acceleration_rad_per_s2']:.4g} rad/s²>")


def _finite(name: str, value):
    if value is None:
        return None
    v = float(value)
    if not np.isfinite(v):
        raise Error(f"{name} {value}: not a finite number")
    return v


def simulate(model: Union[str, os.PathLike, Model] = "infant-4.5mo", shake: str = "arc", *,
             shaker: str = "adult-male-50th", frequency: Optional[float] = None,
             amplitudes: Optional[Sequence[float]] = None, phase: Optional[float] = None,
             set: Union[Mapping[str, float], Iterable[Tuple[str, float]], None] = None,
             duration: Optional[float] = None, accuracy: float = 1e-6, integrator: str = "cpodes",
             output_step: float = 1e-3, base_csv: Optional[str] = None, base_motion: Optional[str] = None,
             base_columns: Optional[Sequence[str]] = None, base_cutoff: float = 10.0, base_extend: str = "none",
             still: bool = False, head: str = "", base: str = "", engine: str = "auto",
             max_steps: int = 1_000_000, max_wall_time: float = 3600.0, strength: float = 1.0,
             neck_load_kinetics: bool = False, out: Optional[Union[str, os.PathLike]] = None,
             html: bool = False) -> SimulationResult:
    """One forward simulation, as ``ahtsim simulate`` (same options, same defaults, same outputs).

    model: reference model name, model file, or a :class:`Model` (its overrides become ``--set``\\ s).
    shake: "arc" or "linear" (the shaker's reference shakes). frequency (Hz), amplitudes
    (shoulder, elbow, wrist; rad), phase (rad) override it. set: {name or path: value}, in order.
    duration: shaking time after settling (s; default 5). accuracy: relative tolerance.
    integrator: "cpodes" or "rkm". output_step (s). base_csv / base_motion: a measured base
    motion (files), base_columns (x, y, pitch columns of a .mot/.sto), base_cutoff (Hz),
    base_extend "none" or "hold". still: no base motion. engine: "auto", "chain",
    "spatial" or "simbody" (as `ahtsim simulate --engine`).
    max_steps, max_wall_time (s): limits of the run. strength: shaker strength factor.
    out: also write the outputs there (timeseries.csv, .sto, summary.json); with html, also
    OUT/animation.html (``--html``; :meth:`SimulationResult.write_animation`).

    Returns a :class:`SimulationResult`; raises :class:`Error` for bad input or a failed run
    (nothing written).
    """
    sets: List[Tuple[str, float]] = []
    if isinstance(model, Model):
        sets.extend(model.overrides)
        model_name = model.origin
    else:
        model_name = os.fspath(model)
    if set is not None:
        items = set.items() if isinstance(set, Mapping) else set
        for k, v in items:
            sets.append((str(k), _finite(f"--set {k}=", v)))
    if amplitudes is not None:
        amplitudes = [float(a) for a in amplitudes]
        if len(amplitudes) != 3:
            raise Error(f"--amplitudes: expected exactly three numbers SH,EL,WR (rad), got {len(amplitudes)} values")
        amplitudes = [_finite("--amplitudes", a) for a in amplitudes]
    if base_columns is not None and len(base_columns) != 3:
        raise Error("--base-columns: expected three column names X,Y,PITCH")
    cpp = _ahtsim.simulate(
        shake=shake, integrator=integrator, base_extend=base_extend, model=model_name, shaker=shaker,
        frequency_hz=_finite("--frequency", frequency), amplitudes_rad=amplitudes, phase_rad=_finite("--phase", phase), sets=sets,
        duration_s=_finite("--duration", duration), accuracy=_finite("--accuracy", accuracy),
        output_step_s=_finite("--output-step", output_step), base_csv=os.fspath(base_csv) if base_csv else "",
        base_motion=os.fspath(base_motion) if base_motion else "", base_columns=list(base_columns) if base_columns else None,
        base_cutoff_hz=_finite("--base-cutoff", base_cutoff), still_base=bool(still), head_body=head, base_body=base,
        engine=engine, max_steps=int(max_steps), max_wall_time_s=_finite("--max-wall-time", max_wall_time),
        strength_factor=_finite("--strength", strength), kinetics_with_neck_load=bool(neck_load_kinetics))
    if html and out is None:
        raise Error("--html needs --out (the page is written beside the outputs)")
    result = SimulationResult(cpp)
    if out is not None:
        if html:  # the page first: a page that cannot be made leaves nothing written
            result.write_animation(out)
        result.write(out)
    return result


# ---------------------------------------------------------------- thresholds (`ahtsim thresholds`)

def thresholds(age: Optional[str] = None, brain_mass: Optional[float] = None) -> Dict[str, Any]:
    """Concussion and SDH thresholds scaled to an infant brain (thesis Table C.1, SPEC §7), as
    ``ahtsim thresholds --json`` (the same document): keys caveat, source, region_rule, reference,
    thresholds (a list with age, body_mass_kg, brain_mass_kg, concussion/sdh {alpha_rad_per_s2,
    omega_rad_per_s}). age: "newborn", "4.5mo", "12mo" (default all three); or brain_mass (kg)."""
    return json.loads(_ahtsim.thresholds_json(age or "", _finite("--brain-mass", brain_mass)))


def classify(peak_angular_acceleration_rad_per_s2: float, peak_angular_velocity_rad_per_s: float,
             brain_mass_kg: float) -> Dict[str, bool]:
    """Which thresholds a peak |α| (rad/s²) and |ω| (rad/s) exceed for a brain mass (kg), and
    whether they lie inside the concussion and SDH regions (SPEC §7)."""
    return _ahtsim.classify(float(peak_angular_acceleration_rad_per_s2), float(peak_angular_velocity_rad_per_s),
                            float(brain_mass_kg))


# ---------------------------------------------------------------- studies (`ahtsim study ...`)

def _parse_csv_columns(text: str) -> Dict[str, np.ndarray]:
    rows = list(csv.reader(_io.StringIO(text)))
    header, body = rows[0], rows[1:]
    out: Dict[str, np.ndarray] = {}
    for k, name in enumerate(header):
        cells = [r[k] for r in body]
        try:
            out[name] = np.array([float(c) if c != "" else np.nan for c in cells], dtype=float)
        except ValueError:
            out[name] = np.array(cells, dtype=object)
    return out


class StudyStore:
    """A study's SQLite store (read-only): its trials, summary statistics and report."""

    def __init__(self, path: Union[str, os.PathLike]):
        self.path = os.fspath(path)
        self._meta: Optional[Dict[str, Any]] = None

    @property
    def meta(self) -> Dict[str, Any]:
        """The store's provenance: study_name, study_file (its text), model_file, ahtsim_version,
        seed, trials, engine, accuracy, ..., variables and results_digest (a text digest of every
        results table: equal for equal results whatever the threads)."""
        if self._meta is None:
            self._meta = _ahtsim.study_meta(self.path)
        return self._meta

    def trials_csv(self) -> str:
        """Every trial as ``ahtsim study export`` writes it (CSV text)."""
        return _ahtsim.study_trials_csv(self.path)

    def trials(self) -> Dict[str, np.ndarray]:
        """Every trial, by column of ``ahtsim study export`` (trial, status, reason, the inputs,
        then the outputs, named with units): float arrays (NaN where empty), strings as objects."""
        return _parse_csv_columns(self.trials_csv())

    def to_pandas(self):
        """The trials as a pandas DataFrame (needs pandas)."""
        import pandas as pd
        return pd.DataFrame(self.trials())

    def summary(self) -> Dict[str, Any]:
        """The statistics ``ahtsim study summary`` prints, as data: counts, thresholds, and per
        block ("all" ok trials; "within_strength" with the kinetic filter, or None) the values of
        every peak quantity, the probabilities with 95 % Clopper–Pearson intervals, the
        convergence verdicts and the sensitivity |ρ|; "text" is the printed summary."""
        return _ahtsim.study_summary(self.path)

    def export(self, out: Union[str, os.PathLike]) -> str:
        """Writes the trials CSV (``ahtsim study export --out``), atomically."""
        _ahtsim.study_export(self.path, os.fspath(out))
        return os.fspath(out)

    def report(self, out: Union[str, os.PathLike]) -> str:
        """Writes the self-contained HTML report (``ahtsim study report --out``)."""
        _ahtsim.study_report(self.path, os.fspath(out))
        return os.fspath(out)

    def __repr__(self) -> str:
        return f"ahtsim.StudyStore({self.path!r})"


def open_store(path: Union[str, os.PathLike]) -> StudyStore:
    """Opens an existing study store for reading."""
    if not os.path.exists(os.fspath(path)):
        raise Error(f"{os.fspath(path)}: no such study store")
    return StudyStore(path)


def _study_sets(sets) -> List[str]:
    """(field, value) pairs as ``--set FIELD=VALUE`` texts: True/False as TOML's true/false."""
    pairs = sets.items() if isinstance(sets, Mapping) else (sets or ())
    return [f"{k}={str(v).lower() if isinstance(v, bool) else v}" for k, v in pairs]


def run_study(file: Union[str, os.PathLike], *, store: Optional[Union[str, os.PathLike]] = None,
              trials: Optional[int] = None, threads: Optional[int] = None, max_steps: int = 1_000_000,
              max_wall_time: float = 3600.0, busy_timeout: float = 10.0, progress: bool = False,
              set: Union[Mapping[str, Any], Iterable[Tuple[str, Any]], None] = None) -> StudyStore:
    """Runs (or resumes, or grows) a study into its store, as ``ahtsim study run FILE``.

    set: fields of the study file replaced, as ``--set FIELD=VALUE`` ({"model":
    "infant-4.5mo-calibrated"}; the store records them and refuses a resume with others).
    store: default ahtsim-out/studies/<file stem>.sqlite. trials: instead of the file's. threads:
    worker threads (default every core). max_steps, max_wall_time (s): per trial. busy_timeout (s).
    progress: print the progress line on stderr. Returns the :class:`StudyStore`; its
    ``last_run`` says what this run did (trials_run, trials_skipped, wall_s, extremes_checked).
    """
    file = os.fspath(file)
    if not os.path.isfile(file):
        raise Error(f"file: File does not exist: {file}")
    if trials is not None and int(trials) <= 0:
        raise Error(f"--trials {trials}: expected a positive number")
    r = _ahtsim.study_run(bool(progress), file=file, store=os.fspath(store) if store else "", trials=int(trials or 0),
                          threads=int(threads) if threads is not None else _ahtsim.hardware_threads(), max_steps=int(max_steps),
                          max_wall_time_s=_finite("--max-wall-time", max_wall_time),
                          busy_timeout_s=_finite("--busy-timeout", busy_timeout), sets=_study_sets(set))
    s = StudyStore(r["store"])
    s.last_run = r
    return s


# ---------------------------------------------------------------- identification, IMU, OpenSim tools

def _out_dir(out, command: str, file: str) -> str:
    d = os.fspath(out) if out else os.path.join("ahtsim-out", command, os.path.splitext(os.path.basename(file))[0])
    if os.path.exists(d) and not os.path.isdir(d):
        raise Error(f"--out {d}: is an existing file, not a directory")
    os.makedirs(d, exist_ok=True)
    return d


def identify(file: Union[str, os.PathLike], *, threads: int = 0, out: Optional[Union[str, os.PathLike]] = None,
             write: bool = True, progress: bool = False) -> Dict[str, Any]:
    """Parameter identification from an identification file (``ahtsim identify FILE``, SPEC §9).

    Returns {"result": result.json as a dict, "channels": channels.csv's columns as NumPy arrays
    (measured and fitted, named with units), "text": the printed table, "out": the folder}; with
    write (default) also writes OUT/result.json, fit.html, channels.csv (default OUT
    ahtsim-out/identify/<file stem>). threads: 0 = the file's fit.threads."""
    file = os.fspath(file)
    d = _out_dir(out, "identify", file) if write else ""
    r = _ahtsim.identify(file, int(threads), d, bool(progress))
    return {"result": json.loads(r["result_json"]), "channels": _parse_csv_columns(r["channels_csv"]),
            "text": r["text"], "out": d or None}


def sensitivity(file: Union[str, os.PathLike], *, threads: int = 0, out: Optional[Union[str, os.PathLike]] = None,
                write: bool = True) -> Dict[str, Any]:
    """One-at-a-time sweeps against measured data (``ahtsim sensitivity FILE``): {"result":
    sensitivity.json as a dict, "text": the printed table, "out": the folder}."""
    file = os.fspath(file)
    d = _out_dir(out, "sensitivity", file) if write else ""
    r = _ahtsim.sensitivity(file, int(threads), d)
    return {"result": json.loads(r["result_json"]), "text": r["text"], "out": d or None}


def imu_analyze(file: Union[str, os.PathLike], *, columns: Sequence[str] = (), imu: str = "",
                out: Optional[Union[str, os.PathLike]] = None) -> Dict[str, Any]:
    """IMU analysis (``ahtsim imu analyze``): a setup file (.toml) or a CSV recording with
    ``columns`` ("CHANNEL=COLUMN[UNIT]") or ``imu`` (a simulated IMU's name). Returns {"result":
    the JSON as a dict, "text": the printed table, "written": files written (with out, or a setup
    file's [output] folder)}."""
    file = os.fspath(file)
    out_dir = os.fspath(out) if out else ""
    if not out_dir and file.endswith(".toml"):
        out_dir = os.path.join("ahtsim-out", "imu", os.path.splitext(os.path.basename(file))[0])
    r = _ahtsim.imu_analyze(file, list(columns), imu, out_dir)
    return {"result": json.loads(r["result_json"]), "text": r["text"], "written": list(r["written"])}


def ik(setup: Union[str, os.PathLike], *, out: Optional[str] = None, report: Optional[str] = None) -> Dict[str, Any]:
    """OpenSim inverse kinematics from a setup file (``ahtsim ik SETUP``): {"report": the JSON
    report as a dict, "written": the files written}."""
    r = _ahtsim.ik(setup=os.fspath(setup), out=out, report=report)
    return {"report": json.loads(r["report_json"]), "written": list(r["written"])}


def id(setup: Union[str, os.PathLike], *, coordinates: Optional[str] = None, out: Optional[str] = None,
       cutoff: Optional[float] = None, report: Optional[str] = None) -> Dict[str, Any]:  # noqa: A001 (the command's name)
    """OpenSim inverse dynamics from a setup file (``ahtsim id SETUP``): {"report": the JSON
    report as a dict, "written": the files written}."""
    r = _ahtsim.id(setup=os.fspath(setup), coordinates=coordinates, out=out, cutoff_hz=_finite("--cutoff", cutoff), report=report)
    return {"report": json.loads(r["report_json"]), "written": list(r["written"])}


# ---------------------------------------------------------------- anatomy (`ahtsim anatomy build|register`)

def anatomy_build(file: Union[str, os.PathLike], out: Union[str, os.PathLike]) -> Model:
    """Builds a model file from bone meshes and landmarks (``ahtsim anatomy build FILE --out OUT``,
    SPEC §10), written atomically; returns the written model loaded."""
    _ahtsim.anatomy_build(os.fspath(file), os.fspath(out))
    return Model(out)


def anatomy_register(moving: Union[str, os.PathLike], fixed: Union[str, os.PathLike], *, method: str = "point",
                     scale: float = 1.0, init_centroids: bool = False) -> Dict[str, Any]:
    """Rigid registration of one bone mesh onto another (``ahtsim anatomy register``): method
    "point" or "plane" (ICP) or "kabsch" (same vertex order); scale converts the meshes' unit to
    m. Returns the ``--json`` report as a dict (transform, RMS distances in m, converged, ...)."""
    return json.loads(_ahtsim.anatomy_register(os.fspath(moving), os.fspath(fixed), method, _finite("--scale", scale),
                                               bool(init_centroids)))


def anatomy_frames(file: Union[str, os.PathLike]) -> Dict[str, Any]:
    """ISB frames of the bones of an anatomy build file and the transform of each functional
    spinal unit (``ahtsim anatomy frames FILE --json``, SPEC §10), without writing a model:
    {"bones": [{name, frame_in_common {matrix, origin_m, axes_as_columns}, landmarks_in_bone_m}],
    "joints": [{name, parent, child, fsu, used}]}; lengths in m, angles in rad."""
    return json.loads(_ahtsim.anatomy_frames(os.fspath(file)))


def anatomy_inertia(meshes: Sequence[Union[str, os.PathLike]] = (), *, density: Optional[float] = None,
                    mass: Optional[float] = None, scale: float = 1.0, allow_open: bool = False,
                    elliptic_cylinder: Sequence[float] = (), cylinder: Sequence[float] = (),
                    box: Sequence[float] = ()) -> Dict[str, Any]:
    """Mass properties (``ahtsim anatomy inertia ... --json``): each mesh by both mesh methods
    (exact volume integrals and the thesis's point cloud, Eqs. 4.1–4.2) and solid primitives
    (elliptic_cylinder (a, b, h) of Eq. 4.4, cylinder (radius, length), box (x, y, z), m).
    Exactly one of density (kg/m³) and mass (kg); scale converts mesh units to m. Masses in kg,
    centres of mass in m, inertia about the centre of mass in kg·m², in the mesh's coordinates."""
    return json.loads(_ahtsim.anatomy_inertia([os.fspath(m) for m in meshes], _finite("--density", density) or 0.0,
                                              _finite("--mass", mass) or 0.0, _finite("--scale", scale), bool(allow_open),
                                              [float(x) for x in elliptic_cylinder], [float(x) for x in cylinder],
                                              [float(x) for x in box]))


def anatomy_average(meshes: Sequence[Union[str, os.PathLike]], out: Union[str, os.PathLike], *,
                    correspondence: str = "known", method: str = "point", reference: int = 0, scale: float = 1.0,
                    acceptable_rms: Optional[float] = None) -> Dict[str, Any]:
    """Average shape of one bone across meshes (``ahtsim anatomy average MESH... --out OUT --json``):
    writes the mean mesh to out (.vtp or .obj) and returns the ``--json`` report (alignments, RMS
    distances and per-vertex spreads in m), whose "all_aligned" is False where an ICP alignment
    did not converge (the CLI's exit code 1). correspondence "known" (same vertex order) or
    "nearest"; method "point" or "plane" (ICP, for nearest); acceptable_rms in m."""
    text, aligned = _ahtsim.anatomy_average(os.fspath(out), meshes=[os.fspath(m) for m in meshes], correspondence=correspondence,
                                            method=method, reference=int(reference), scale=_finite("--scale", scale),
                                            acceptable_rms_m=_finite("--acceptable-rms", acceptable_rms))
    r = json.loads(text)  # the CLI's report, its "all_aligned" included
    assert r["all_aligned"] == aligned
    return r
