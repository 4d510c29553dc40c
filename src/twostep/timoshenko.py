"""The two-node Timoshenko beam element, and its mass and stiffness from piecewise-constant strips.

The element has interdependent interpolation (shear deformation and rotary inertia) and is exact
in statics for a uniform element; the Euler–Bernoulli element is its limit Φ = 0 without rotary
inertia. Element properties come from strips: the mass and rotary inertia integrated exactly
with the element's own shape functions, EI and κGA as overlap-weighted harmonic means.
:mod:`twostep.beam` builds the hull girder's free–free modes from these matrices.

References
----------
.. [1] Przemieniecki, J.S., 1968. Theory of Matrix Structural Analysis. McGraw-Hill, §5.6
   (stiffness matrix of the beam element with shear deformation).
.. [2] Friedman, Z., Kosmatka, J.B., 1993. An improved two-node Timoshenko beam finite
   element. Computers & Structures 47(3), 473-481. doi:10.1016/0045-7949(93)90243-7
"""

from __future__ import annotations

import numpy as np

# 4-point Gauss–Legendre rule on [-1, 1]: exact for polynomials up to degree 7.
_GAUSS_T, _GAUSS_W = np.polynomial.legendre.leggauss(4)


# --------------------------------------------------------------------------- element
def shear_parameter(length_m, ei_nm2, kga_n):
    """Timoshenko shear parameter Φ = 12 EI / (κGA l²) of an element [-].

    Parameters
    ----------
    length_m : array_like
        Element length l [m].
    ei_nm2 : array_like
        Bending stiffness EI [N m^2].
    kga_n : array_like
        Shear stiffness κGA [N]; ``inf`` gives Φ = 0 (Euler–Bernoulli).
    """
    length_m, ei_nm2, kga_n = np.broadcast_arrays(*(np.asarray(a, float) for a in (length_m, ei_nm2, kga_n)))
    return 12.0 * ei_nm2 / (kga_n * length_m**2)


def element_stiffness(length_m, ei_nm2, kga_n):
    """Stiffness matrices of Timoshenko beam elements [N/m, N, N m].

    Parameters
    ----------
    length_m, ei_nm2, kga_n : array_like, shape (n,)
        Element length [m], bending stiffness EI [N m^2] and shear stiffness κGA [N]
        (``inf`` for Euler–Bernoulli).

    Returns
    -------
    ndarray, shape (n, 4, 4)
        Element stiffness for the degrees of freedom (w1, ψ1, w2, ψ2).

    Notes
    -----
    Przemieniecki (1968) [1]_, with Φ = 12 EI/(κGA l²):

    .. math::

        K = \\frac{EI}{l^3 (1+\\Phi)}
        \\begin{bmatrix} 12 & 6l & -12 & 6l \\\\ 6l & (4+\\Phi)l^2 & -6l & (2-\\Phi)l^2 \\\\
        -12 & -6l & 12 & -6l \\\\ 6l & (2-\\Phi)l^2 & -6l & (4+\\Phi)l^2 \\end{bmatrix}

    It is the exact static stiffness of a uniform Timoshenko element, and the strain energy
    ½∫(EI ψ'² + κGA (w' − ψ)²) dx of the interpolation of :func:`shape_functions`.
    """
    l = np.atleast_1d(np.asarray(length_m, float))
    ei = np.broadcast_to(np.asarray(ei_nm2, float), l.shape)
    phi = shear_parameter(l, ei, kga_n)
    c = ei / (l**3 * (1.0 + phi))
    k = np.empty(l.shape + (4, 4))
    k[:, 0, 0] = 12.0
    k[:, 0, 1] = 6.0 * l
    k[:, 0, 2] = -12.0
    k[:, 0, 3] = 6.0 * l
    k[:, 1, 1] = (4.0 + phi) * l**2
    k[:, 1, 2] = -6.0 * l
    k[:, 1, 3] = (2.0 - phi) * l**2
    k[:, 2, 2] = 12.0
    k[:, 2, 3] = -6.0 * l
    k[:, 3, 3] = (4.0 + phi) * l**2
    iu = np.triu_indices(4, 1)
    k[:, iu[1], iu[0]] = k[:, iu[0], iu[1]]
    return c[:, None, None] * k


