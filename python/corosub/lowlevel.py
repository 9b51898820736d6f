# SPDX-License-Identifier: GPL-3.0-or-later
"""Low-level access: a substructure's full finite-element model (sparse matrices as
scipy CSC, or numpy index/value arrays without scipy) and the reduced model's
operators (Ā_lin, the cubic tensor T, M̄, Ψ) as numpy arrays."""
import ctypes

import numpy as np

from . import _lib
from ._lib import lib

try:
    import scipy.sparse as _sp
except ImportError:  # scipy is optional
    _sp = None

_SUPPORT = {"joints_fixed": 0, "free": 1}


def _ptr(a):
    return a.ctypes.data_as(_lib.c_real_p)


def _copy(p, n):
    return np.ctypeslib.as_array(p, (n,)).copy() if p else None


def csc(A):
    """A csub_sparse as scipy.sparse.csc_matrix, or (indptr, indices, data, shape)
    numpy arrays if scipy is not installed. Copies."""
    A = A.contents
    indptr = _copy(A.colptr, A.ncols + 1)
    indices = _copy(A.rowind, A.nnz)
    data = _copy(A.values, A.nnz)
    shape = (A.nrows, A.ncols)
    if _sp is None:
        return indptr, indices, data, shape
    return _sp.csc_matrix((data, indices, indptr), shape=shape)


class FeModel(_lib.Owner):
    """A substructure built as a full finite-element model (csub_study_fe_build) with
    the items of `load_case` and the joints per `support` ("joints_fixed": the studies'
    hub at rest; "free"). Unknowns z: displacements, rotations and the mixed elements'
    stress resultants (massless). Use as a context manager or call close()."""

    def __init__(self, model, substructure=0, load_case=None, support="joints_fixed"):
        self._m = model
        self._s = ctypes.POINTER(_lib.StudyFe)()
        rc = lib.csub_study_fe_build(model._ctx, model._model, int(substructure),
                                     load_case.encode() if load_case else None,
                                     _SUPPORT[support], ctypes.byref(self._s))
        model._check(rc, "fe")
        s = self._s.contents
        self.fe, self.mesh = s.fe, s.mesh
        self.n_unknowns = lib.csub_fe_n_unknowns(self.fe)
        self.n_points = lib.csub_fe_n_points(self.fe)

    def close(self):
        if getattr(self, "_s", None):
            lib.csub_study_fe_free(ctypes.byref(self._s))

    def _matrix(self, fill, *args):
        A = ctypes.POINTER(_lib.SparseCSC)()
        self._m._check(lib.csub_fe_matrix_create(self.fe, ctypes.byref(A)), "fe")
        try:
            self._m._check(fill(self.fe, *args, A), "fe")
            return csc(A)
        finally:
            lib.csub_sparse_free(ctypes.byref(A))

    def linear_stiffness(self):
        """A_lin (seed Eq. 13), n_unknowns square, symmetric (stress rows included)."""
        return self._matrix(lib.csub_fe_linear_matrix)

    def tangent(self, z):
        """K_t(z) = A_lin + A1(z) (seed Eq. 15) at the state z."""
        z = np.ascontiguousarray(z, dtype=np.float64)
        return self._matrix(lib.csub_fe_tangent, _ptr(z))

    def mass(self):
        """M (stress rows zero)."""
        return self._matrix(lib.csub_fe_mass)

    def load_vector(self):
        """Reference load p of the load case (zeros without one)."""
        p = np.zeros(self.n_unknowns)
        self._m._check(lib.csub_fe_load_vector(self.fe, _ptr(p)), "fe")
        return p

    def internal_force(self, z):
        """f_int(z) = A_lin z + ½ A1(z) z (seed Eq. 13)."""
        z = np.ascontiguousarray(z, dtype=np.float64)
        f = np.zeros(self.n_unknowns)
        self._m._check(lib.csub_fe_internal_force(self.fe, _ptr(z), _ptr(f)), "fe")
        return f

    def expand(self, z):
        """Nodal values of z: n_nodes x 6 (ux uy uz rx ry rz) of the mesh nodes."""
        z = np.ascontiguousarray(z, dtype=np.float64)
        u = np.zeros(6 * self.n_points)
        self._m._check(lib.csub_fe_expand(self.fe, _ptr(z), _ptr(u)), "fe")
        return u.reshape(-1, 6)[: lib.csub_mesh_n_nodes(self.mesh)].copy()

    def dof_index(self, point, dof):
        """Index in z of dof 0..5 of a point (negative: eliminated or slave)."""
        return lib.csub_fe_dof_index(self.fe, int(point), int(dof))

    def nodes(self):
        n = lib.csub_mesh_n_nodes(self.mesh)
        return _copy(lib.csub_mesh_coordinates(self.mesh), 3 * n).reshape(n, 3)

    def elements(self):
        ne, k = lib.csub_mesh_n_elements(self.mesh), lib.csub_mesh_nodes_per_element(self.mesh)
        return _copy(lib.csub_mesh_connectivity(self.mesh), ne * k).reshape(ne, k)


