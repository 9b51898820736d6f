# SPDX-License-Identifier: GPL-3.0-or-later
"""Low-level access checked against a second method: the full model's sparse matrices
give, with the stresses condensed and dense LAPACK (through scipy), the frequencies the
modes study finds with ARPACK shift-invert; the reduced operators copied to numpy are the projections of the full model's
matrices and internal force (element assembly) on the basis, and their dense
generalized eigenproblem gives csub_reduced_modes' frequencies."""
import unittest

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp

from common import InTempDir, corosub


class TestLowLevel(InTempDir):

    def test_full_matrices_against_dense_eigh(self):
        m = corosub.Model(self.model)
        r = m.modes(out=self.out("modes"), shapes=False)
        with m.fe() as fe:
            K, M = fe.linear_stiffness(), fe.mass()
            self.assertIsInstance(K, sp.csc_matrix)
            self.assertEqual(K.shape, (fe.n_unknowns, fe.n_unknowns))
        self.assertLess(abs(K - K.T).max(), 1e-9 * abs(K).max())
        # the stress unknowns are massless (zero rows of M): condense them (Schur
        # complement), then the dense symmetric-definite problem (LAPACK dsygvd)
        K, M = K.toarray(), M.toarray()
        s = np.all(M == 0, axis=1)
        u = ~s
        self.assertEqual(int(s.sum()), 400)  # 80 elements x 5 stress resultants
        Kc = K[np.ix_(u, u)] - K[np.ix_(u, s)] @ np.linalg.solve(K[np.ix_(s, s)],
                                                                 K[np.ix_(s, u)])
        w2 = la.eigh(Kc, M[np.ix_(u, u)], eigvals_only=True, subset_by_index=[0, 19])
        # 4e-7 seen on the lowest mode (the tip-mass bending mode: the condensed problem is
        # ill-conditioned, min eig of M_uu 1e-11 from the thin wall rotary inertia)
        np.testing.assert_allclose(np.sqrt(w2) / (2 * np.pi), r.frequencies_hz, rtol=2e-6)

    def test_reduced_operators_are_projections(self):
        m = corosub.Model(self.model, reduction="model2")
        with m.reduced(stress="tied") as red, m.fe(support="free", load_case="path") as fe:
            self.assertEqual(red.stress, "tied")
            n, Psi = red.n, red.basis
            self.assertEqual(Psi.shape, (fe.n_unknowns, n))
            A, M = fe.linear_stiffness(), fe.mass()
            sA, sM = np.abs(red.linear).max(), np.abs(red.mass).max()
            np.testing.assert_allclose(Psi.T @ (A @ Psi), red.linear, rtol=0, atol=1e-9 * sA)
            np.testing.assert_allclose(Psi.T @ (M @ Psi), red.mass, rtol=0, atol=1e-9 * sM)
            np.testing.assert_allclose(Psi.T @ fe.load_vector(), red.load, rtol=0,
                                       atol=1e-9 * np.abs(red.load).max())
            # the cubic tensor: a TIED basis carries the full model's cubic energy exactly,
            # so Ψᵀ f_int(Ψq) = Ā q + ½ B(q) q for any q (seed Eqs. 13, 21)
            rng = np.random.default_rng(1)
            for scale in (1e-3, 1e-1, 1.0):
                q = np.zeros(n)
                q[red.n_frame:] = scale * rng.standard_normal(n - red.n_frame)
                want = Psi.T @ fe.internal_force(Psi @ q)
                np.testing.assert_allclose(red.force(q), want, rtol=0,
                                           atol=1e-9 * np.abs(want).max())
            # frequencies with the frame clamped: dense eigh against the C library
            e = slice(red.n_frame, n)
            w2 = la.eigh(red.linear[e, e], red.mass[e, e], eigvals_only=True)
            k = 6
            f = np.sign(w2[:k]) * np.sqrt(np.abs(w2[:k])) / (2 * np.pi)
            np.testing.assert_allclose(red.frequencies(k), f, rtol=1e-9)


if __name__ == "__main__":
    unittest.main()