def shape_functions(xi, length_m, phi):
    """Interdependent interpolation of the Timoshenko element and its x-derivatives.

    Parameters
    ----------
    xi : array_like
        Local coordinate ξ = (x − x1)/l in [0, 1] [-].
    length_m : array_like
        Element length l [m] (broadcast against ``xi``).
    phi : array_like
        Shear parameter Φ [-] (broadcast against ``xi``).

    Returns
    -------
    nw, dnw, npsi, dnpsi : ndarray, shape ``xi.shape + (4,)``
        w(ξ) = nw·u, w'(x) = dnw·u, ψ(ξ) = npsi·u, ψ'(x) = dnpsi·u for the element
        degrees of freedom u = (w1, ψ1, w2, ψ2) [-, m, 1/m, -] etc.

    Notes
    -----
    The interpolation solves the homogeneous static Timoshenko equations exactly
    (w cubic, ψ quadratic, shear strain w' − ψ constant), Friedman & Kosmatka (1993) [2]_:

    .. math::

        N_{w} = \\frac{1}{1+\\Phi}\\left[2\\xi^3-3\\xi^2-\\Phi\\xi+1+\\Phi,\\;
            l(\\xi^3-(2+\\tfrac{\\Phi}{2})\\xi^2+(1+\\tfrac{\\Phi}{2})\\xi),\\;
            -2\\xi^3+3\\xi^2+\\Phi\\xi,\\;
            l(\\xi^3-(1-\\tfrac{\\Phi}{2})\\xi^2-\\tfrac{\\Phi}{2}\\xi)\\right]

        N_{\\psi} = \\frac{1}{1+\\Phi}\\left[\\tfrac{6}{l}(\\xi^2-\\xi),\\;
            3\\xi^2-(4+\\Phi)\\xi+1+\\Phi,\\; -\\tfrac{6}{l}(\\xi^2-\\xi),\\;
            3\\xi^2-(2-\\Phi)\\xi\\right]
    """
    xi = np.asarray(xi, float)
    l = np.asarray(length_m, float)
    p = np.asarray(phi, float)
    xi, l, p = np.broadcast_arrays(xi, l, p)
    d = 1.0 + p
    x2, x3 = xi**2, xi**3
    nw = np.stack(
        [
            (2 * x3 - 3 * x2 - p * xi + 1 + p) / d,
            l * (x3 - (2 + p / 2) * x2 + (1 + p / 2) * xi) / d,
            (-2 * x3 + 3 * x2 + p * xi) / d,
            l * (x3 - (1 - p / 2) * x2 - (p / 2) * xi) / d,
        ],
        axis=-1,
    )
    dnw = np.stack(
        [
            (6 * x2 - 6 * xi - p) / (d * l),
            (3 * x2 - (4 + p) * xi + 1 + p / 2) / d,
            (-6 * x2 + 6 * xi + p) / (d * l),
            (3 * x2 - (2 - p) * xi - p / 2) / d,
        ],
        axis=-1,
    )
    npsi = np.stack(
        [
            6 * (x2 - xi) / (d * l),
            (3 * x2 - (4 + p) * xi + 1 + p) / d,
            -6 * (x2 - xi) / (d * l),
            (3 * x2 - (2 - p) * xi) / d,
        ],
        axis=-1,
    )
    dnpsi = np.stack(
        [
            6 * (2 * xi - 1) / (d * l**2),
            (6 * xi - (4 + p)) / (d * l),
            -6 * (2 * xi - 1) / (d * l**2),
            (6 * xi - (2 - p)) / (d * l),
        ],
        axis=-1,
    )
    return nw, dnw, npsi, dnpsi


def uniform_element_mass(length_m, phi, mass_kg_m, rotary_kg_m):
    """Closed-form consistent mass matrix of a uniform Timoshenko element [kg, kg m, kg m^2].

    Parameters
    ----------
    length_m : float
        Element length l [m].
    phi : float
        Shear parameter Φ [-].
    mass_kg_m : float
        Mass per unit length m [kg/m].
    rotary_kg_m : float
        Rotary inertia per unit length J (ρI) [kg m].

    Returns
    -------
    ndarray, shape (4, 4)
        Translational plus rotary consistent mass for (w1, ψ1, w2, ψ2).

    Notes
    -----
    Friedman & Kosmatka (1993) [2]_, eqs. for M_ρA and M_ρI; Φ = 0 gives the classical
    m l/420 [156, 22l, 54, −13l; …] and the Rayleigh rotary-inertia matrix J/(30 l)
    [36, 3l, −36, 3l; …]. :func:`element_mass` integrates the same interpolation over the
    strips and reduces to this matrix for a uniform element (a test checks it).
    """
    l, p, m, j = float(length_m), float(phi), float(mass_kg_m), float(rotary_kg_m)
    a = m * l / (210.0 * (1.0 + p) ** 2)
    t11 = 70 * p**2 + 147 * p + 78
    t12 = (35 * p**2 + 77 * p + 44) * l / 4
    t13 = 35 * p**2 + 63 * p + 27
    t14 = -(35 * p**2 + 63 * p + 26) * l / 4
    t22 = (7 * p**2 + 14 * p + 8) * l**2 / 4
    t24 = -(7 * p**2 + 14 * p + 6) * l**2 / 4
    mt = a * np.array(
        [
            [t11, t12, t13, t14],
            [t12, t22, -t14, t24],
            [t13, -t14, t11, -t12],
            [t14, t24, -t12, t22],
        ]
    )
    b = j / (30.0 * (1.0 + p) ** 2 * l)
    r12 = -(15 * p - 3) * l
    r22 = (10 * p**2 + 5 * p + 4) * l**2
    r24 = (5 * p**2 - 5 * p - 1) * l**2
    mr = b * np.array(
        [
            [36, r12, -36, r12],
            [r12, r22, -r12, r24],
            [-36, -r12, 36, -r12],
            [r12, r24, -r12, r22],
        ]
    )
    return mt + mr