class ReducedModel(_lib.Owner):
    """The reduced substructure of component mode synthesis (csub_study_reduce_as: the
    cached basis file, built if missing), its operators copied into numpy arrays:
    n coordinates, the first n_frame of them frame columns;
      basis    Ψ, N x n (z = Ψ q)
      linear   Ā_lin = Ψᵀ A_lin Ψ, n x n
      tensor   T[i, j, k] = ψ_iᵀ A1(ψ_j) ψ_k, n x n x n: f̄(q) = Ā_lin q + ½ B(q) q with
               B(q)[i, k] = Σ_j T[i, j, k] q_j (seed Eqs. 13, 21)
      quartic  T4 (n⁴) of a condensed basis, else None
      mass     M̄ = Ψᵀ M Ψ, n x n
      load     Ψᵀ p
    frequencies(k): the C library's csub_reduced_modes (frame clamped)."""

    def __init__(self, model, substructure=0, stress=None, rebuild=False):
        from .model import STRESS
        self._m = model
        red = ctypes.c_void_p()
        cached = ctypes.c_int(0)
        rc = lib.csub_study_reduce_as(model._ctx, model._model, int(substructure),
                                      STRESS[stress], None, int(rebuild),
                                      ctypes.byref(red), None, ctypes.byref(cached))
        model._check(rc, "reduce")
        self._red = red
        n = self.n = lib.csub_reduced_size(red)
        self.n_frame = lib.csub_reduced_n_frame(red)
        N = self.n_full = lib.csub_reduced_n_full(red)
        self.stress = {0: "condensed", 1: "tied", 2: "split"}.get(
            lib.csub_reduced_stress_kind(red))
        self.cached = bool(cached.value)
        self.basis = _copy(lib.csub_reduced_basis(red), N * n).reshape(n, N).T.copy()
        self.linear = _copy(lib.csub_reduced_linear(red), n * n).reshape(n, n).T.copy()
        # tensor[i + n k + n² j] = T_ijk
        self.tensor = _copy(lib.csub_reduced_tensor(red), n ** 3).reshape(n, n, n) \
            .transpose(2, 0, 1).copy()
        q4 = lib.csub_reduced_quartic(red)
        self.quartic = _copy(q4, n ** 4).reshape(n, n, n, n).transpose(3, 1, 2, 0).copy() \
            if q4 else None  # T4[i + n k + n² j + n³ l]: reversed axes (l, j, k, i)
        self.mass = _copy(lib.csub_reduced_mass(red), n * n).reshape(n, n).T.copy()
        self.load = _copy(lib.csub_reduced_load_vector(red), n)

    def close(self):
        if getattr(self, "_red", None):
            lib.csub_reduced_free(ctypes.byref(self._red))

    def force(self, q):
        """f̄(q) = Ā_lin q + ½ B(q) q from the copied operators (tied and split bases;
        a condensed basis adds ⅙ T4(·, q, q, q))."""
        q = np.asarray(q, dtype=np.float64)
        B = np.einsum("ijk,j->ik", self.tensor, q)
        f = self.linear @ q + 0.5 * B @ q
        if self.quartic is not None:
            f += np.einsum("ijkl,j,k,l->i", self.quartic, q, q, q) / 6.0
        return f

    def frequencies(self, n_modes):
        """Lowest natural frequencies [Hz] with the frame clamped (csub_reduced_modes)."""
        f = np.zeros(int(n_modes))
        self._m._check(lib.csub_reduced_modes(self._m._ctx, self._red, int(n_modes), _ptr(f),
                                              None), "reduce")
        return f
