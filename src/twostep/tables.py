"""The documented tables of the workflow: path, meaning and columns (with their units), defined once.

Every table a stage writes or reads is registered here; :mod:`twostep.io` checks every table
against its entry when it is written and when it is read, and the README's tables of output
columns are generated from :data:`TABLES` (``tests/test_docs.py`` fails when they disagree).

A path ending in ``.csv.gz`` is a gzip-compressed CSV (``pandas.read_csv`` and
``pyarrow.csv.read_csv`` read it as it is): the long every-strip time histories. ``digits`` is the
number of significant digits written for the floating-point columns of the time histories
(relative rounding below 5e-11); the other tables are written at full precision (they read back bit
for bit). ``option`` names the ``output`` config key without which the table is not written.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Table:
    """One table: its path below the working directory, its meaning and its columns.

    ``columns`` maps each column name to its meaning; the unit is part of the name
    (``x_m``, ``a33_kg_m``) and repeated in brackets in the meaning.
    """

    path: str
    description: str
    columns: dict[str, str]
    #: columns that may be empty (a value the reference does not give); all others must be finite
    optional: frozenset = frozenset()
    #: significant digits of the floating-point columns, None for full precision
    digits: int | None = None
    #: the ``output`` config key that switches the table on, None if it is always written
    option: str | None = None


TABLES: dict[str, Table] = {}

#: Significant digits of the time-history tables.
HISTORY_DIGITS = 11


def _table(key: str, path: str, description: str, columns: dict[str, str], optional=(), digits=None, option=None) -> Table:
    TABLES[key] = Table(path, description, columns, frozenset(optional), digits, option)
    return TABLES[key]


# --------------------------------------------------------------------------- hull stage
_table(
    "sections",
    "results/hull/sections.csv",
    "One row per strip: the strip's position and its section at the design draught.",
    {
        "strip": "Strip number, 0 at the aft end [-]",
        "x_m": "Longitudinal position of the strip centre from the AP, positive forward [m]",
        "x_aft_m": "Aft boundary of the strip [m]",
        "x_fore_m": "Forward boundary of the strip [m]",
        "keel_z_m": "Height of the section's lowest point above the baseline [m]",
        "breadth_m": "Waterline breadth at the design draught [m]",
        "draught_m": "Local draught: design draught minus keel height, 0 if the keel is above the waterline [m]",
        "area_m2": "Submerged section area at the design draught [m^2]",
        "deck_breadth_m": "Breadth at the deck after the flare extension [m]",
    },
)
_table(
    "contours",
    "results/hull/contours.csv",
    "The section contour of every strip, from its keel up to the deck (half-breadth against "
    "height), for the conformal mapping and the impact added mass.",
    {
        "strip": "Strip number [-]",
        "x_m": "Longitudinal position of the strip centre from the AP [m]",
        "z_m": "Height above the baseline, increasing within a strip [m]",
        "half_breadth_m": "Half-breadth of the section at that height [m]",
        "extended": "1 where the point lies above the given offsets (flare extension rule), else 0 [-]",
    },
)
_table(
    "hydrostatics",
    "results/hull/hydrostatics.csv",
    "Hydrostatics of the strip model at the design draught (long format).",
    {
        "quantity": "Name of the quantity",
        "value": "Its value",
        "unit": "Its unit",
    },
)
_table(
    "mass",
    "results/hull/mass.csv",
    "Mass distribution of the hull girder, one row per strip.",
    {
        "strip": "Strip number [-]",
        "x_m": "Longitudinal position of the strip centre from the AP [m]",
        "mass_kg_m": "Structural and cargo mass per unit length [kg/m]",
    },
)
_table(
    "stiffness",
    "results/hull/stiffness.csv",
    "Hull-girder stiffness distribution, one row per strip.",
    {
        "strip": "Strip number [-]",
        "x_m": "Longitudinal position of the strip centre from the AP [m]",
        "ei_nm2": "Vertical bending stiffness E I [N m^2]",
        "shear_area_m2": "Effective vertical shear area (kappa A) [m^2]",
        "shear_modulus_pa": "Shear modulus G [Pa]",
    },
)

# --------------------------------------------------------------------------- hydro stage
# (tables of the hydro stage: sectional_coefficients, impact_added_mass)
_table(
    "sectional_coefficients",
    "results/hydro/sectional_coefficients.csv",
    "Heave added mass, damping and radiated-wave amplitude ratio of every strip over the frequency "
    "grid (Ursell-Tasai multipole method on the conformally mapped section, deep water); long "
    "format, one row per strip and frequency.",
    {
        "strip": "Strip number [-]",
        "x_m": "Longitudinal position of the strip centre from the AP [m]",
        "omega_rad_s": "Frequency of oscillation [rad/s]",
        "a33_kg_m": "Heave added mass per unit length [kg/m]",
        "b33_kg_m_s": "Heave damping per unit length [kg/(m s)]",
        "amplitude_ratio": "Radiated wave amplitude over heave amplitude [-]",
    },
)
_table(
    "impact_added_mass",
    "results/hydro/impact_added_mass.csv",
    "Infinite-frequency heave added mass of the part of every strip's section below an immersion "
    "d (free surface phi = 0 at that level), from the keel up to the deck, and its derivative, for "
    "momentum slamming.",
    {
        "strip": "Strip number [-]",
        "x_m": "Longitudinal position of the strip centre from the AP [m]",
        "draught_m": "Immersion d, measured from the strip's keel [m]",
        "breadth_m": "Waterline breadth of the section at that immersion [m]",
        "m_inf_kg_m": "Infinite-frequency added mass per unit length of the part below d [kg/m]",
        "dm_inf_dd_kg_m2": "Derivative of m_inf with respect to the immersion d, second-order differences (for "
        "the figures; the slamming stage uses the secants of m_inf at the intervals' midpoints) [kg/m^2]",
    },
)

# --------------------------------------------------------------------------- linear stage
# (tables of the transfer_functions and linear stages)
_table(
    "transfer_functions",
    "results/linear/transfer_functions.csv",
    "Linear strip-theory transfer functions in regular head waves at the configured speed (long "
    "format): per wavelength, quantity and position, the amplitude per unit wave amplitude and the "
    "phase. A quantity Q follows Q(t) = amplitude A cos(omega_e t + phase) in the wave "
    "zeta(x, t) = A cos(omega_e t + k x), i.e. the phase is referred to the wave crest at the AP. "
    "Heave up, pitch bow-down, relative motion r = s - zeta (positive when the hull rises "
    "relative to the water), bending moment hogging positive, shear force = net upward load on "
    "the part of the hull forward of the cut. Still-water loads excluded.",
    {
        "wavelength_over_length": "Wavelength over Lpp [-]; the grid plus every case wavelength exactly",
        "wavelength_m": "Wavelength [m]",
        "omega_rad_s": "Wave frequency [rad/s]",
        "encounter_omega_rad_s": "Encounter frequency omega + k U [rad/s]",
        "quantity": "heave (at the CG), pitch, relative_motion (FP, AP, every strip centre), "
        "vertical_acceleration (AP, SS5, FP), shear_force and bending_moment (every strip boundary, "
        "SS2, SS5, SS7.5)",
        "x_m": "Position of the quantity from the AP [m] (the CG for heave and pitch)",
        "amplitude": "Amplitude per unit wave amplitude, in the unit of the unit column",
        "unit": "Unit of amplitude: m/m, rad/m, m/s^2/m, N/m or N m/m",
        "phase_deg": "Phase lead over the wave crest at the AP [deg], in (-180, 180]",
    },
)
_table(
    "linear",
    "results/cases/{case}/linear.csv",
    "Regular-wave time histories of the linear step over linear.n_periods encounter periods, "
    "t = 0 where pitch crosses zero bow-up (pitch is positive bow-down, so pitch decreases "
    "through zero there). Heave up, relative motion r = s - zeta (positive when the hull rises "
    "relative to the water), VBM hogging positive, still-water moment excluded.",
    {
        "t_s": "Time [s]",
        "wave_fp_m": "Incident-wave elevation at the FP [m]",
        "wave_ss5_m": "Incident-wave elevation amidships (SS5) [m]",
        "wave_ap_m": "Incident-wave elevation at the AP [m]",
        "heave_m": "Heave of the CG, up [m]",
        "pitch_deg": "Pitch, bow-down positive [deg]",
        "relative_motion_fp_m": "Relative motion at the FP, hull up relative to the water [m]",
        "relative_motion_ap_m": "Relative motion at the AP [m]",
        "acceleration_fp_m_s2": "Vertical acceleration at the FP, up [m/s^2]",
        "acceleration_ss5_m_s2": "Vertical acceleration amidships [m/s^2]",
        "acceleration_ap_m_s2": "Vertical acceleration at the AP [m/s^2]",
        "vbm_ss2_knm": "Wave-frequency vertical bending moment at SS2 (0.2 L), hogging + [kN m]",
        "vbm_ss5_knm": "Wave-frequency vertical bending moment at SS5 (0.5 L) [kN m]",
        "vbm_ss75_knm": "Wave-frequency vertical bending moment at SS7.5 (0.75 L) [kN m]",
    },
    digits=HISTORY_DIGITS,
)
_table(
    "case",
    "results/cases/{case}/case.csv",
    "The wave case and its time axis (long format): wave, encounter frequency and period, the "
    "phase origin theta0 of the time histories and their time step and length. A complex "
    "amplitude Q of response.csv gives the history Q(t) = Re[Q A exp(i (omega_e t + theta0))] "
    "at t = k time_step_s, k = 0 .. n_samples - 1.",
    {
        "quantity": "wavelength_m, wave_height_m, wave_amplitude_m, wave_number_rad_m, omega_rad_s, "
        "encounter_omega_rad_s, encounter_period_s, phase_origin_rad, time_step_s, n_samples",
        "value": "Its value",
        "unit": "Its unit",
    },
)
_table(
    "response",
    "results/cases/{case}/response.csv",
    "Complex amplitudes per unit wave amplitude of the linear response of the case at the "
    "positions step 2 needs (long format): relative motion r and relative velocity Dr/Dt at "
    "every strip centre with x_m >= 0.5 L (the forebody range of the slamming stage), and the "
    "bending moment at every cut of the transfer functions (every strip boundary and SS2, SS5, "
    "SS7.5). Phases are referred to the wave crest at the AP, as "
    "in transfer_functions.csv; with case.csv they give the histories of linear.csv.",
    {
        "quantity": "relative_motion, relative_velocity or bending_moment",
        "strip": "Strip number of a strip-centre quantity, -1 at a cut [-]",
        "x_m": "Position from the AP [m]",
        "real": "Real part per unit wave amplitude, in the unit of the unit column",
        "imag": "Imaginary part per unit wave amplitude",
        "unit": "m/m, m/s/m or N m/m",
    },
)
_table(
    "relative_motion",
    "results/cases/{case}/relative_motion.csv.gz",
    "Relative motion and relative velocity of every strip with x_m >= 0.5 L (the forebody range "
    "of the slamming stage), on the time axis of linear.csv (long format; written with "
    "output.strip_histories, the slamming stage builds the same histories from response.csv).",
    {
        "t_s": "Time [s], as in linear.csv",
        "strip": "Strip number [-]",
        "x_m": "Strip centre from the AP [m]",
        "relative_motion_m": "Relative motion r = s - zeta, positive when the hull rises relative to the water [m]",
        "relative_velocity_m_s": "Substantial derivative Dr/Dt = dr/dt - U dr/dx (rate seen by the water "
        "passing the section); negative while the section enters the water [m/s]",
    },
    digits=HISTORY_DIGITS,
    option="strip_histories",
)
_table(
    "summary_linear",
    "results/cases/{case}/summary_linear.csv",
    "The Table 3 items of Watanabe & Guedes Soares (1999) as double amplitudes (maximum minus "
    "minimum over an encounter period) of the linear response; the superpose stage adds the "
    "two-step values in summary.csv.",
    {
        "item": "PITCH, RwFP, RwAP, VaFP, VaAP, VBM7.5, VBM5, VBM2",
        "linear": "Double amplitude of the linear (step 1) response, in the unit of the unit column",
        "unit": "deg, m, m/s^2 or kN m",
    },
)

# --------------------------------------------------------------------------- modes stage
# (tables of the modes stage: mode_frequencies, mode_shapes)
_table(
    "mode_frequencies",
    "results/modes/frequencies.csv",
    "Vertical modes of the hull girder (free-free beam): the rigid heave and pitch modes, then "
    "the 2-node, 3-node, ... elastic modes. Every mode is scaled to a unit upward deflection at "
    "the forward end of the hull (FP): the modal coordinate is the bow deflection [m].",
    {
        "mode": "Mode number: 0 heave, 1 pitch, 2 the 2-node mode, 3 the 3-node mode, ... [-]",
        "name": "Mode name: heave, pitch, 2-node, 3-node, ...",
        "dry_hz": "Natural frequency in vacuo (structural mass only), 0 for the rigid modes [Hz]",
        "wet_hz": "Natural frequency with the infinite-frequency added mass, 0 for the rigid modes [Hz]",
        "generalised_mass_kg": "Generalised mass of the wet mode, u^T M u with unit bow deflection [kg]",
        "generalised_stiffness_n_m": "Generalised stiffness of the wet mode, u^T K u = (2 pi wet_hz)^2 "
        "generalised_mass_kg, 0 for the rigid modes [N/m]",
    },
)
_table(
    "wet_mass",
    "results/modes/wet_mass.csv",
    "Mass per unit length of the wet hull girder, one row per strip: the structural mass and the "
    "infinite-frequency added mass at the still waterline times modes.added_mass_factor. The wet "
    "modes are computed with it, and the whipping force summation takes the inertia of this mass.",
    {
        "strip": "Strip number [-]",
        "x_m": "Longitudinal position of the strip centre from the AP [m]",
        "mass_kg_m": "Structural and cargo mass per unit length [kg/m]",
        "added_mass_kg_m": "Infinite-frequency heave added mass at the still waterline, times modes.added_mass_factor [kg/m]",
        "wet_mass_kg_m": "mass_kg_m + added_mass_kg_m [kg/m]",
    },
)
_table(
    "mode_shapes",
    "results/modes/shapes.csv",
    "Wet mode shapes at the FE nodes per unit modal coordinate (unit upward bow deflection). "
    "Deflection positive up; rotation positive bow-side up (w' without shear); bending moment "
    "hogging positive, M = -EI psi'; shear force V = dM/dx = kappa G A (w' - psi), the upward "
    "force of the hull forward of x on the hull aft of x. Rigid modes: zero moment and shear.",
    {
        "x_m": "FE node position from the AP, positive forward [m]",
        "mode": "Mode number, as in frequencies.csv [-]",
        "deflection_m": "Vertical deflection, positive up, per unit modal coordinate [m]",
        "rotation_rad": "Rotation of the cross-section psi, positive bow-side up, per unit modal coordinate [rad]",
        "bending_moment_nm": "Vertical bending moment, hogging positive, per unit modal coordinate [N m]",
        "shear_force_n": "Vertical shear force V = dM/dx, per unit modal coordinate [N]",
    },
)

# --------------------------------------------------------------------------- whipping stage
_table(
    "whipping",
    "results/cases/{case}/whipping.csv",
    "Whipping (slam-induced) vertical bending moment and shear force at SS2, SS5 and SS7.5 by "
    "modal superposition and force summation, on the time axis of linear.csv, in the state of "
    "whipping.initial_state (the two_step reading of summary.csv), the accelerations of the modes "
    "up to whipping.acceleration_cutoff_hz, and the response from rest to the first slam (the "
    "first_slam reading; the entries already under way at t = 0 belong to the cycle before the "
    "record and are left out). Hogging positive; shear = net upward load on the hull forward of "
    "the cut.",
    {
        "t_s": "Time [s], as in linear.csv",
        "vbm_ss2_knm": "Whipping VBM at SS2 (0.2 L) [kN m]",
        "vbm_ss5_knm": "Whipping VBM at SS5 (0.5 L) [kN m]",
        "vbm_ss75_knm": "Whipping VBM at SS7.5 (0.75 L) [kN m]",
        "shear_ss2_kn": "Whipping shear force at SS2 [kN]",
        "shear_ss5_kn": "Whipping shear force at SS5 [kN]",
        "shear_ss75_kn": "Whipping shear force at SS7.5 [kN]",
        "acceleration_ap_m_s2": "Vertical acceleration at the AP, up, of the rigid modes and of the elastic modes with a wet "
        "frequency at or below whipping.acceleration_cutoff_hz [m/s^2]",
        "acceleration_fp_m_s2": "Vertical acceleration at the FP, up, of the same modes [m/s^2]",
        "vbm_ss2_first_slam_knm": "Whipping VBM at SS2 from rest under the loads of the record without the entries under way at "
        "t = 0: the first-slam reading [kN m]",
        "vbm_ss5_first_slam_knm": "The same at SS5 [kN m]",
        "vbm_ss75_first_slam_knm": "The same at SS7.5 [kN m]",
        "acceleration_ap_first_slam_m_s2": "Acceleration at the AP of the first-slam response (modes as acceleration_ap_m_s2) [m/s^2]",
        "acceleration_fp_first_slam_m_s2": "Acceleration at the FP of the first-slam response [m/s^2]",
        "first_slam_window": "1 on the samples of the first-slam reading: one encounter period from the first sample with a "
        "load of the first-slam response (the last encounter period if there is none), else 0 [-]",
    },
    digits=HISTORY_DIGITS,
)
_table(
    "whipping_modes",
    "results/cases/{case}/whipping_modes.csv.gz",
    "Modal coordinates of the whipping response (long format; written with "
    "output.strip_histories); modes as in results/modes/frequencies.csv, each scaled to unit "
    "upward bow deflection.",
    {
        "t_s": "Time [s]",
        "mode": "Mode number (0 heave, 1 pitch, 2 the 2-node mode, ...) [-]",
        "coordinate_m": "Modal coordinate: the bow deflection of the mode [m]",
        "velocity_m_s": "Its rate [m/s]",
        "acceleration_m_s2": "Its second rate [m/s^2]",
        "modal_force_n": "Generalised slam force on the mode [N]",
    },
    digits=HISTORY_DIGITS,
    option="strip_histories",
)
_table(
    "whipping_sections",
    "results/cases/{case}/whipping_sections.csv.gz",
    "Whipping VBM and shear at every strip boundary (long format), for the envelope: over the "
    "last encounter period of the record (the steady cycle), over the whole record with "
    "output.strip_histories.",
    {
        "t_s": "Time [s]",
        "x_m": "Cut position from the AP [m]",
        "vbm_knm": "Whipping VBM, hogging positive [kN m]",
        "shear_kn": "Whipping shear force [kN]",
    },
    digits=HISTORY_DIGITS,
)

# --------------------------------------------------------------------------- superpose and benchmark stages
_table(
    "total",
    "results/cases/{case}/total.csv",
    "Vertical bending moment at SS2, SS5 and SS7.5: wave-frequency (step 1), whipping (step 2) "
    "and their sum, on the time axis of linear.csv. Hogging positive.",
    {
        "t_s": "Time [s]",
        "vbm_ss2_linear_knm": "Wave-frequency VBM at SS2 [kN m]",
        "vbm_ss2_whipping_knm": "Whipping VBM at SS2 [kN m]",
        "vbm_ss2_total_knm": "Total VBM at SS2 [kN m]",
        "vbm_ss5_linear_knm": "Wave-frequency VBM at SS5 [kN m]",
        "vbm_ss5_whipping_knm": "Whipping VBM at SS5 [kN m]",
        "vbm_ss5_total_knm": "Total VBM at SS5 [kN m]",
        "vbm_ss75_linear_knm": "Wave-frequency VBM at SS7.5 [kN m]",
        "vbm_ss75_whipping_knm": "Whipping VBM at SS7.5 [kN m]",
        "vbm_ss75_total_knm": "Total VBM at SS7.5 [kN m]",
    },
    digits=HISTORY_DIGITS,
)
_table(
    "summary",
    "results/cases/{case}/summary.csv",
    "The Table 3 items as double amplitudes over one encounter cycle, linear (step 1) and linear + "
    "whipping in two readings, and for every moment the largest hogging and the largest sagging "
    "value separately (items VBM5_hogging, VBM5_sagging, ..., positive magnitudes). two_step: the "
    "last encounter period of the record with the whipping state of whipping.initial_state "
    "(periodic: the steady state, with the ringing of all earlier slams); first_slam: the whipping "
    "from rest, read over the encounter period from the first slam load (the entries under way at "
    "t = 0 left out), the response to one cycle's slams alone. Pitch and relative motions are those "
    "of step 1 in every column; the accelerations add those of the rigid modes and of the elastic "
    "modes at or below whipping.acceleration_cutoff_hz.",
    {
        "item": "PITCH, RwFP, RwAP, VaFP, VaAP, VBM7.5, VBM5, VBM2, and VBM*_hogging, VBM*_sagging",
        "linear": "Value of the linear response [unit column]",
        "two_step": "Value of the two-step response, periodic (whipping.initial_state) [unit column]",
        "first_slam": "Value of the two-step response to the first slam(s) from rest [unit column]",
        "unit": "deg, m, m/s^2 or kN m",
        "valid": "ok, or 'failed: ' and the checks of validity.csv that fail and bear on the item",
    },
)
_table(
    "stiffness_scan",
    "results/cases/{case}/stiffness_scan.csv",
    "The midship VBM of the case with the hull-girder bending and shear stiffness times a factor "
    "(stiffness_scan), from the modes, slam loads and linear VBM of the run: every wet frequency "
    "scales with the square root of the factor, the mode shapes and generalised masses stay. "
    "Double amplitudes and peaks of linear + whipping as in summary.csv, in its two readings; "
    "factor 1 is the run's own stiffness (its summary.csv values).",
    {
        "factor": "Factor on EI and on the shear stiffness kappa G A [-]",
        "two_node_wet_hz": "Wet frequency of the 2-node mode at that stiffness [Hz]",
        "vbm5_knm": "VBM5 double amplitude, two_step reading [kN m]",
        "vbm5_hogging_knm": "Largest hogging VBM5, two_step reading [kN m]",
        "vbm5_sagging_knm": "Largest sagging VBM5 magnitude, two_step reading [kN m]",
        "vbm5_first_slam_knm": "VBM5 double amplitude, first_slam reading [kN m]",
        "vbm5_hogging_first_slam_knm": "Largest hogging VBM5, first_slam reading [kN m]",
        "vbm5_sagging_first_slam_knm": "Largest sagging VBM5 magnitude, first_slam reading [kN m]",
    },
)
_table(
    "envelope",
    "results/cases/{case}/envelope.csv",
    "Maximum hogging and sagging VBM along the hull over the last encounter period (the steady "
    "cycle), linear and total (as the study's Fig. 6). Both as positive magnitudes.",
    {
        "x_m": "Cut position from the AP (every strip boundary) [m]",
        "hogging_linear_knm": "Largest hogging moment of the linear response [kN m]",
        "sagging_linear_knm": "Largest sagging moment of the linear response [kN m]",
        "hogging_total_knm": "Largest hogging moment of the total (linear + whipping) [kN m]",
        "sagging_total_knm": "Largest sagging moment of the total [kN m]",
    },
)
_STUDY = {f"study_{p}": f"Study's program {p}: double amplitude, VBM converted to kN m [unit column]" for p in ("A", "B", "C", "D", "E", "F", "B*")}
_table(
    "table3",
    "results/benchmark/table3.csv",
    "Our values beside Table 3 of Watanabe & Guedes Soares (1999): one row for every configured case "
    "and Table 3 item, double amplitudes. A-E elastic-hull codes, F and B* rigid, Linear the "
    "study's linear strip method. The study's columns are filled only where the comparison applies "
    "(comparable = 1): the run is the study's ship at its speed (the embedded S175 hull, its main "
    "particulars, its trapezoidal mass distribution, Fn 0.25; see the README, \"Against the 1999 "
    "study\") and the study has the case; elsewhere they are empty and note says why. Empty also "
    "where the paper gives no value.",
    {
        "case": "Case id",
        "wavelength_over_length": "lambda/L [-]",
        "wavelength_over_height": "lambda/H [-]",
        "item": "PITCH, RwFP, RwAP, VaFP, VaAP, VBM7.5, VBM5, VBM2",
        "unit": "deg, m, m/s^2 or kN m",
        "ours_linear": "Our linear (step 1) double amplitude [unit]",
        "ours_two_step": "Our two-step (linear + whipping) double amplitude [unit]",
        **_STUDY,
        "study_Linear": "The study's linear strip method [unit]",
        "ratio_linear": "ours_linear / study_Linear [-]",
        "elastic_min": "Smallest of the elastic-hull programs A-E [unit]",
        "elastic_max": "Largest of the elastic-hull programs A-E [unit]",
        "two_step_vs_elastic": "below, within or above the A-E scatter: where ours_two_step falls (empty where not compared)",
        "vbm_unit_of_study": "For compared VBM rows: the unit the study's printed numbers were found to be in",
        "comparable": "1 if our values are compared with the study's on this row, else 0 [-]",
        "note": "Why the row is not compared (empty where it is): the run is not the study's ship and speed, or the study has no such case",
    },
    optional=[*_STUDY, "study_Linear", "ratio_linear", "elastic_min", "elastic_max"],
)
_table(
    "vbm_unit",
    "results/benchmark/vbm_unit.csv",
    "Which unit the study's printed VBM values are in, inferred from our linear VBM.",
    {
        "unit": "kN m or tf m",
        "knm_per_printed_unit": "Factor applied to the study's VBM values [kN m per printed unit]",
        "reason": "How it was decided",
    },
)

# --------------------------------------------------------------------------- slamming stage
_table(
    "slam_events",
    "results/cases/{case}/slam_events.csv",
    "Force pulses of the forebody strips (x >= slamming.forebody_from_x_over_l L), in time order. "
    "Immersion d = T(x) - r (keel below the water surface), immersion rate -Dr/Dt. In the bottom "
    "region (d < h_b) one force law acts at any entry speed: a bottom slam (kind bottom) is a pulse "
    "there that starts with the emerged keel re-entering faster than Ochi's threshold, every other "
    "pulse there is a bottom_entry (not a slam); a momentum impact: the pulses above the bottom "
    "region in one entry phase (immersion rate > 0). Forces per unit length, upward.",
    {
        "event": "Event number, in time order [-]",
        "strip": "Strip number [-]",
        "x_m": "Strip centre from the AP [m]",
        "kind": "bottom (a slam), bottom_entry or momentum",
        "t_s": "Event instant: start of the pulse (bottom, bottom_entry: the keel re-entry if there is one) or "
        "peak of the momentum force (momentum) [s]",
        "t_start_s": "Start of the force pulse [s]",
        "t_end_s": "End of the force pulse [s]",
        "entry_velocity_m_s": "Immersion rate Dd/Dt of the force law at the start of the pulse [m/s]",
        "threshold_rate_m_s": "Rate tested against Ochi's threshold at a keel re-entry, -dr/dt at the strip in the "
        "ship's frame (times the swell-up factor); empty where the pulse does not start with a re-entry [m/s]",
        "peak_force_kn_m": "Peak force of the pulse per unit length [kN/m]",
        "impulse_kn_s_m": "Time integral of the force over the pulse per unit length [kN s/m]",
        "deadrise_deg": "Deadrise of the strip's bottom model (the chord to h_b, at least slamming.min_deadrise_deg) [deg]",
        "time_above_deck_s": "Time the water stood above the deck of the strip (d above the deck immersion) "
        "from the start of this entry phase to the start of the next; green water, outside the method [s]",
        "complete": "1 if the entry phase lies wholly inside the time history, 0 if cut by its start or end [-]",
    },
    optional=["threshold_rate_m_s"],
)
_table(
    "slam_loads",
    "results/cases/{case}/slam_loads.csv.gz",
    "Impact force per unit length on the forebody strips on the time axis of linear.csv "
    "(long format, by time then strip), upward positive: one row for every strip and sample with a "
    "force, none where the strip carries no force (leaving the water, or dry). The two columns "
    "add up to the total impact load: at most one of them acts at a time, the bottom force below the "
    "bottom height h_b, the momentum force from there to the deck.",
    {
        "t_s": "Time [s], as in linear.csv",
        "strip": "Strip number [-]",
        "x_m": "Strip centre from the AP [m]",
        "f_bottom_kn_m": "Force in the bottom region (0 < d < h_b) during any entry: slamming.bottom_model, at most "
        "the deadrise bound [kN/m]",
        "f_momentum_kn_m": "Momentum-slamming force (dm_inf/dd)(Dd/Dt)^2 during entry, h_b <= d < deck [kN/m]",
    },
    digits=HISTORY_DIGITS,
)

# --------------------------------------------------------------------------- validity stage
_table(
    "validity",
    "results/cases/{case}/validity.csv",
    "Whether the case lies inside what the two-step method can describe (twostep.validity): one "
    "row per check, a measure of the case against its limit. The bow measures are taken at the FP "
    "(the relative motion of linear.csv, the draught and deck of the strip nearest the FP), the "
    "motions and moments over the last encounter period. A row without a limit is reported only "
    "and always holds.",
    {
        "check": "wave_steepness, keel_emergence_fp, keel_emergence_fp_time, deck_submergence_fp, "
        "deck_submergence_fp_time, rw_fp_vs_depth, vbm5_hogging_vs_iacs, vbm5_sagging_vs_iacs, "
        "deadrise_bound_events, deadrise_bound_share",
        "value": "The measure of the case, in the unit of the unit column; empty where the tables do not give it",
        "limit": "Its limit, same unit; empty for a row reported only",
        "unit": "-, m, s or kN m",
        "ok": "1 if the value is within the limit (or the row has none), 0 if the check fails [-]",
    },
    optional=["value", "limit"],
)

# --------------------------------------------------------------------------- summary stage
_table(
    "summary_all",
    "results/summary.csv",
    "One row per case, in config order: the run's results at a glance (results/summary.md shows the "
    "same as a table). RwFP and the midship VBM as in the case's summary.csv, the bottom slams per "
    "encounter cycle from its slam_events.csv, where the two-step VBM5 falls against the study's "
    "elastic-hull codes from results/benchmark/table3.csv, and whether every check of its "
    "validity.csv holds.",
    {
        "case": "Case id",
        "wavelength_over_length": "lambda/L [-]",
        "wavelength_over_height": "lambda/H [-]",
        "rwfp_m": "Relative motion at the FP, double amplitude (step 1) [m]",
        "vbm5_linear_knm": "Midship VBM, double amplitude, wave-frequency (step 1) [kN m]",
        "vbm5_two_step_knm": "Midship VBM, double amplitude, two-step (linear + whipping) [kN m]",
        "vbm5_hogging_knm": "Largest two-step hogging midship VBM over the steady cycle, positive [kN m]",
        "vbm5_sagging_knm": "Largest two-step sagging midship VBM over the steady cycle, positive [kN m]",
        "slams_per_cycle": "Bottom slam events (kind bottom, every strip that slams) per encounter cycle, counted "
        "over the cycles T_e <= t < (N - 1) T_e of the record (N = record length / T_e), which no cut entry "
        "phase reaches; empty with fewer than 3 cycles [-]",
        "two_step_vs_elastic": "below, within or above the study's A-E scatter: the two-step VBM5 (empty where not compared)",
        "valid": "1 if every check of the case's validity.csv holds, 0 if one fails, empty if it has none [-]",
        "note": "The checks that fail, comma-separated (empty: none)",
    },
    optional=["slams_per_cycle", "valid"],
)
_table(
    "validity_all",
    "results/validity.csv",
    "Every case's validity checks (results/cases/{case}/validity.csv) in one table, case by case in "
    "config order.",
    {
        "case": "Case id",
        "check": "Name of the check",
        "value": "The measure of the case [unit column]",
        "limit": "Its limit, empty for a measure that is reported only [unit column]",
        "unit": "Unit of value and limit",
        "ok": "1 if the check holds, 0 if it fails [-]",
    },
    optional=["value", "limit"],
)
_table(
    "summary_md",
    "results/summary.md",
    "Not a CSV: the Markdown table of results/summary.csv, at most 100 characters wide, which the "
    "workflow prints on the terminal when a run ends, with its legend and the failed validity checks "
    "below it. Moments in GN m (MN m, with MN m in the headers, when no midship VBM reaches 1 GN m); "
    "a value marked * is one that a failed check affects (the valid column of the case's "
    "summary.csv, where it has one).",
    {
        "case": "Case id",
        "RwFP m": "Relative motion at the FP, double amplitude [m]",
        "VBM5 GN m": "Midship VBM, double amplitude, wave-frequency (step 1) [GN m]",
        "2-step GN m": "Midship VBM, double amplitude, two-step [GN m]",
        "hog GN m": "Largest two-step hogging midship VBM [GN m]",
        "sag GN m": "Largest two-step sagging midship VBM, positive [GN m]",
        "slams": "Bottom slams per encounter cycle, as slams_per_cycle of summary.csv [-]",
        "vs A-E": "below, within or above the study's elastic-hull codes A-E, - where not compared",
        "valid": "ok, no (a check fails: listed below the table) or - (no validity table)",
    },
)
_table(
    "summary_html",
    "results/summary.html",
    "Not a CSV: the tables of results/summary.csv (as in summary.md), results/validity.csv and "
    "results/benchmark/table3.csv as one HTML page for the HTML report (snakemake --report), numbers "
    "to 4 significant digits, failed checks in red.",
    {
        "Summary of the run": "The table of summary.md, with its legend",
        "Validity checks": "The rows of results/validity.csv",
        "Table 3": "The rows of results/benchmark/table3.csv",
    },
)

# --------------------------------------------------------------------------- ensemble stage
_table(
    "ensemble_variants",
    "results/ensemble/variants.csv",
    "Every variant's Table 3 items (its summary.csv) in one table: the base run (variant base, "
    "results/cases/{case}/summary.csv) first, then every method variant of the config's variants "
    "(results/variants/{variant}/cases/{case}/summary.csv, the base's where the variant does not "
    "recompute the summary). Rows by variant, case and item.",
    {
        "variant": "Name of the variant (base: the run's own method choices)",
        "case": "Case id",
        "item": "PITCH, RwFP, RwAP, VaFP, VaAP, VBM7.5, VBM5, VBM2, and VBM*_hogging, VBM*_sagging",
        "linear": "Value of the linear response (step 1) [unit column]",
        "two_step": "Value of the two-step response, periodic reading [unit column]",
        "first_slam": "Value of the two-step response to the first slam(s) from rest, empty where the variant's "
        "summary has none [unit column]",
        "unit": "deg, m, m/s^2 or kN m",
    },
    optional=["first_slam"],
)
_table(
    "ensemble_spread",
    "results/ensemble/spread.csv",
    "The model-uncertainty band of every case and item: the two-step value (periodic reading) of the "
    "base run and its smallest, median and largest value over every variant, the base included (the "
    "base alone: min = median = max = base), beside the band of the 1999 study's elastic-hull "
    "programs A-E where the run compares with the study (the rows of table3.csv with comparable = 1).",
    {
        "case": "Case id",
        "wavelength_over_length": "lambda/L [-]",
        "wavelength_over_height": "lambda/H [-]",
        "item": "PITCH, RwFP, RwAP, VaFP, VaAP, VBM7.5, VBM5, VBM2, and VBM*_hogging, VBM*_sagging",
        "unit": "deg, m, m/s^2 or kN m",
        "base": "Two-step value of the base run [unit column]",
        "min": "Smallest two-step value over the variants [unit column]",
        "median": "Median two-step value over the variants (an even number: the mean of the middle two) [unit column]",
        "max": "Largest two-step value over the variants [unit column]",
        "n_variants": "Number of variants, the base included [-]",
        "study_min": "Smallest value of the study's programs A-E (elastic_min of table3.csv), empty where not "
        "compared [unit column]",
        "study_max": "Largest value of the study's programs A-E (elastic_max of table3.csv), empty where not "
        "compared [unit column]",
    },
    optional=["study_min", "study_max"],
)
_table(
    "ensemble_envelopes",
    "results/ensemble/envelopes.csv",
    "The band of the total (linear + whipping) hogging and sagging envelope along the hull over the "
    "variants (their envelope.csv), the base included, at the base run's cuts (a variant cut elsewhere "
    "is interpolated linearly). Positive magnitudes.",
    {
        "case": "Case id",
        "x_m": "Cut position from the AP (the base run's strip boundaries) [m]",
        "hogging_base_knm": "Largest hogging moment of the base run [kN m]",
        "hogging_min_knm": "Smallest of the variants' largest hogging moments [kN m]",
        "hogging_max_knm": "Largest of the variants' largest hogging moments [kN m]",
        "sagging_base_knm": "Largest sagging moment of the base run [kN m]",
        "sagging_min_knm": "Smallest of the variants' largest sagging moments [kN m]",
        "sagging_max_knm": "Largest of the variants' largest sagging moments [kN m]",
    },
)


# --------------------------------------------------------------------------- irregular seas
_table(
    "sea_slam_events",
    "results/seastates/{realization}/slam_events.csv",
    "The force pulses of the forebody strips in one realization of a sea state (the columns of a "
    "wave case's slam_events.csv, the same physics on the long irregular record).",
    dict(TABLES["slam_events"].columns),
    optional=["threshold_rate_m_s"],
)
_table(
    "sea_responses",
    "results/seastates/{realization}/responses.csv",
    "The linear and two-step records of one realization, per Table 3 item: sample mean and standard "
    "deviation of the linear record, and the largest values; for the moments the two-step ones "
    "(linear + whipping) too. Hogging and sagging as positive magnitudes (the largest value and minus "
    "the smallest; for the motions and accelerations the largest up and down).",
    {
        "item": "Table 3 item (PITCH, RwFP, RwAP, VaFP, VaAP, VBM7.5, VBM5, VBM2)",
        "unit": "deg, m, m/s^2 or kN m",
        "mean_linear": "Sample mean of the linear record [unit column]",
        "std_linear": "Sample standard deviation of the linear record [unit column]",
        "max_linear_hog": "Largest value of the linear record [unit column]",
        "max_linear_sag": "Minus the smallest value of the linear record [unit column]",
        "max_two_step_hog": "Largest value of the two-step record (moments only) [unit column]",
        "max_two_step_sag": "Minus the smallest value of the two-step record (moments only) [unit column]",
        "duration_s": "Length of the record [s]",
    },
    optional=["max_two_step_hog", "max_two_step_sag"],
)
_table(
    "sea_cycle_peaks",
    "results/seastates/{realization}/peaks.csv",
    "The vertical bending moment's peaks of one realization, one row per moment and wave cycle: the "
    "linear record split at its zero up-crossings, and in each whole cycle the largest hogging and "
    "sagging of the linear and of the two-step record (linear + whipping) over the same samples.",
    {
        "item": "VBM7.5, VBM5 or VBM2",
        "cycle": "Cycle number in the record, from 0 [-]",
        "t_start_s": "Zero up-crossing of the linear moment that starts the cycle [s]",
        "t_end_s": "The next one, which ends it [s]",
        "linear_hog_knm": "Largest linear moment in the cycle [kN m]",
        "linear_sag_knm": "Minus the smallest linear moment in the cycle [kN m]",
        "two_step_hog_knm": "Largest two-step moment in the cycle [kN m]",
        "two_step_sag_knm": "Minus the smallest two-step moment in the cycle [kN m]",
    },
)
_table(
    "sea_history",
    "results/seastates/{realization}/largest_slam.csv",
    "A stretch of one realization around the bottom slam with the largest peak force (or, with no "
    "bottom slam, around the largest two-step VBM5), for the time-history figure.",
    {
        "t_s": "Time in the record [s]",
        "wave_fp_m": "Wave elevation at the FP [m]",
        "relative_motion_fp_m": "Relative motion at the FP, positive when the hull rises [m]",
        "slam_force_kn": "Slam force (bottom and momentum) on the forebody, upward [kN]",
        "vbm5_linear_knm": "Linear vertical bending moment at midship, hogging + [kN m]",
        "vbm5_whipping_knm": "Whipping moment at midship [kN m]",
        "vbm5_two_step_knm": "Linear + whipping moment at midship [kN m]",
    },
)
_table(
    "sea_state",
    "results/seastates/{sea_state}/sea_state.csv",
    "The sea state and its spectral model (long format): the spectrum's parameters, the frequency band "
    "of the transfer functions it is truncated to, the share of the wave variance in that band, and the "
    "realizations' time axis.",
    {
        "quantity": "hs_m, tp_s, gamma, speed_m_s, omega_min_rad_s, omega_max_rad_s, encounter_omega_min_rad_s, "
        "encounter_omega_max_rad_s, wave_variance_m2, wave_variance_in_band_m2, variance_fraction_in_band, "
        "hs_in_band_m, wave_tz_s, n_components, time_step_s, duration_s, realizations, seed",
        "value": "Its value",
        "unit": "Its unit",
    },
)
_table(
    "sea_statistics",
    "results/seastates/{sea_state}/statistics.csv",
    "Short-term statistics of a sea state per Table 3 item: the spectral moments of the linear response "
    "over the encounter frequency, with the Rayleigh expectations they give, beside the realizations' "
    "sample values; for the moments the largest linear and two-step hogging and sagging over the "
    "realizations and their ratio, the whipping factor.",
    {
        "item": "Table 3 item",
        "unit": "deg, m, m/s^2 or kN m",
        "m0": "Zeroth spectral moment of the linear response over the encounter frequency, int S(omega_e) d omega_e "
        "[unit^2]",
        "m2": "Second spectral moment, int omega_e^2 S d omega_e [unit^2 rad^2/s^2]",
        "m4": "Fourth spectral moment, int omega_e^4 S d omega_e [unit^2 rad^4/s^4]",
        "significant_amplitude": "Significant amplitude 2 sqrt(m0) [unit column]",
        "tz_s": "Mean zero up-crossing period 2 pi sqrt(m0/m2) [s]",
        "expected_max_linear": "Expected largest maximum of the linear response in one realization's duration, "
        "Rayleigh-distributed peaks [unit column]",
        "sim_std_linear": "Standard deviation of the linear records, all realizations pooled [unit column]",
        "sim_std_error": "Relative standard error of sim_std_linear expected from the spectrum and the records' "
        "total length [-]",
        "max_linear_hog": "Largest linear value over the realizations [unit column]",
        "max_linear_sag": "Largest minus the smallest linear value over the realizations [unit column]",
        "max_two_step_hog": "Largest two-step value over the realizations (moments only) [unit column]",
        "max_two_step_sag": "Largest sagging two-step value over the realizations (moments only) [unit column]",
        "whipping_factor_hog": "max_two_step_hog / max_linear_hog [-]",
        "whipping_factor_sag": "max_two_step_sag / max_linear_sag [-]",
    },
    optional=["max_two_step_hog", "max_two_step_sag", "whipping_factor_hog", "whipping_factor_sag"],
)
_table(
    "sea_slam_rates",
    "results/seastates/{sea_state}/slam_rates.csv",
    "Bottom slams per hour at every forebody strip: counted in the realizations (bottom events of "
    "slam_events.csv) and from Ochi's closed form with the same linear spectra, the keel's emergence "
    "(relative motion above the local draught) followed by a re-entry faster than the threshold.",
    {
        "strip": "Strip number [-]",
        "x_m": "Strip centre from the AP [m]",
        "draught_m": "Local draught of the strip [m]",
        "sigma_r_m": "Standard deviation of the relative motion (times the swell-up factor) [m]",
        "sigma_r_dot_m_s": "Standard deviation of its rate in the ship's frame (times the swell-up factor) [m/s]",
        "threshold_velocity_m_s": "Ochi's threshold velocity [m/s]",
        "slams": "Bottom slams counted in all realizations [-]",
        "slams_per_hour_simulated": "slams over the realizations' total length [1/h]",
        "standard_error_per_hour": "Standard error of slams_per_hour_simulated, the count taken as Poisson [1/h]",
        "slams_per_hour_ochi": "Ochi's rate (1/2 pi) sqrt(m2/m0) exp(-T^2/(2 m0) - v^2/(2 m2)) [1/h]",
    },
)
_table(
    "sea_peaks",
    "results/seastates/{sea_state}/peaks.csv",
    "Every realization's VBM peaks per wave cycle (the peaks.csv of each realization, with its "
    "number), for the exceedance figure.",
    {"realization": "Realization number, from 1 [-]", **TABLES["sea_cycle_peaks"].columns},
)