# --------------------------------------------------------------------------- strips -> elements
def _pieces(node_x_m, edges_m):
    """Intervals where one element and one strip overlap: (element, strip, x0, x1)."""
    lo, hi = node_x_m[0], node_x_m[-1]
    inner = edges_m[(edges_m > lo) & (edges_m < hi)]
    b = np.unique(np.concatenate([node_x_m, inner]))
    x0, x1 = b[:-1], b[1:]
    keep = x1 - x0 > 1e-12 * (hi - lo)
    x0, x1 = x0[keep], x1[keep]
    mid = 0.5 * (x0 + x1)
    elem = np.clip(np.searchsorted(node_x_m, mid) - 1, 0, len(node_x_m) - 2)
    strip = np.clip(np.searchsorted(edges_m, mid) - 1, 0, len(edges_m) - 2)
    return elem, strip, x0, x1


def element_stiffness_properties(node_x_m, edges_m, ei_nm2, kga_n):
    """Element EI and κGA from strip values: overlap-weighted harmonic means.

    Parameters
    ----------
    node_x_m : ndarray, shape (n+1,)
        Element nodes [m].
    edges_m : ndarray, shape (s+1,)
        Strip boundaries, covering the nodes [m].
    ei_nm2, kga_n : ndarray, shape (s,)
        Strip bending stiffness [N m^2] and shear stiffness κGA [N] (``inf`` allowed).

    Returns
    -------
    ei_e, kga_e : ndarray, shape (n,)
        Element bending stiffness [N m^2] and shear stiffness [N].

    Notes
    -----
    1/EI_e = Σ_s (overlap_es / l_e)/EI_s, and likewise for κGA: the element is as compliant
    as the strips it covers under a constant moment (shear force).
    """
    elem, strip, x0, x1 = _pieces(node_x_m, edges_m)
    n = len(node_x_m) - 1
    length = np.diff(node_x_m)
    ln = x1 - x0
    cb = np.zeros(n)
    cs = np.zeros(n)
    np.add.at(cb, elem, ln / np.asarray(ei_nm2, float)[strip])
    np.add.at(cs, elem, ln / np.asarray(kga_n, float)[strip])
    with np.errstate(divide="ignore"):
        return length / cb, length / cs


def element_mass(node_x_m, phi, edges_m, mass_kg_m, rotary_kg_m):
    """Consistent mass of every element from piecewise-constant strip distributions.

    Parameters
    ----------
    node_x_m : ndarray, shape (n+1,)
        Element nodes [m].
    phi : ndarray, shape (n,)
        Element shear parameters Φ [-] (0 for Euler–Bernoulli).
    edges_m : ndarray, shape (s+1,)
        Strip boundaries [m].
    mass_kg_m : ndarray, shape (s,)
        Mass per unit length of each strip [kg/m].
    rotary_kg_m : ndarray, shape (s,)
        Rotary inertia per unit length of each strip [kg m].

    Returns
    -------
    ndarray, shape (n, 4, 4)
        Element mass matrices for (w1, ψ1, w2, ψ2).

    Notes
    -----
    M_e = Σ_pieces ∫ (m N_wᵀN_w + J N_ψᵀN_ψ) dx with the shape functions of
    :func:`shape_functions`, integrated by 4-point Gauss on every element–strip overlap
    (exact: the integrands are polynomials of degree ≤ 6). Because the interpolation holds
    the rigid motions w = a + bx, ψ = b exactly, the assembled matrix reproduces ∫m dx,
    ∫m x dx, ∫m x² dx and ∫J dx of the strips.
    """
    elem, strip, x0, x1 = _pieces(node_x_m, edges_m)
    length = np.diff(node_x_m)
    half = 0.5 * (x1 - x0)
    xg = 0.5 * (x0 + x1)[:, None] + half[:, None] * _GAUSS_T[None, :]
    xi = (xg - node_x_m[elem][:, None]) / length[elem][:, None]
    nw, _, npsi, _ = shape_functions(xi, length[elem][:, None], np.asarray(phi, float)[elem][:, None])
    wt = half[:, None] * _GAUSS_W[None, :]
    m = np.asarray(mass_kg_m, float)[strip][:, None] * wt
    j = np.asarray(rotary_kg_m, float)[strip][:, None] * wt
    contrib = np.einsum("pq,pqa,pqb->pab", m, nw, nw) + np.einsum("pq,pqa,pqb->pab", j, npsi, npsi)
    out = np.zeros((len(length), 4, 4))
    np.add.at(out, elem, contrib)
    return out


def assemble(element_matrices):
    """Assemble element matrices of a chain of 2-node elements into the global matrix.

    Degrees of freedom of node i are 2i (w) and 2i+1 (ψ).
    """
    ke = np.asarray(element_matrices, float)
    n = ke.shape[0]
    out = np.zeros((2 * n + 2, 2 * n + 2))
    for e in range(n):
        out[2 * e : 2 * e + 4, 2 * e : 2 * e + 4] += ke[e]
    return out
