"""Type stubs of pantosim._pantosim, the C++ library's bindings (python/src/*.cpp).

Names match the C++ API one to one. Units are SI (m, kg, N, s, rad/s) unless a name says
otherwise; case-file keys (from_dict/to_dict) carry their unit as in case files.
"""

import os
from collections.abc import Callable, Iterable, Iterator, Mapping, MutableSequence, Sequence
from typing import Any, overload

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
PathLike = str | os.PathLike[str]
OverridesLike = (
    None | str | Mapping[str, Any] | Iterable["Override | str | tuple[str, Any]"]
)
"""None, {key: value}, one "KEY=VALUE" text, or a list of Override, "KEY=VALUE" texts and
(key, value) pairs; non-string values are written as TOML (toml_value)."""

kRk4StabilityLimit: float
_binding_drift: list[str]

# ---- errors ---------------------------------------------------------------------------------------

class InputError(ValueError):
    """A bad input; str() is the library's message "file:line: key = value: valid"."""

    key: str
    value: str
    valid: str
    file: str
    line: int

class SimulationError(RuntimeError):
    """The simulation left the physical domain (non-finite state)."""

def format_value(value: float) -> str: ...

# ---- specs (case-file tables) ---------------------------------------------------------------------

class Placement:
    """Where a family of point elements (supports, droppers, point masses) sits along the line; exactly one of the four ways is used."""

    span_boundaries: bool
    """true: one at each interior span boundary. Case-file key: at_span_boundaries."""
    per_span: int
    """number per span, uniformly spaced: offset (i+1/2) span/n. Case-file key: per_span."""
    span_offsets: list[float]
    """offsets from the start of every span, m. Case-file key: span_offsets_m."""
    positions: list[float]
    """absolute positions from x = 0, m. Case-file key: positions_m."""
    def __init__(self, *, span_boundaries: bool = ..., per_span: int = ..., span_offsets: list[float] = ..., positions: list[float] = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> Placement: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class WireSpec:
    """One wire, pinned at x = 0 and x = L, constant tension, uniform density (thesis A.2)."""

    name: str
    """unique wire name. Case-file key: name."""
    tension: float
    """tension, N. Case-file key: tension_n."""
    linear_density: float
    """mass per length, kg/m. Case-file key: linear_density_kg_m."""
    bending_stiffness: float
    """bending stiffness EI, N m^2. Case-file key: bending_stiffness_n_m2."""
    start: float
    """FE: position of the wire's first (anchored) end, m; nan = 0. Case-file key: start_m."""
    end: float
    """FE: position of the wire's last (anchored) end, m; nan = line end. Case-file key: end_m."""
    height: float
    """FE: design height of the wire's ends and supports, m. Case-file key: height_m."""
    contact: bool
    """FE: pantographs also touch this wire (tension sections). Case-file key: contact."""
    def __init__(self, *, name: str = ..., tension: float = ..., linear_density: float = ..., bending_stiffness: float = ..., start: float = ..., end: float = ..., height: float = ..., contact: bool = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> WireSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...
    end_attached_to: str
    end_condition: str
    profile_heights: list[float]
    profile_positions: list[float]
    start_attached_to: str
    start_condition: str

class SupportSpec:
    """Springs from a wire to ground (towers, registration arms): thesis S_j, eq. A.42. Default placement: the interior span boundaries."""

    wire: str
    """name of the wire held. Case-file key: wire."""
    stiffness: float
    """stiffness of each support, N/m. Case-file key: stiffness_n_m."""
    placement: Placement
    """Written in this table of the case file with the keys at_span_boundaries, per_span, span_offsets_m, positions_m."""
    def __init__(self, *, wire: str = ..., stiffness: float = ..., placement: Placement = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> SupportSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class DropperSpec:
    """Springs between two wires (droppers): thesis K_j, eq. A.40."""

    upper_wire: str
    """name of the wire at the dropper's top. Case-file key: upper_wire."""
    lower_wire: str
    """name of the wire at the dropper's bottom. Case-file key: lower_wire."""
    stiffness: float
    """stiffness of each dropper, N/m. Case-file key: stiffness_n_m."""
    placement: Placement
    """Written in this table of the case file with the keys at_span_boundaries, per_span, span_offsets_m, positions_m."""
    slack: bool
    """FE: true = tension only, slack in compression. Case-file key: slack."""
    compression_stiffness: float
    """FE: stiffness while slack, N/m. Case-file key: compression_stiffness_n_m."""
    axial_stiffness: float
    """FE: EA, N; stiffness = EA / found length. Case-file key: axial_stiffness_n."""
    linear_density: float
    """FE: dropper mass per length, kg/m. Case-file key: linear_density_kg_m."""
    def __init__(self, *, upper_wire: str = ..., lower_wire: str = ..., stiffness: float = ..., placement: Placement = ..., slack: bool = ..., compression_stiffness: float = ..., axial_stiffness: float = ..., linear_density: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> DropperSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class PointMassSpec:
    """Point masses on a wire (clamps, steady arms)."""

    wire: str
    """name of the wire carrying the masses. Case-file key: wire."""
    mass: float
    """mass of each point, kg. Case-file key: mass_kg."""
    placement: Placement
    """Written in this table of the case file with the keys at_span_boundaries, per_span, span_offsets_m, positions_m."""
    def __init__(self, *, wire: str = ..., mass: float = ..., placement: Placement = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> PointMassSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class ModalSpec:
    """How the Fourier-Lagrange modal model is discretised and which modes are kept."""

    sine_terms: int
    """sine terms per wire (thesis: 20); 0 = chosen until converged. Case-file key: sine_terms."""
    num_modes: int
    """modes kept, lowest first; 0 = all physical modes. Case-file key: num_modes."""
    cutoff_frequency: float
    """keep physical modes below this frequency, Hz; 0 = no cut-off. Case-file key: cutoff_hz."""
    damping_ratio: float
    """modal damping ratio of every kept mode. Case-file key: damping_ratio."""
    tolerance: float
    """largest relative error of the kept frequencies accepted. Case-file key: tolerance."""
    unconverged_on_purpose: bool
    """true: an explicit sine_terms left unconverged gives no warning. Case-file key: unconverged_on_purpose."""
    def __init__(self, *, sine_terms: int = ..., num_modes: int = ..., cutoff_frequency: float = ..., damping_ratio: float = ..., tolerance: float = ..., unconverged_on_purpose: bool = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> ModalSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class FeSpec:
    """How the finite-element model is meshed, loaded and damped (method "fe", docs/fe-model.md); its time integration is RunConfig.integrator."""

    element_length: float
    """longest beam element, m. Case-file key: element_length_m."""
    mass_matrix: str
    """"lumped" or "consistent". Case-file key: mass_matrix."""
    rayleigh_mass: float
    """Rayleigh damping C = a M + b K: a, 1/s. Case-file key: rayleigh_alpha_1_s."""
    rayleigh_stiffness: float
    """Rayleigh damping C = a M + b K: b, s. Case-file key: rayleigh_beta_s."""
    damping_ratio: float
    """damping ratio at both damping_frequencies_hz (gives a and b). Case-file key: damping_ratio."""
    damping_frequencies: list[float]
    """the two frequencies where zeta = damping_ratio, Hz. Case-file key: damping_frequencies_hz."""
    gravity: float
    """gravity, m/s^2. Case-file key: gravity_m_s2."""
    presag: float
    """contact-wire pre-sag at mid-span, m. Case-file key: presag_m."""
    line_ends: str
    """wire ends at x = 0 and L: "anchored" or "absorbing". Case-file key: line_ends."""
    moving_window_ahead: float
    """moving window: line kept ahead of the pantographs, m; 0 = whole line. Case-file key: moving_window_ahead_m."""
    moving_window_behind: float
    """moving window: line kept behind the pantographs, m. Case-file key: moving_window_behind_m."""
    moving_window_absorbing: float
    """moving window: absorbing layer at each cut end, m. Case-file key: moving_window_absorbing_m."""
    def __init__(self, *, element_length: float = ..., mass_matrix: str = ..., rayleigh_mass: float = ..., rayleigh_stiffness: float = ..., damping_ratio: float = ..., damping_frequencies: list[float] = ..., gravity: float = ..., presag: float = ..., line_ends: str = ..., moving_window_ahead: float = ..., moving_window_behind: float = ..., moving_window_absorbing: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> FeSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class SpanSpec:
    """The spans from x = 0: either count x length, or a list of lengths."""

    count: int
    """number of equal spans (with length_m). Case-file key: count."""
    length: float
    """length of each equal span, m. Case-file key: length_m."""
    lengths: list[float]
    """span lengths one by one from x = 0, m. Case-file key: lengths_m."""
    def __init__(self, *, count: int = ..., length: float = ..., lengths: list[float] = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> SpanSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class CatenarySpec:
    """The editable description of an overhead line ([catenary] of a case file); build_catenary() checks and compiles it."""

    name: str
    """free text shown in reports. Case-file key: name."""
    method: str
    """discretisation: "modal" or "fe". Case-file key: method."""
    shared_methods: list[str]
    """methods whose keys the catenary carries on purpose, e.g. ["modal", "fe"]. Case-file key: shared_methods."""
    spans: SpanSpec
    """Case-file table [spans]."""
    wires: WireSpecList
    """Case-file array of tables [[wires]]; edits act in place."""
    contact_wire: str
    """wire the pantographs touch (default: the last wire). Case-file key: contact_wire."""
    supports: SupportSpecList
    """Case-file array of tables [[supports]]; edits act in place."""
    droppers: DropperSpecList
    """Case-file array of tables [[droppers]]; edits act in place."""
    point_masses: PointMassSpecList
    """Case-file array of tables [[point_masses]]; edits act in place."""
    modal: ModalSpec
    """Case-file table [modal]."""
    fe: FeSpec
    """Case-file table [fe]."""
    def __init__(self, *, name: str = ..., method: str = ..., shared_methods: list[str] = ..., spans: SpanSpec = ..., wires: WireSpecList = ..., contact_wire: str = ..., supports: SupportSpecList = ..., droppers: DropperSpecList = ..., point_masses: PointMassSpecList = ..., modal: ModalSpec = ..., fe: FeSpec = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> CatenarySpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...
    irregularities: list[IrregularitySpec]
    overlaps: list[OverlapSpec]
    stagger: list[StaggerSpec]
    steady_arms: list[SteadyArmSpec]
    stitch_wires: list[StitchSpec]
    wear: list[WearSpec]

class PantographStageSpec:
    """One mass of the pantograph chain and the link to the stage below (the base for the first stage); relative travel is y_this - y_below."""

    name: str
    """stage name. Case-file key: name."""
    mass: float
    """mass, kg. Case-file key: mass_kg."""
    stiffness: float
    """spring to the stage below, N/m. Case-file key: stiffness_n_m."""
    damping: float
    """damper to the stage below, N s/m. Case-file key: damping_n_s_m."""
    one_way_damping: float
    """extra damping while moving down relative to the stage below, N s/m. Case-file key: one_way_damping_n_s_m."""
    stop_min: float
    """lowest travel relative to the stage below, m. Case-file key: stop_min_m."""
    stop_max: float
    """highest travel relative to the stage below, m. Case-file key: stop_max_m."""
    friction: float
    """Coulomb friction force of the link, N. Case-file key: friction_n."""
    friction_velocity: float
    """friction regularisation: F_c tanh(v / this), m/s. Case-file key: friction_velocity_m_s."""
    spring_travels: list[float]
    """force-travel spring: travels, m. Case-file key: spring_travels_m."""
    spring_forces: list[float]
    """force-travel spring: forces, N. Case-file key: spring_forces_n."""
    def __init__(self, *, name: str = ..., mass: float = ..., stiffness: float = ..., damping: float = ..., one_way_damping: float = ..., stop_min: float = ..., stop_max: float = ..., friction: float = ..., friction_velocity: float = ..., spring_travels: list[float] = ..., spring_forces: list[float] = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> PantographStageSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class AerodynamicSpec:
    """The aerodynamic uplift added to the static uplift: none, quadratic F0 + c1 v + c2 v^2, or a table of (speed, force)."""

    law: str
    """"none", "quadratic" or "table". Case-file key: law."""
    c1: float
    """quadratic law: linear term, N per km/h. Case-file key: c1_n_per_kmh. This attribute is SI: the case-file value times 3.6."""
    c2: float
    """quadratic law: quadratic term, N per (km/h)^2. Case-file key: c2_n_per_kmh2. This attribute is SI: the case-file value times 12.96."""
    speeds: list[float]
    """table law: speeds, km/h. Case-file key: speeds_kmh. This attribute is SI: the case-file value times 0.277778."""
    forces: list[float]
    """table law: aerodynamic force at each speed, N. Case-file key: forces_n."""
    def __init__(self, *, law: str = ..., c1: float = ..., c2: float = ..., speeds: list[float] = ..., forces: list[float] = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> AerodynamicSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class StripSpec:
    """One collector strip on the head."""

    name: str
    """strip name. Case-file key: name."""
    offset: float
    """along the track from the head's centre, + towards the front, m. Case-file key: offset_m."""
    contact_stiffness: float
    """contact stiffness of the strip, N/m. Case-file key: contact_stiffness_n_m."""
    mass_share: float
    """share of the head mass at the strip. Case-file key: mass_share."""
    def __init__(self, *, name: str = ..., offset: float = ..., contact_stiffness: float = ..., mass_share: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> StripSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class HeadSpec:
    """The head's motion: level, or pitching (rigid)."""

    pitch: bool
    """true: the head pitches (rigid, vertical and pitch motion). Case-file key: pitch."""
    pitch_inertia: float
    """pitch inertia about the centre, kg m^2. Case-file key: pitch_inertia_kg_m2."""
    pitch_stiffness: float
    """pitch spring to the frame, N m/rad. Case-file key: pitch_stiffness_n_m_rad."""
    pitch_damping: float
    """pitch damper to the frame, N m s/rad. Case-file key: pitch_damping_n_m_s_rad."""
    def __init__(self, *, pitch: bool = ..., pitch_inertia: float = ..., pitch_stiffness: float = ..., pitch_damping: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> HeadSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...
    working_width: float

class ControlSpec:
    """An actuator and its controller (an active pantograph)."""

    controller: str
    """"none", "pid" or "skyhook". Case-file key: controller."""
    actuator: str
    """"frame" (base to frame) or "head" (frame to head). Case-file key: actuator."""
    rate: float
    """control rate, Hz (0 = every step). Case-file key: rate_hz."""
    delay: float
    """delay from sensor to actuator, s. Case-file key: delay_s."""
    time_constant: float
    """actuator lag (first order), s. Case-file key: time_constant_s."""
    max_force: float
    """actuator saturation, N. Case-file key: max_force_n."""
    sensor_cutoff: float
    """force sensor low-pass cut-off, Hz (0 = none). Case-file key: sensor_cutoff_hz."""
    target_force: float
    """pid: commanded contact force, N (nan = the uplift). Case-file key: target_force_n."""
    kp: float
    """pid: proportional gain. Case-file key: kp."""
    ki: float
    """pid: integral gain, 1/s. Case-file key: ki_1_s."""
    kd: float
    """pid: derivative gain, s. Case-file key: kd_s."""
    skyhook_damping: float
    """skyhook damping, N s/m. Case-file key: skyhook_damping_n_s_m."""
    def __init__(self, *, controller: str = ..., actuator: str = ..., rate: float = ..., delay: float = ..., time_constant: float = ..., max_force: float = ..., sensor_cutoff: float = ..., target_force: float = ..., kp: float = ..., ki: float = ..., kd: float = ..., skyhook_damping: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> ControlSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class PantographSpec:
    """A lumped-mass pantograph: stages from the base to the head, its strips, uplift (static and aerodynamic), head, controller and its place behind the leading position."""

    name: str
    """free text shown in reports. Case-file key: name."""
    static_uplift: float
    """static uplift force F0, N. Case-file key: static_uplift_n."""
    contact_stiffness: float
    """contact strip stiffness K_s, N/m. Case-file key: contact_stiffness_n_m."""
    stop_stiffness: float
    """penalty stiffness of the stops, N/m. Case-file key: stop_stiffness_n_m."""
    offset: float
    """distance behind the leading pantograph position, m. Case-file key: offset_m."""
    direction: str
    """"knuckle-leading" or "knuckle-trailing". Case-file key: direction."""
    aerodynamic: AerodynamicSpec
    """Case-file table [aerodynamic]."""
    aerodynamic_trailing: AerodynamicSpec
    """Case-file table [aerodynamic_trailing]."""
    aerodynamic_shares: list[float]
    """share of the aerodynamic force on each stage, base to head. Case-file key: aerodynamic_shares."""
    stages: PantographStageSpecList
    """Case-file array of tables [[stages]]; edits act in place."""
    strips: StripSpecList
    """Case-file array of tables [[strips]]; edits act in place."""
    head: HeadSpec
    """Case-file table [head]."""
    control: ControlSpec
    """Case-file table [control]."""
    def __init__(self, *, name: str = ..., static_uplift: float = ..., contact_stiffness: float = ..., stop_stiffness: float = ..., offset: float = ..., direction: str = ..., aerodynamic: AerodynamicSpec = ..., aerodynamic_trailing: AerodynamicSpec = ..., aerodynamic_shares: list[float] = ..., stages: PantographStageSpecList = ..., strips: StripSpecList = ..., head: HeadSpec = ..., control: ControlSpec = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> PantographSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class StatisticsWindow:
    """Part of the run over which contact statistics are taken: by position (x_min, x_max) or by time (t_min, t_max), not both; unset (NaN) bounds mean the whole run."""

    x_min: float
    """window start, pantograph position, m. Case-file key: x_min_m."""
    x_max: float
    """window end, pantograph position, m. Case-file key: x_max_m."""
    t_min: float
    """window start, time, s. Case-file key: t_min_s."""
    t_max: float
    """window end, time, s. Case-file key: t_max_s."""
    def __init__(self, *, x_min: float = ..., x_max: float = ..., t_min: float = ..., t_max: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> StatisticsWindow: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class IntegratorConfig:
    """The time integration of a run ([run.integrator]): "rk4" (modal), "hht" or "newmark" (fe); empty = the method's default."""

    scheme: str
    """"rk4" (modal), "hht" or "newmark" (fe); empty = the method's default. Case-file key: scheme."""
    alpha: float
    """HHT alpha in [-1/3, 0] (scheme "hht" only). Case-file key: alpha."""
    max_iterations: int
    """implicit schemes: dropper-state and contact iterations per step. Case-file key: max_iterations."""
    def __init__(self, *, scheme: str = ..., alpha: float = ..., max_iterations: int = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> IntegratorConfig: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class RunConfig:
    """How a coupled run is made ([run] of a case file): speed, travel, step, integrator, output, snapshots and the statistics window."""

    speed: float
    """train speed, km/h. Case-file key: speed_kmh. This attribute is SI: the case-file value times 0.277778."""
    start_position: float
    """leading pantograph position at t = 0, m. Case-file key: start_m."""
    end_position: float
    """leading pantograph position at the end, m. Case-file key: end_m."""
    time_step: float
    """fixed integration step, s. Case-file key: time_step_s."""
    output_interval: float
    """history sampling interval, s (0 = every step). Case-file key: output_interval_s."""
    snapshot_times: list[float]
    """times of wire-shape snapshots, s. Case-file key: snapshot_times_s."""
    snapshot_interval: float
    """snapshot every interval, s (0 = none). Case-file key: snapshot_interval_s."""
    snapshot_points: int
    """samples along the line per snapshot. Case-file key: snapshot_points."""
    threads: int
    """threads of one run (the FE step uses up to 2). Case-file key: threads."""
    integrator: IntegratorConfig
    """Case-file table [integrator]."""
    window: StatisticsWindow
    """Case-file table [window]."""
    def __init__(self, *, speed: float = ..., start_position: float = ..., end_position: float = ..., time_step: float = ..., output_interval: float = ..., snapshot_times: list[float] = ..., snapshot_interval: float = ..., snapshot_points: int = ..., threads: int = ..., integrator: IntegratorConfig = ..., window: StatisticsWindow = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> RunConfig: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class WireSpecList(MutableSequence[WireSpec]):
    """A list of WireSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[WireSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> WireSpec: ...
    @overload
    def __getitem__(self, i: slice) -> WireSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: WireSpec) -> None: ...

class SupportSpecList(MutableSequence[SupportSpec]):
    """A list of SupportSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[SupportSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> SupportSpec: ...
    @overload
    def __getitem__(self, i: slice) -> SupportSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: SupportSpec) -> None: ...

class DropperSpecList(MutableSequence[DropperSpec]):
    """A list of DropperSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[DropperSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> DropperSpec: ...
    @overload
    def __getitem__(self, i: slice) -> DropperSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: DropperSpec) -> None: ...

class PointMassSpecList(MutableSequence[PointMassSpec]):
    """A list of PointMassSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[PointMassSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> PointMassSpec: ...
    @overload
    def __getitem__(self, i: slice) -> PointMassSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: PointMassSpec) -> None: ...

class PantographStageSpecList(MutableSequence[PantographStageSpec]):
    """A list of PantographStageSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[PantographStageSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> PantographStageSpec: ...
    @overload
    def __getitem__(self, i: slice) -> PantographStageSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: PantographStageSpec) -> None: ...

class StripSpecList(MutableSequence[StripSpec]):
    """A list of StripSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[StripSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> StripSpec: ...
    @overload
    def __getitem__(self, i: slice) -> StripSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: StripSpec) -> None: ...

class PantographSpecList(MutableSequence[PantographSpec]):
    """A list of PantographSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[PantographSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> PantographSpec: ...
    @overload
    def __getitem__(self, i: slice) -> PantographSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: PantographSpec) -> None: ...

def thesis_prototype_1() -> PantographSpec: ...
def thesis_prototype_2() -> PantographSpec: ...

# ---- case files ---------------------------------------------------------------------------------

class SourceLocation:
    file: str
    line: int

class Override:
    key: str
    value: str
    def __init__(self, key: str, value: Any) -> None: ...
    def __eq__(self, other: object) -> bool: ...

def parse_override(text: str) -> Override: ...
def toml_value(value: Any) -> str: ...

class Case:
    source: str
    catenary: CatenarySpec
    pantographs: PantographSpecList
    run: RunConfig
    locations: dict[str, SourceLocation]
    resolved_toml: str
    overrides: list[Override]
    def __init__(
        self,
        catenary: CatenarySpec = ...,
        pantographs: PantographSpecList | Sequence[PantographSpec] = ...,
        run: RunConfig = ...,
        source: str = "<python>",
    ) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> Case: ...
    def to_dict(self) -> dict[str, Any]: ...
    def __eq__(self, other: object) -> bool: ...

class CaseSource:
    file: os.PathLike[str]
    overrides: list[Override]
    def __init__(self, file: PathLike | None = None, overrides: OverridesLike = None) -> None: ...

def read_case(file: PathLike, overrides: OverridesLike = None) -> Case: ...
def parse_case(
    text: str, source_name: str = "<text>", base_dir: PathLike = ".", overrides: OverridesLike = None
) -> Case: ...
def default_case(overrides: OverridesLike = None) -> Case: ...
def load_case(source: CaseSource, extra: OverridesLike = None) -> Case: ...
def builtin_case_files() -> list[tuple[str, str]]: ...

# ---- catenary -------------------------------------------------------------------------------------

class PointSpring:
    wire_a: int
    wire_b: int
    position: float
    stiffness: float

class PointMass:
    wire: int
    position: float
    mass: float

class CatenaryModel:
    name: str
    length: float
    span_boundaries: list[float]
    wires: WireSpecList
    contact_wire: int
    supports: list[PointSpring]
    droppers: list[PointSpring]
    point_masses: list[PointMass]
    modal: ModalSpec
    def num_wires(self) -> int: ...
    def num_spans(self) -> int: ...
    def wire_index(self, name: str) -> int: ...
    def contact_wave_speed(self) -> float: ...
    def lateral_position(self, wire: int, x: list[float]) -> list[float]: ...
    def surface_offset(self, wire: int, x: list[float]) -> list[float]: ...

def build_catenary(spec: CatenarySpec) -> CatenaryModel: ...
def place_points(placement: Placement, span_boundaries: Sequence[float], key: str) -> list[float]: ...

class FourierLagrangeMatrices:
    sine_terms: int
    mass: FloatArray
    stiffness: FloatArray

def assemble_fourier_lagrange(model: CatenaryModel, sine_terms: int) -> FourierLagrangeMatrices: ...

class ModalBasis:
    length: float
    num_wires: int
    sine_terms: int
    contact_wire: int
    omega: FloatArray
    """rad/s, (N,)"""
    modal_mass: FloatArray
    """kg, (N,)"""
    damping_ratio: FloatArray
    coefficients: FloatArray
    """(W M, N)"""
    num_candidates: int
    num_physical: int
    spurious_threshold: float
    """Hz"""
    sine_terms_chosen: bool
    reference_sine_terms: int
    estimated_error: float
    """relative; nan = not estimated, inf = not resolved at M/2"""
    error_mode: int
    tolerance: float
    converged: bool
    frequencies_hz: FloatArray
    """Hz, (N,)"""
    def num_modes(self) -> int: ...
    def frequency_hz(self, i: int) -> float: ...
    def shape(self, mode: int, wire: int, x: float | npt.ArrayLike) -> FloatArray: ...
    def shape_positions(self) -> FloatArray: ...
    def shapes(self, x: npt.ArrayLike | None = None) -> FloatArray:
        """(N, W, len(x))"""
    def wire_coefficients(self, wire: int) -> FloatArray: ...

@overload
def compute_modes(model: CatenaryModel) -> ModalBasis: ...
@overload
def compute_modes(model: CatenaryModel, modal: ModalSpec) -> ModalBasis: ...
def bare_wire_frequency_hz(wire: WireSpec, length: float, m: int) -> float: ...

class RayleighDamping:
    alpha: float
    """1/s"""
    beta: float
    """s"""
    from_ratio: bool

def rayleigh_damping(fe: FeSpec) -> RayleighDamping: ...
def rayleigh_damping_ratio(alpha: float, beta: float, frequency_hz: float) -> float: ...

class FeModel:
    catenary: CatenaryModel
    fe: FeSpec
    num_dofs: int
    bandwidth: int
    contact_wires: list[int]
    dof_position: FloatArray
    dof_wire: list[int]
    dof_is_rotation: npt.NDArray[np.bool_]

def build_fe_model(spec: CatenarySpec) -> FeModel: ...

class FeDropperStatics:
    position: float
    force: float
    design_force: float
    length: float
    unstretched_length: float
    stiffness: float
    mass: float
    elongation: float
    taut: bool

class FeStatics:
    displacement: FloatArray
    droppers: list[FeDropperStatics]
    profile_error: float
    iterations: int
    num_slack: int
    def height(self, model: FeModel, wire: int, x: float) -> float: ...
    registrations: list[FeRegistrationStatics]
    support_reactions: list[float]

def solve_fe_statics(model: FeModel) -> FeStatics: ...

class FeModes:
    omega: FloatArray
    shapes: FloatArray
    iterations: int
    max_hz: float
    modes_below: int
    frequencies_hz: FloatArray
    def frequency_hz(self, i: int) -> float: ...

def compute_fe_modes(model: FeModel, statics: FeStatics, num_modes: int, tolerance: float = 1e-10) -> FeModes: ...

class ModalLine:
    model: CatenaryModel
    modes: ModalBasis

class FeLine:
    model: FeModel
    statics: FeStatics

class CatenaryLine:
    """A catenary built by the method its spec names, ready to run (build_line())."""

    method: str
    catenary: CatenaryModel
    modal: ModalLine | None
    fe: FeLine | None
    def is_fe(self) -> bool: ...

def build_line(spec: CatenarySpec) -> CatenaryLine: ...

# ---- pantographs and simulation ---------------------------------------------------------------

class Pantograph:
    def num_states(self) -> int: ...
    def num_bodies(self) -> int: ...
    def body_name(self, i: int) -> str: ...
    def static_uplift(self) -> float: ...
    def max_rate(self) -> float: ...
    def contact_stiffness(self) -> float: ...
    def head_mass(self) -> float: ...
    def num_strips(self) -> int: ...
    def strip_offset(self, strip: int) -> float: ...
    def strip_name(self, strip: int) -> str: ...
    def static_strip_force(self, strip: int) -> float: ...

def make_pantograph(spec: PantographSpec, key: str = "pantographs[0]", speed: float = 0.0) -> Pantograph: ...

class MovingPantograph:
    dynamics: Pantograph
    name: str
    offset: float

class MovingPantographList(Sequence[MovingPantograph]):
    def __getitem__(self, i: Any) -> Any: ...
    def __len__(self) -> int: ...

def make_pantographs(
    specs: PantographSpecList | Sequence[PantographSpec], speed: float = 0.0
) -> MovingPantographList: ...

class ControllerSensors:
    """What a controller reads at a control instant (SI units)."""

    time: float
    position: float
    speed: float
    frame_displacement: float
    frame_velocity: float
    head_displacement: float
    head_velocity: float
    contact_force: float
    interval: float
    def __init__(self) -> None: ...

ControllersLike = None | Callable[[ControllerSensors], float] | Mapping[int, Callable[[ControllerSensors], float]] | Sequence[Callable[[ControllerSensors], float] | None]
"""Controllers of the caller's: {pantograph index: callable(sensors) -> N}, a list, or one callable for pantograph 0."""

class UpliftRecord:
    static_force: float
    aerodynamic_force: float
    law: str
    direction: str

class StepCheck:
    max_rate: float
    max_stable_step: float

def check_step(
    modes: ModalBasis, pantographs: MovingPantographList | PantographSpecList | Sequence[PantographSpec]
) -> StepCheck: ...

class PantographHistory:
    name: str
    static_uplift: float
    uplift: UpliftRecord
    body_names: list[str]
    strip_names: list[str]
    strip_static_force: list[float]
    strip_force: FloatArray
    """N, (num_strips, num_samples); empty for one strip"""
    actuator_force: FloatArray
    time: FloatArray
    position: FloatArray
    contact_force: FloatArray
    wire_height: FloatArray
    body_displacement: FloatArray
    """m, (num_bodies, num_samples)"""
    in_contact: BoolArray
    def num_samples(self) -> int: ...
    def to_dataframe(self) -> Any:
        """pandas.DataFrame with the columns of history.csv (added by the pantosim package)."""
    lateral_position: Any
    wire_force: Any
    wire_names: list[str]
    working_width: float

class PantographHistoryList(Sequence[PantographHistory]):
    def __getitem__(self, i: Any) -> Any: ...
    def __len__(self) -> int: ...

class WireSnapshot:
    time: float
    pantograph_positions: FloatArray
    wire_displacement: FloatArray
    """m, (num_wires, num_points)"""

class WireSnapshotList(Sequence[WireSnapshot]):
    def __getitem__(self, i: Any) -> Any: ...
    def __len__(self) -> int: ...

class SimulationResult:
    pantographs: PantographHistoryList
    snapshot_positions: FloatArray
    wire_names: list[str]
    snapshots: WireSnapshotList
    time_step: float
    num_steps: int
    duration: float

class RunStatistics:
    steps: int
    factorizations: int
    solver_updates: int
    solves: int
    dropper_iterations: int
    newton_iterations: int
    contact_jacobians: int
    window_moves: int
    unconverged_steps: int
    team_steps: int
    max_slack: int

class RunModel:
    """The read-only constants of one run (prepare_run())."""

    method: str
    integrator: IntegratorConfig
    num_steps: int
    time_step: float
    num_contact_points: int
    pantographs: MovingPantographList

class RunData:
    """The mutable part of one run (make_run_data()); advance it with step(model, data)."""

    step_index: int
    state: FloatArray
    contact_force: FloatArray
    wire_height: FloatArray
    statistics: RunStatistics
    result: SimulationResult

PantographsLike = PantographSpecList | Sequence[PantographSpec] | PantographSpec

def prepare_run(
    line: CatenaryLine, pantographs: PantographsLike, run: RunConfig, controllers: ControllersLike = None
) -> RunModel: ...
def make_run_data(model: RunModel) -> RunData: ...
def step(model: RunModel, data: RunData) -> None: ...
def run_time(model: RunModel, data: RunData) -> float: ...
def run_done(model: RunModel, data: RunData) -> bool: ...
def simulate(
    line: CatenaryLine,
    pantographs: PantographsLike,
    run: RunConfig,
    progress: Callable[[float], Any] | None = None,
    controllers: ControllersLike = None,
) -> SimulationResult: ...

# ---- statistics -----------------------------------------------------------------------------------

class LossOfContactEvent:
    start_time_s: float
    start_position_m: float
    duration_s: float
    def to_dict(self) -> dict[str, float]: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> LossOfContactEvent: ...

class ContactStatistics:
    """Named as the "contact" object of the JSON of `pantosim run`; to_dict() equals it."""

    max_n: float
    min_n: float
    mean_n: float
    std_n: float
    percent_variation: float
    t_max_s: float
    t_min_s: float
    x_max_m: float
    x_min_m: float
    loss_of_contact: bool
    loss_fraction: float
    loss_events: list[LossOfContactEvent]
    window_start_s: float
    window_end_s: float
    num_samples: int
    static_uplift_n: float
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> ContactStatistics: ...
    def __eq__(self, other: object) -> bool: ...

def contact_statistics(history: PantographHistory, window: StatisticsWindow) -> ContactStatistics: ...

# ---- study ----------------------------------------------------------------------------------------

class CaseResult:
    line: CatenaryLine
    model: CatenaryModel
    modes: ModalBasis | None
    simulation: SimulationResult
    statistics: list[ContactStatistics]
    strip_statistics: list[list[ContactStatistics]]
    run_statistics: RunStatistics
    diagnostics: list[Diagnostic]
    lateral: list[list[StripLateral]]

class Diagnostic:
    key: str
    value: str
    message: str
    file: str
    line: int
    text: str
    """FILE:LINE: KEY = VALUE: message"""

def build_case_line(case: Case) -> CatenaryLine: ...
def case_diagnostics(case: Case, line: CatenaryLine) -> list[Diagnostic]: ...
def check_case(case: Case, strict: bool = False) -> list[Diagnostic]: ...
def view_snapshot_overrides(case: Case) -> list[Override]: ...
def run_case(
    case: Case,
    progress: Callable[[float], Any] | None = None,
    controllers: ControllersLike = None,
    strict: bool = False,
) -> CaseResult: ...

class Vary:
    key: str
    values: list[str]
    zip: bool
    def __init__(self, key: str, values: Iterable[Any], zip: bool = False) -> None: ...
    def __eq__(self, other: object) -> bool: ...

def parse_vary(text: str) -> Vary: ...
def sweep_grid(vary: Sequence[Vary]) -> list[list[tuple[str, str]]]: ...

class SweepPoint:
    overrides: list[Override]
    statistics: list[ContactStatistics]
    error: str
    def __init__(
        self,
        overrides: Sequence[Override] = ...,
        statistics: Sequence[ContactStatistics] = ...,
        error: str = "",
    ) -> None: ...
    def __eq__(self, other: object) -> bool: ...

def available_cpus() -> int: ...
def sweep(
    source: CaseSource,
    vary: Sequence[Vary],
    threads: int = 0,
    progress: Callable[[int, int], Any] | None = None,
) -> list[SweepPoint]: ...

# ---- report texts and files -------------------------------------------------------------------

class OutputFile:
    name: str
    content: str | bytes
    def __init__(self, name: str, content: str | bytes) -> None: ...

FormatsLike = str | Sequence[str]

def write_file_atomic(path: PathLike, content: str | bytes) -> None: ...
def write_output_files(dir: PathLike, files: Sequence[OutputFile]) -> None: ...
def run_output_files(case: Case, result: CaseResult, formats: FormatsLike = "csv") -> list[OutputFile]: ...
def assess_output_files(
    case: Case, result: CaseResult, assessment: Assessment, formats: FormatsLike = "csv"
) -> list[OutputFile]: ...
def sweep_output_files(
    source: CaseSource, vary: Sequence[Vary], points: Sequence[SweepPoint], formats: FormatsLike = "csv"
) -> list[OutputFile]: ...
def run_data_file(
    case: Case, result: CaseResult, format: str = "mat", assessment: Assessment | None = None
) -> bytes: ...
def sweep_data_file(
    source: CaseSource, vary: Sequence[Vary], points: Sequence[SweepPoint], format: str = "mat"
) -> bytes: ...
def statics_csv(result: CaseResult) -> str: ...
def filtered_contact_force(
    time: npt.ArrayLike, force: npt.ArrayLike, cutoff_hz: float = 20.0, filter_order: int = 4
) -> FloatArray: ...

class CompareTolerance:
    relative: float
    absolute: float
    relative_by_statistic: dict[str, float]
    absolute_by_statistic: dict[str, float]
    def __init__(
        self,
        relative: float = 0.0,
        absolute: float = 0.0,
        relative_by_statistic: Mapping[str, float] = ...,
        absolute_by_statistic: Mapping[str, float] = ...,
    ) -> None: ...

class ComparedStatistic:
    @property
    def name(self) -> str: ...
    @property
    def unit(self) -> str: ...
    @property
    def values(self) -> list[float]: ...
    @property
    def difference(self) -> list[float]: ...
    @property
    def relative_difference(self) -> list[float]: ...
    @property
    def allowed(self) -> float: ...
    @property
    def within(self) -> list[bool]: ...

class ComparedGroup:
    @property
    def name(self) -> str: ...
    @property
    def labels(self) -> list[str]: ...
    @property
    def statistics(self) -> list[ComparedStatistic]: ...

class ComparedFolder:
    @property
    def directory(self) -> os.PathLike[str]: ...
    @property
    def case_source(self) -> str: ...
    @property
    def overrides(self) -> list[str]: ...
    @property
    def pantosim_version(self) -> str: ...
    @property
    def assessed(self) -> bool: ...

class Comparison:
    @property
    def kind(self) -> str: ...
    @property
    def folders(self) -> list[ComparedFolder]: ...
    @property
    def groups(self) -> list[ComparedGroup]: ...
    @property
    def checked(self) -> bool: ...
    @property
    def tolerance(self) -> CompareTolerance: ...
    @property
    def num_exceeded(self) -> int: ...
    @property
    def passed(self) -> bool: ...
    def to_json(self) -> str: ...

def parse_compare_tolerance(relative: Sequence[str], absolute: Sequence[str] = ...) -> CompareTolerance: ...
def compared_statistics(kind: str = "run") -> list[tuple[str, str]]: ...
def compare_results(folders: Sequence[PathLike], tolerance: CompareTolerance | None = None) -> Comparison: ...
def comparison_json(comparison: Comparison) -> str: ...
def history_csv(result: SimulationResult) -> str: ...
def snapshots_csv(result: SimulationResult) -> str: ...
def modes_csv(modes: ModalBasis) -> str: ...
def mode_shapes_csv(model: CatenaryModel, modes: ModalBasis) -> str: ...
def sweep_csv(vary: Sequence[Vary], points: Sequence[SweepPoint]) -> str: ...
def summary_json(case: Case, result: CaseResult) -> str: ...
def modes_json(
    case: Case,
    modes: ModalBasis,
    refinements: Sequence[ModalBasis] = ...,
    diagnostics: Sequence[Diagnostic] = ...,
) -> str: ...
def sweep_json(source: CaseSource, vary: Sequence[Vary], points: Sequence[SweepPoint]) -> str: ...
def check_sweep(source: CaseSource, vary: Sequence[Vary]) -> None: ...
def run_stored_sweep(
    source: CaseSource,
    vary: Sequence[Vary],
    dir: PathLike,
    threads: int = 0,
    resume: bool = False,
    progress: Callable[[int, int], Any] | None = None,
    formats: FormatsLike = "csv",
) -> list[SweepPoint]: ...

# ---- assessment (pantosim assess) -----------------------------------------------------------------

class ForceExtremum:
    value: float
    time: float
    position: float

class Separation:
    start_time: float
    start_position: float
    duration: float
    duration_in_window: float
    arcing: bool

class StandardStatistics:
    window_start_time: float
    window_end_time: float
    window_start_position: float
    window_end_position: float
    num_samples: int
    static_uplift: float
    mean: float
    std: float
    statistical_max: float
    statistical_min: float
    max_filtered: ForceExtremum
    min_filtered: ForceExtremum
    mean_raw: float
    std_raw: float
    max_raw: ForceExtremum
    min_raw: ForceExtremum
    max_support_uplift: float
    loss_of_contact_percent: float
    separations: list[Separation]
    nq_percent: float

class Criterion:
    id: str
    name: str
    value: float
    lower: float
    upper: float
    unit: str
    grade: str
    passed: bool

class Verdict:
    target_mean_force: float
    mean_force_deviation: float
    criteria: list[Criterion]
    passed: bool

class PantographAssessment:
    name: str
    statistics: StandardStatistics
    verdict: Verdict

class Assessment:
    speed: float
    window: StatisticsWindow
    window_from_case: bool
    num_edge_spans: int
    pantographs: list[PantographAssessment]
    passed: bool
    diagnostics: list[Diagnostic]

def assess(
    case: Case,
    cutoff_hz: float = 20.0,
    filter_order: int = 4,
    arc_ms: float = 5.0,
    edge_spans: int = 1,
    force_tolerance_percent: float = 10.0,
    progress: Callable[[float], Any] | None = None,
    strict: bool = False,
) -> Assessment: ...
def assess_result(
    case: Case,
    result: CaseResult,
    cutoff_hz: float = 20.0,
    filter_order: int = 4,
    arc_ms: float = 5.0,
    edge_spans: int = 1,
    force_tolerance_percent: float = 10.0,
) -> Assessment: ...
def assessment_json(case: Case, assessment: Assessment) -> str: ...

# ---- lines as built (steady arms, stagger, irregularity, wear, stitches, overlaps), statics ----

class IrregularitySpec:
    """A deviation of a wire's surface height: a measured profile and/or a seeded random one with an RMS over a wavelength band."""

    wire: str
    """wire (default: the contact wire). Case-file key: wire."""
    positions: list[float]
    """measured profile: positions, m. Case-file key: positions_m."""
    offsets: list[float]
    """measured profile: height deviations, m. Case-file key: offsets_m."""
    rms: float
    """random profile: RMS over the line, m. Case-file key: rms_m."""
    min_wavelength: float
    """random profile: shortest wavelength, m. Case-file key: min_wavelength_m."""
    max_wavelength: float
    """random profile: longest wavelength, m. Case-file key: max_wavelength_m."""
    seed: int
    """random profile: seed. Case-file key: seed."""
    def __init__(self, *, wire: str = ..., positions: list[float] = ..., offsets: list[float] = ..., rms: float = ..., min_wavelength: float = ..., max_wavelength: float = ..., seed: int = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> IrregularitySpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class OverlapSpec:
    """Layout helper (FE): an overlap of two tension sections."""

    first_span: int
    """first span of the overlap (from 1). Case-file key: first_span."""
    spans: int
    """spans of the overlap, 1..3. Case-file key: spans."""
    rise: float
    """out-of-running height at the overlap's end, m. Case-file key: rise_m."""
    anchor_rise: float
    """out-of-running height at the anchor, m. Case-file key: anchor_rise_m."""
    anchor_distance: float
    """overlap end to anchor, m (0 = one span). Case-file key: anchor_distance_m."""
    def __init__(self, *, first_span: int = ..., spans: int = ..., rise: float = ..., anchor_rise: float = ..., anchor_distance: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> OverlapSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class StaggerSpec:
    """Lateral position of a wire (zig-zag) at its registrations, linear between."""

    wire: str
    """wire (default: the contact wire). Case-file key: wire."""
    offsets: list[float]
    """lateral offsets at successive points, repeated, m. Case-file key: offsets_m."""
    positions: list[float]
    """the points, m (default: every span boundary). Case-file key: positions_m."""
    def __init__(self, *, wire: str = ..., offsets: list[float] = ..., positions: list[float] = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> StaggerSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class SteadyArmSpec:
    """Steady arms holding a contact wire at the supports (FE): a hinged arm (stiffness from its geometry and pull-off force) or a vertical spring."""

    wire: str
    """wire held (default: the contact wire). Case-file key: wire."""
    placement: Placement
    """true: one at each interior span boundary. Case-file key: at_span_boundaries."""
    model: str
    """number per span, uniformly spaced: offset (i+1/2) span/n. Case-file key: per_span."""
    registration: str
    """offsets from the start of every span, m. Case-file key: span_offsets_m."""
    length: float
    """absolute positions from x = 0, m. Case-file key: positions_m."""
    mass: float
    """"arm" (hinged arm) or "spring" (vertical spring). Case-file key: model."""
    inertia: float
    """arm: "held" (wire held at design height) or "free". Case-file key: registration."""
    pull_off: float
    """arm length, hinge to clamp, m. Case-file key: length_m."""
    stiffness: float
    """arm mass (spring: point mass), kg. Case-file key: mass_kg."""
    def __init__(self, *, wire: str = ..., placement: Placement = ..., model: str = ..., registration: str = ..., length: float = ..., mass: float = ..., inertia: float = ..., pull_off: float = ..., stiffness: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> SteadyArmSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class StitchSpec:
    """Layout helper (FE): a stitch wire around each chosen support."""

    wire: str
    """wire the stitch wires hang from (the messenger). Case-file key: wire."""
    placement: Placement
    """true: one at each interior span boundary. Case-file key: at_span_boundaries."""
    length: float
    """number per span, uniformly spaced: offset (i+1/2) span/n. Case-file key: per_span."""
    tension: float
    """offsets from the start of every span, m. Case-file key: span_offsets_m."""
    linear_density: float
    """absolute positions from x = 0, m. Case-file key: positions_m."""
    bending_stiffness: float
    """stitch wire length, m. Case-file key: length_m."""
    def __init__(self, *, wire: str = ..., placement: Placement = ..., length: float = ..., tension: float = ..., linear_density: float = ..., bending_stiffness: float = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> StitchSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class WearSpec:
    """Wear of a wire (FE): the remaining fraction of its cross-section along it."""

    wire: str
    """wire (default: the contact wire). Case-file key: wire."""
    positions: list[float]
    """positions, m. Case-file key: positions_m."""
    remaining: list[float]
    """remaining fraction of the cross-section. Case-file key: remaining."""
    def __init__(self, *, wire: str = ..., positions: list[float] = ..., remaining: list[float] = ...) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], key: str = "") -> WearSpec: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def fields() -> list[dict[str, Any]]: ...
    def __eq__(self, other: object) -> bool: ...

class IrregularitySpecList(MutableSequence[IrregularitySpec]):
    """A list of IrregularitySpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[IrregularitySpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> IrregularitySpec: ...
    @overload
    def __getitem__(self, i: slice) -> IrregularitySpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: IrregularitySpec) -> None: ...

class OverlapSpecList(MutableSequence[OverlapSpec]):
    """A list of OverlapSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[OverlapSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> OverlapSpec: ...
    @overload
    def __getitem__(self, i: slice) -> OverlapSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: OverlapSpec) -> None: ...

class StaggerSpecList(MutableSequence[StaggerSpec]):
    """A list of StaggerSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[StaggerSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> StaggerSpec: ...
    @overload
    def __getitem__(self, i: slice) -> StaggerSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: StaggerSpec) -> None: ...

class SteadyArmSpecList(MutableSequence[SteadyArmSpec]):
    """A list of SteadyArmSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[SteadyArmSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> SteadyArmSpec: ...
    @overload
    def __getitem__(self, i: slice) -> SteadyArmSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: SteadyArmSpec) -> None: ...

class StitchSpecList(MutableSequence[StitchSpec]):
    """A list of StitchSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[StitchSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> StitchSpec: ...
    @overload
    def __getitem__(self, i: slice) -> StitchSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: StitchSpec) -> None: ...

class WearSpecList(MutableSequence[WearSpec]):
    """A list of WearSpec; edits act in place; a Python list or tuple converts to it."""
    def __init__(self, items: Iterable[WearSpec] = ...) -> None: ...
    @overload
    def __getitem__(self, i: int) -> WearSpec: ...
    @overload
    def __getitem__(self, i: slice) -> WearSpecList: ...
    def __getitem__(self, i: Any) -> Any: ...
    def __setitem__(self, i: Any, value: Any) -> None: ...
    def __delitem__(self, i: Any) -> None: ...
    def __len__(self) -> int: ...
    def insert(self, i: int, value: WearSpec) -> None: ...

class FeRegistrationStatics:
    """One steady arm at static equilibrium."""
    position: float
    reaction: float
    angle: float
    stiffness: float
    mass: float
    height: float

class LineStatics:
    """The static design of an FE line (pantosim statics)."""
    source: str
    catenary: str
    wires: list[str]
    contact_wires: list[str]
    droppers: list[StaticsDropper]
    registrations: list[StaticsRegistration]
    supports: list[StaticsSupport]
    sags: list[StaticsSag]
    node_wire: list[int]
    node_x: list[float]
    node_design: list[float]
    node_static: list[float]
    profile_error: float
    num_slack: int
    iterations: int

class SpreadStatistic:
    """One statistic's spread over the points of a group."""
    name: str
    mean: float
    std: float
    min: float
    p05: float
    median: float
    p95: float
    max: float

class StaticsDropper:
    """One dropper at static equilibrium."""
    position: float
    upper_wire: str
    lower_wire: str
    length: float
    unstretched_length: float
    force: float
    stiffness: float
    mass: float
    taut: bool

class StaticsRegistration:
    """One steady arm at static equilibrium."""
    position: float
    wire: str
    model: str
    held: bool
    reaction: float
    angle: float
    pull_off: float
    stiffness: float
    mass: float
    height: float

class StaticsSag:
    """A hung wire's sag over one span vs the cable formula."""
    wire: str
    span: int
    sag: float
    cable_sag: float
    load: float

class StaticsSupport:
    """One support spring."""
    position: float
    wire: str
    stiffness: float
    reaction: float

class StripLateral:
    """Where the contact ran across one strip (staggered line)."""
    name: str
    min: float
    max: float
    range: Any
    working_width: float
    within_width: bool
    outside_time: float
    edges: list[float]
    work: list[float]
    contact_time: list[float]

class SweepSpread:
    """The spread of every statistic of one pantograph over one swept key, for one combination of the other keys."""
    group: list[Override]
    pantograph: int
    num_points: int
    num_failed: int
    statistics: list[SpreadStatistic]

def case_statics(case: Case) -> LineStatics: ...
def compute_fe_modes_below(model: FeModel, statics: FeStatics, max_hz: float, max_modes: int = 1000) -> FeModes: ...
def expand_layout(spec: CatenarySpec) -> CatenarySpec: ...
def fe_mode_shapes_csv(model: FeModel, modes: FeModes) -> str: ...
def fe_modes_json(modes: FeModes) -> str: ...
def lateral_statistics(history: PantographHistory, speed: float, window: StatisticsWindow, bins: int = 20) -> list[StripLateral]: ...
def line_statics(line: CatenaryLine, source: str = '') -> LineStatics: ...
def spread_csv(vary: list[Vary], key: str, spreads: list[SweepSpread]) -> str: ...
def statics_json(statics: LineStatics) -> str: ...
def statics_output_files(statics: LineStatics) -> list[OutputFile]: ...
def sweep_spread(vary: list[Vary], points: list[SweepPoint], key: str) -> list[SweepSpread]: ...
