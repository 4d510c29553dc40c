"""Hull-girder modal model: the ship as a free–free non-uniform beam.

The flexible hull of step 2 (whipping). The hull girder is a free–free beam over the hull
extent (the aft end of the first strip to the forward end of the last), divided into
``n_elements`` equal finite elements. Each element is the two-node Timoshenko element with
interdependent interpolation (shear deformation and rotary inertia), which is exact in
statics for a uniform element; the Euler–Bernoulli element is its limit Φ = 0 without
rotary inertia.

The distributions come per strip (piecewise constant over ``[x_aft_m, x_fore_m]``):

* mass and rotary inertia are integrated exactly onto the elements with the element's own
  shape functions, strip piece by strip piece (4-point Gauss on every overlap interval is
  exact for these polynomials), so that the total mass, its first and second moments and
  the total rotary inertia of the FE model are those of the strips to rounding;
* the bending stiffness EI and shear stiffness κGA of an element are the overlap-weighted
  harmonic means of the strip values (compliances add along the girder: exact for a
  constant bending moment or shear force over the element).

Dry modes use the structural mass; wet modes add the sectional infinite-frequency added mass
m∞ at the still waterline times ``added_mass_factor`` (:func:`wet_mass`; the schema's default 1:
the 1999 study gives no 3-D reduction, and 1 is the strip-theory value, an upper bound of the
added mass). Rotary inertia is structural only, m (k D)² with k =
``section_gyradius_over_depth``; the added mass gets none (see :func:`hull_modes`).

Conventions (all SI): x from the AP, positive forward; deflection w positive up; section
rotation ψ positive when the bow side rises (ψ = w' without shear); bending moment hogging
positive, M = −EI ψ' (−EI w'' for Euler–Bernoulli); shear force V = dM/dx = κGA (w' − ψ),
the upward force that the part of the hull forward of x exerts on the part aft of x.
Every mode, rigid or elastic, is scaled to a unit upward deflection at the forward end of
the hull (the FP): the modal coordinate is the bow deflection [m].

Pure numpy: the tables are read and written by the modes stage (:mod:`twostep.stages.modes`);
the damping of the modes is the whipping stage's (:func:`twostep.whipping.damping_ratio`).

References
----------
.. [1] Przemieniecki, J.S., 1968. Theory of Matrix Structural Analysis. McGraw-Hill, §5.6
   (stiffness matrix of the beam element with shear deformation).
.. [2] Friedman, Z., Kosmatka, J.B., 1993. An improved two-node Timoshenko beam finite
   element. Computers & Structures 47(3), 473-481. doi:10.1016/0045-7949(93)90243-7
.. [3] Han, S.M., Benaroya, H., Wei, T., 1999. Dynamics of transversely vibrating beams
   using four engineering theories. J. Sound Vib. 225(5), 935-988.
   doi:10.1006/jsvi.1999.2257
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from twostep.strips import Strips
from twostep.timoshenko import (
    assemble,
    element_mass,
    element_stiffness,
    element_stiffness_properties,
    shear_parameter,
)

#: Beam theories of ``modes.beam``.
THEORIES = ("timoshenko", "euler_bernoulli")

#: Keys of the ``modes`` config section that :func:`hull_modes` reads (the schema gives their defaults).
MODES_KEYS = ("beam", "n_elements", "n_elastic_modes", "added_mass_factor", "section_gyradius_over_depth")

#: Largest |eigenvalue| the two rigid modes may have, as a fraction of the first elastic one [-].
#: Exactly 0 in exact arithmetic, they come out as roundoff, of order eps ||K|| ||M^-1||: 0.75e-6 to
#: 1.5e-6 of the first elastic eigenvalue for the uniform Timoshenko beam without rotary inertia of
#: tests/test_beam.py (the worst-conditioned mass matrix there) with numpy 1.23-2.4 and scipy
#: 1.9-1.17, which a bound of 1e-6 failed by chance; a beam that is not free-free has its lowest
#: eigenvalue of the order of the first elastic one, four orders above this bound.
RIGID_EIGENVALUE_TOLERANCE = 1e-4

# --------------------------------------------------------------------------- modes
@dataclass(frozen=True)
class Modes:
    """Free–free modes of a beam, each scaled to unit upward deflection at the forward end.

    Attributes
    ----------
    node_x_m : ndarray, shape (N,)
        FE node positions [m].
    omega_rad_s : ndarray, shape (n,)
        Natural circular frequencies, 0 for the two rigid modes [rad/s].
    deflection_m, rotation_rad, bending_moment_nm, shear_force_n : ndarray, shape (n, N)
        Mode shapes per unit modal coordinate (bow deflection in metres): w [m], ψ [rad],
        hogging moment [N m], shear force [N].
    generalised_mass_kg, generalised_stiffness_n_m : ndarray, shape (n,)
        uᵀMu [kg] and uᵀKu [N/m] of each mode.
    centre_of_mass_m : float
        x of the centre of the beam's mass: the axis of the pitch mode [m].
    node_counts : ndarray, shape (n,)
        Sign changes of the deflection along the hull (the nodes of the mode) [-].
    """

    node_x_m: np.ndarray
    omega_rad_s: np.ndarray
    deflection_m: np.ndarray
    rotation_rad: np.ndarray
    bending_moment_nm: np.ndarray
    shear_force_n: np.ndarray
    generalised_mass_kg: np.ndarray
    generalised_stiffness_n_m: np.ndarray
    centre_of_mass_m: float
    node_counts: np.ndarray

    @property
    def frequency_hz(self) -> np.ndarray:
        """Natural frequencies [Hz]."""
        return self.omega_rad_s / (2.0 * math.pi)


def _check_strips(edges_m, **fields):
    edges = np.asarray(edges_m, float)
    if edges.ndim != 1 or len(edges) < 2 or not np.all(np.isfinite(edges)):
        raise ValueError(f"edges_m: expected at least 2 finite strip boundaries, got {edges_m!r}")
    if np.any(np.diff(edges) <= 0.0):
        i = int(np.argmax(np.diff(edges) <= 0.0))
        raise ValueError(
            f"edges_m: expected increasing strip boundaries, got {edges[i]!r} then {edges[i + 1]!r} at strip {i}"
        )
    out = {}
    for name, (values, allow_zero) in fields.items():
        v = np.broadcast_to(np.asarray(values, float), (len(edges) - 1,)).copy()
        bad = np.isnan(v) | (v < 0.0) | ((v == 0.0) & (not allow_zero))
        if name != "kga_n":
            bad |= ~np.isfinite(v)
        if bad.any():
            i = int(np.argmax(bad))
            need = ">= 0" if allow_zero else "> 0"
            raise ValueError(f"{name}[{i}] = {float(v[i])!r}: expected a finite value {need}")
        out[name] = v
    return edges, out


def _checked_inputs(edges_m, mass_kg_m, ei_nm2, kga_n, rotary_kg_m, n_elements, n_elastic_modes, theory):
    """The inputs of :func:`free_free_modes` checked: n_elements, modes kept, strip edges, strip fields."""
    if theory not in THEORIES:
        raise ValueError(f"theory = {theory!r}: expected one of {', '.join(THEORIES)}")
    if int(n_elements) != n_elements or n_elements < 1:
        raise ValueError(f"n_elements = {n_elements!r}: expected an integer >= 1")
    if int(n_elastic_modes) != n_elastic_modes or n_elastic_modes < 1:
        raise ValueError(f"n_elastic_modes = {n_elastic_modes!r}: expected an integer >= 1")
    n_elements, n_elastic_modes = int(n_elements), int(n_elastic_modes)
    n_keep = n_elastic_modes + 2
    if n_keep > 2 * (n_elements + 1):
        raise ValueError(
            f"n_elastic_modes = {n_elastic_modes}: expected at most {2 * n_elements} for {n_elements} elements"
        )
    edges, f = _check_strips(
        edges_m,
        mass_kg_m=(mass_kg_m, True),
        ei_nm2=(ei_nm2, False),
        kga_n=(kga_n, False),
        rotary_kg_m=(rotary_kg_m, True),
    )
    if not np.any(f["mass_kg_m"] > 0.0):
        raise ValueError("mass_kg_m: expected a positive mass on at least one strip")
    return n_elements, n_keep, edges, f


def _element_matrices(edges, f, n_elements, theory):
    """Nodes, element stiffness and element mass matrices of the equal-element mesh over ``edges``."""
    x = np.linspace(edges[0], edges[-1], n_elements + 1)
    length = np.diff(x)
    ei_e, kga_e = element_stiffness_properties(x, edges, f["ei_nm2"], f["kga_n"])
    if theory == "euler_bernoulli":
        kga_e = np.full_like(kga_e, np.inf)
        rotary = np.zeros_like(f["rotary_kg_m"])
    else:
        rotary = f["rotary_kg_m"]
    phi = shear_parameter(length, ei_e, kga_e)
    ke = element_stiffness(length, ei_e, kga_e)
    me = element_mass(x, phi, edges, f["mass_kg_m"], rotary)
    return x, ke, me


def _eigenmodes(k, m, n_keep):
    """The ``n_keep`` lowest eigenpairs of K u = ω² M u, the two rigid eigenvalues set to 0."""
    lam, vec = scipy.linalg.eigh(k, m, subset_by_index=[0, n_keep - 1])
    if not (abs(lam[0]) < RIGID_EIGENVALUE_TOLERANCE * lam[2] and abs(lam[1]) < RIGID_EIGENVALUE_TOLERANCE * lam[2]):
        raise RuntimeError(f"expected two zero-frequency rigid modes, got eigenvalues {lam[:3]!r} [rad^2/s^2]")
    lam[:2] = 0.0
    return lam, vec


def _rigid_and_scaled(vec, x, m, n_keep):
    """Exact rigid modes in columns 0 (heave) and 1 (pitch about x_G), the elastic modes scaled to w = 1 at the FP.

    Returns the centre of mass x_G [m] and the new eigenvector matrix.
    """
    n_dof = 2 * len(x)
    heave = np.zeros(n_dof)
    heave[0::2] = 1.0
    lin = np.zeros(n_dof)
    lin[0::2] = x
    lin[1::2] = 1.0
    x_g = float(lin @ m @ heave / (heave @ m @ heave))
    pitch = np.zeros(n_dof)
    arm = x[-1] - x_g
    pitch[0::2] = (x - x_g) / arm
    pitch[1::2] = 1.0 / arm
    vec = vec.copy()
    vec[:, 0] = heave
    vec[:, 1] = pitch
    for r in range(2, n_keep):
        w = vec[0::2, r]
        if abs(w[-1]) < 1e-6 * np.max(np.abs(w)):
            raise RuntimeError(f"elastic mode {r} has no deflection at the forward end; cannot scale it there")
        vec[:, r] /= w[-1]
    return x_g, vec


def _internal_forces(ke, me, vec, lam, n_nodes):
    """Nodal hogging moment and shear force of every mode from the element end forces (K_e − ω² M_e) u_e.

    Returns moment [N m] and shear [N], each (n_nodes, modes), zero for the two rigid modes.
    """
    n_elements, n_keep = ke.shape[0], vec.shape[1]
    idx = 2 * np.arange(n_elements)[:, None] + np.arange(4)[None, :]
    ue = vec[idx, :]  # (n_el, 4, modes)
    fe = np.einsum("eab,ebr->ear", ke, ue) - lam[None, None, :] * np.einsum("eab,ebr->ear", me, ue)
    mom = np.zeros((n_nodes, n_keep))
    shear = np.zeros((n_nodes, n_keep))
    cnt = np.zeros(n_nodes)
    mom[:-1] += fe[:, 1, :]
    shear[:-1] += -fe[:, 0, :]
    mom[1:] += -fe[:, 3, :]
    shear[1:] += fe[:, 2, :]
    cnt[:-1] += 1
    cnt[1:] += 1
    mom /= cnt[:, None]
    shear /= cnt[:, None]
    mom[:, :2] = 0.0
    shear[:, :2] = 0.0
    return mom, shear


def free_free_modes(
    edges_m,
    mass_kg_m,
    ei_nm2,
    kga_n=np.inf,
    *,
    rotary_kg_m=0.0,
    n_elements: int = 60,
    n_elastic_modes: int = 5,
    theory: str = "timoshenko",
) -> Modes:
    """Rigid and elastic vertical modes of a free–free non-uniform beam.

    Parameters
    ----------
    edges_m : array_like, shape (s+1,)
        Boundaries of the strips over which the distributions are constant; the beam spans
        ``edges_m[0]`` to ``edges_m[-1]`` [m].
    mass_kg_m : array_like, shape (s,)
        Mass per unit length (structure, cargo and, for wet modes, added mass) [kg/m].
    ei_nm2 : array_like, shape (s,)
        Bending stiffness EI [N m^2].
    kga_n : array_like, shape (s,)
        Shear stiffness κGA [N]; ignored for Euler–Bernoulli; ``inf`` means no shear
        deformation.
    rotary_kg_m : array_like, shape (s,)
        Rotary inertia per unit length J [kg m]; ignored for Euler–Bernoulli.
    n_elements : int
        Number of equal elements [-].
    n_elastic_modes : int
        Elastic modes kept after the two rigid modes [-].
    theory : {"timoshenko", "euler_bernoulli"}
        Beam theory.

    Returns
    -------
    Modes
        Heave, pitch (about the centre of mass) and the elastic modes in order of frequency.

    Notes
    -----
    The generalised eigenproblem K u = ω² M u is solved by :func:`scipy.linalg.eigh`. The
    two zero-frequency eigenvectors are replaced by the exact rigid modes, heave (w = 1,
    ψ = 0) and pitch (w = (x − x_G)/(x_FP − x_G), ψ = w'), which are mass-orthogonal to each
    other because x_G is the centre of the mass, and lie in the null space of K because
    the element reproduces rigid motion exactly.

    Internal forces are the element end forces f_e = (K_e − ω² M_e) u_e (the consistent
    nodal forces including inertia, continuous between elements by nodal equilibrium and
    zero at the free ends): M_hog = f_ψ1 and V = −f_w1 at an element's aft node,
    M_hog = −f_ψ2 and V = f_w2 at its forward node, averaged at interior nodes. They are
    the FE values of M = −EI ψ' and V = κGA (w' − ψ).
    """
    n_elements, n_keep, edges, f = _checked_inputs(
        edges_m, mass_kg_m, ei_nm2, kga_n, rotary_kg_m, n_elements, n_elastic_modes, theory
    )
    x, ke, me = _element_matrices(edges, f, n_elements, theory)
    k, m = assemble(ke), assemble(me)
    lam, vec = _eigenmodes(k, m, n_keep)
    x_g, vec = _rigid_and_scaled(vec, x, m, n_keep)
    gk = np.einsum("ir,ij,jr->r", vec, k, vec)
    gk[:2] = 0.0
    mom, shear = _internal_forces(ke, me, vec, lam, len(x))
    w_all = vec[0::2, :].T
    return Modes(
        node_x_m=x,
        omega_rad_s=np.sqrt(lam),
        deflection_m=w_all,
        rotation_rad=vec[1::2, :].T,
        bending_moment_nm=mom.T,
        shear_force_n=shear.T,
        generalised_mass_kg=np.einsum("ir,ij,jr->r", vec, m, vec),
        generalised_stiffness_n_m=gk,
        centre_of_mass_m=x_g,
        node_counts=np.array([_sign_changes(w) for w in w_all]),
    )


def _sign_changes(w):
    s = np.sign(w[np.abs(w) > 1e-9 * np.max(np.abs(w))])
    return int(np.sum(s[1:] != s[:-1]))


def mode_names(n_elastic_modes: int) -> list[str]:
    """``heave``, ``pitch``, ``2-node``, ``3-node``, … for the modes 0, 1, 2, …"""
    return ["heave", "pitch"] + [f"{k}-node" for k in range(2, n_elastic_modes + 2)]


# --------------------------------------------------------------------------- added mass
def added_mass_at_draught(draught_m, immersion_m, m_inf_kg_m, *, strips=None) -> np.ndarray:
    """Infinite-frequency added mass of every strip at its still-water draught.

    Parameters
    ----------
    draught_m : array_like, shape (s,)
        Local design draught of each strip [m]; 0 (or less) gives 0.
    immersion_m : sequence of s 1-D arrays
        Each strip's immersion table: the immersions d from its keel, in any order [m]
        (empty for a strip with no table).
    m_inf_kg_m : sequence of s 1-D arrays
        m∞ per unit length at those immersions [kg/m].
    strips : array_like of int, shape (s,), optional
        Strip numbers, for the error messages (default 0, 1, …).

    Returns
    -------
    ndarray, shape (s,)
        m∞ per unit length [kg/m], linear in the immersion between the table's rows
        (m∞ = 0 at zero immersion).

    Raises
    ------
    ValueError
        If a strip below the waterline has no table, or its table ends below its draught.
    """
    draught = np.asarray(draught_m, float)
    names = np.arange(draught.size) if strips is None else np.asarray(strips, int)
    if not (len(immersion_m) == len(m_inf_kg_m) == draught.size == names.size):
        raise ValueError(
            f"added_mass_at_draught: {draught.size} draughts, {len(immersion_m)} immersion tables, "
            f"{len(m_inf_kg_m)} added-mass tables, {names.size} strip numbers; expected one of each per strip"
        )
    out = np.zeros(draught.size)
    for i, (s, d) in enumerate(zip(names, draught)):
        if d <= 0.0:
            continue
        order = np.argsort(np.asarray(immersion_m[i], float), kind="stable")
        dd = np.asarray(immersion_m[i], float)[order]
        mm = np.asarray(m_inf_kg_m[i], float)[order]
        if dd.size == 0:
            raise ValueError(f"impact added-mass table: no rows for strip {s} (local draught {d:.3f} m)")
        if d > dd[-1] * (1 + 1e-9) + 1e-9:
            raise ValueError(
                f"impact added-mass table: strip {s} ends at draught {dd[-1]:.4g} m, below its "
                f"design local draught {d:.4g} m; expected rows up to at least the waterline"
            )
        if dd[0] > 0.0:
            dd = np.concatenate([[0.0], dd])
            mm = np.concatenate([[0.0], mm])
        out[i] = np.interp(d, dd, mm)
    return out


def wet_mass(mass_kg_m, m_inf_kg_m, added_mass_factor: float) -> tuple[np.ndarray, np.ndarray]:
    """Added mass and wet mass per unit length of the hull girder.

    Parameters
    ----------
    mass_kg_m : array_like, shape (s,)
        Structural and cargo mass per unit length m_s [kg/m].
    m_inf_kg_m : array_like, shape (s,)
        Sectional infinite-frequency added mass at the still waterline m∞ [kg/m].
    added_mass_factor : float
        3-D reduction factor J₃ on m∞ [-].

    Returns
    -------
    added_kg_m, wet_kg_m : ndarray, shape (s,)
        J₃ m∞ and m_s + J₃ m∞ [kg/m]: the mass of the wet modes (:func:`hull_modes`).
    """
    added = added_mass_factor * np.asarray(m_inf_kg_m, float)
    return added, np.asarray(mass_kg_m, float) + added


# --------------------------------------------------------------------------- hull girder
def _check_modes_params(modes: dict) -> dict:
    """The ``modes`` section checked (every key of :data:`MODES_KEYS`, values the physics accepts)."""
    keys = set(modes)
    unknown, missing = sorted(keys - set(MODES_KEYS)), [k for k in MODES_KEYS if k not in keys]
    if unknown:
        raise ValueError(f"unknown key(s) modes.{', modes.'.join(unknown)}; expected: {', '.join(MODES_KEYS)}")
    if missing:
        raise ValueError(
            f"missing key(s) modes.{', modes.'.join(missing)}; expected every key of the modes section "
            "(twostep.config.load_config fills in the schema defaults)"
        )
    p = dict(modes)
    if p["beam"] not in THEORIES:
        raise ValueError(f"modes.beam = {p['beam']!r}: expected one of {', '.join(THEORIES)}")
    for key, lo in (("n_elements", 1), ("n_elastic_modes", 1)):
        v = p[key]
        if isinstance(v, bool) or int(v) != v or v < lo:
            raise ValueError(f"modes.{key} = {v!r}: expected an integer >= {lo}")
        p[key] = int(v)
    for key in ("added_mass_factor", "section_gyradius_over_depth"):
        v = p[key]
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
            raise ValueError(f"modes.{key} = {v!r}: expected a finite number >= 0")
    return p


def hull_girder(strips: Strips, mass_kg_m, ei_nm2, kga_n) -> dict:
    """The hull girder over the strips: boundaries and per-strip mass and stiffness.

    Parameters
    ----------
    strips : Strips
        The strip model (contiguous by construction).
    mass_kg_m : array_like, shape (s,)
        Structural and cargo mass per unit length of each strip [kg/m].
    ei_nm2 : array_like, shape (s,)
        Vertical bending stiffness EI of each strip [N m^2].
    kga_n : array_like, shape (s,)
        Shear stiffness κA·G of each strip [N].

    Returns
    -------
    dict
        ``strip``, ``edges_m``, ``mass_kg_m``, ``ei_nm2``, ``kga_n``, ``draught_m`` (local
        design draught), one value per strip in the order of ``strips``.
    """
    out = {"strip": np.asarray(strips.strip, int), "edges_m": strips.edges_m}
    for name, values in (("mass_kg_m", mass_kg_m), ("ei_nm2", ei_nm2), ("kga_n", kga_n)):
        v = np.asarray(values, float)
        if v.shape != (len(strips),):
            raise ValueError(f"{name}: shape {v.shape}, expected one value per strip ({len(strips)},)")
        out[name] = v
    out["draught_m"] = np.asarray(strips.draught_m, float)
    return out


def hull_modes(girder: dict, m_inf_kg_m, *, modes: dict, depth_m: float):
    """Dry and wet modes of the hull girder.

    Parameters
    ----------
    girder : dict
        From :func:`hull_girder` (``edges_m``, ``mass_kg_m``, ``ei_nm2``, ``kga_n`` are used).
    m_inf_kg_m : array_like
        Sectional infinite-frequency added mass at the still waterline, per strip [kg/m].
    modes : dict
        The ``modes`` config section, every key of :data:`MODES_KEYS` (the schema's defaults
        filled in by :func:`twostep.config.load_config`).
    depth_m : float
        Moulded depth D [m], for the rotary inertia.

    Returns
    -------
    dry, wet : Modes

    Notes
    -----
    * Wet mass m_s + J₃ m∞ with J₃ = ``added_mass_factor`` (:func:`wet_mass`). The schema's
      default J₃ = 1: the 1999 study gives no 3-D reduction, and 1 is the strip-theory value,
      an upper bound of the added mass (3-D end effects only reduce it, typically to 0.7–0.9
      for the 2-node mode), so the default errs on the low side of the wet frequencies.
    * Rotary inertia per unit length J = m_s (k D)² with k = ``section_gyradius_over_depth``
      (0.289 = 1/√12: the mass spread evenly over the depth). The added mass gets none: m∞
      is the fluid inertia of the section's vertical translation; the rotation of the
      section about its horizontal transverse axis moves the hull surface mostly
      lengthwise (bottom and sides slide in x), which in potential flow radiates almost
      nothing, and strip theory provides no such term; giving m∞ the structural gyradius
      would be an unfounded lowering of the higher wet frequencies.
    """
    p = _check_modes_params(modes)
    if not (math.isfinite(depth_m) and depth_m > 0):
        raise ValueError(f"ship.depth_m = {depth_m!r}: expected a finite value > 0")
    ms = girder["mass_kg_m"]
    rotary = ms * (p["section_gyradius_over_depth"] * depth_m) ** 2
    _, wet = wet_mass(ms, m_inf_kg_m, p["added_mass_factor"])
    common = dict(
        kga_n=girder["kga_n"],
        rotary_kg_m=rotary,
        n_elements=p["n_elements"],
        n_elastic_modes=p["n_elastic_modes"],
        theory=p["beam"],
    )
    dry_modes = free_free_modes(girder["edges_m"], ms, girder["ei_nm2"], **common)
    wet_modes = free_free_modes(girder["edges_m"], wet, girder["ei_nm2"], **common)
    return dry_modes, wet_modes
