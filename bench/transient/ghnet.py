"""Independent reference implementation of the transient thermal network.

Used by bench/transient/*.py and tests/pending/t_transient.py.  Only numpy and
scipy; nothing here calls the granheat tools.

The network: particles i with heat capacity C_i = rho_i cp_i (4/3) pi r_i^3,
edges with conductance g_ij (W/K).  The free particles obey

    C dT/dt = -L T          (L the weighted graph Laplacian)

and the held particles keep their temperature (Dirichlet).  With the free
block F and held block H:  C_F dT_F/dt = -L_FF T_F - L_FH T_H.
"""
import gzip
import math

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg


# ---------------------------------------------------------------- input

def read_dump(path):
    """LIGGGHTS/LAMMPS text dump (plain or .gz) -> list of (timestep, dict of
    column -> numpy array), rows in file order."""
    op = gzip.open if path.endswith(".gz") else open
    frames = []
    with op(path, "rt") as f:
        lines = f.read().splitlines()
    k = 0
    while k < len(lines):
        if not lines[k].startswith("ITEM: TIMESTEP"):
            k += 1
            continue
        step = int(lines[k + 1])
        n = int(lines[k + 3])
        cols = lines[k + 8].split()[2:]
        rows = [lines[k + 9 + q].split() for q in range(n)]
        data = {}
        for c, name in enumerate(cols):
            if name in ("id", "type"):
                data[name] = np.array([int(r[c]) for r in rows])
            else:
                data[name] = np.array([float(r[c]) for r in rows])
        frames.append((step, data))
        k += 9 + n
    return frames


# ---------------------------------------------------------------- networks

def liggghts_edges(x, r, k):
    """Edges and conductances of LIGGGHTS 3.8.0 fix heat/gran/conduction,
    contact_area overlap, area_correction no
    (src/fix_heat_gran_conduction.cpp lines 442-488):
      contact iff d^2 < (r_i + r_j)^2;
      A = pi min(r_i, r_j)^2                          if d < max(r_i, r_j),
      A = -pi/4 (d-ri-rj)(d+ri-rj)(d-ri+rj)(d+ri+rj)/d^2  otherwise;
      g = 4 k_i k_j / (k_i + k_j) sqrt(A)   (0 if k_i or k_j < 1e-15... SMALL).
    x (n,3), r (n,), k (n,) per-particle conductivity.  Brute force O(n^2)
    (the reference must not share the tools' cell list)."""
    n = len(r)
    I, J, G = [], [], []
    for i in range(n):
        d2 = ((x[i + 1:] - x[i]) ** 2).sum(axis=1)
        rs = r[i] + r[i + 1:]
        for q in np.nonzero(d2 < rs * rs)[0]:
            j = i + 1 + q
            d = math.sqrt(d2[q])
            ri, rj = r[i], r[j]
            if d < max(ri, rj):
                A = math.pi * min(ri, rj) ** 2
            else:
                A = -math.pi / 4.0 * ((d - ri - rj) * (d + ri - rj) *
                                      (d - ri + rj) * (d + ri + rj)) / (d * d)
            g = 4.0 * k[i] * k[j] / (k[i] + k[j]) * math.sqrt(A)
            I.append(i)
            J.append(j)
            G.append(g)
    return np.array(I, dtype=int), np.array(J, dtype=int), np.array(G)


def laplacian(n, I, J, G):
    """weighted graph Laplacian, scipy CSR"""
    rows = np.concatenate([I, J, I, J])
    cols = np.concatenate([J, I, I, J])
    vals = np.concatenate([-G, -G, G, G])
    return scipy.sparse.csr_matrix((vals, (rows, cols)), shape=(n, n))


def capacity(r, rho, cp):
    """rho cp (4/3) pi r^3 (J/K); rho, cp scalars or per-particle arrays"""
    return rho * cp * 4.0 / 3.0 * math.pi * r ** 3


# ---------------------------------------------------------------- the system

class System:
    """Free block of C dT/dt = -L T with held (Dirichlet) particles.

    free: boolean mask of the particles that evolve; T_held: temperatures of
    all particles (only the held entries are used).  Exposes A = C_F^-1 L_FF
    and the forcing b = -C_F^-1 L_FH T_H, so dT_F/dt = -A T_F + b."""

    def __init__(self, L, C, free, T_held):
        L = scipy.sparse.csr_matrix(L)
        self.n = L.shape[0]
        self.free = np.asarray(free, dtype=bool)
        self.F = np.nonzero(self.free)[0]
        self.H = np.nonzero(~self.free)[0]
        self.LFF = L[self.F][:, self.F].tocsc()
        self.LFH = L[self.F][:, self.H]
        self.CF = np.asarray(C, dtype=float)[self.F]
        self.TH = np.asarray(T_held, dtype=float)[self.H]
        self.f = -(self.LFH @ self.TH)          # W: heat from the held particles
        self.T_held_full = np.asarray(T_held, dtype=float)

    def full(self, TF):
        T = self.T_held_full.copy()
        T[self.F] = TF
        return T

    def rhs(self, TF):
        """dT_F/dt"""
        return (self.f - self.LFF @ TF) / self.CF

    # ----- exact solutions

    def steady(self):
        """T_F at t = infinity where it exists: L_FF T = f on the components
        connected to a held particle; components with no held particle and
        isolated particles keep their initial temperature (handled by caller
        through exact())."""
        return scipy.sparse.linalg.spsolve(self.LFF, self.f)

    def eig(self):
        """symmetric form: S = C^-1/2 L_FF C^-1/2 = V diag(w) V^T (dense)"""
        if not hasattr(self, "_w"):
            s = 1.0 / np.sqrt(self.CF)
            S = (self.LFF.toarray() * s[:, None]) * s[None, :]
            S = 0.5 * (S + S.T)
            self._w, self._V = scipy.linalg.eigh(S)
            self._s = s
        return self._w, self._V, self._s

    def exact(self, TF0, times):
        """exact T_F(t) for each t (eigen-decomposition of the symmetric
        form; the zero modes of floating components are handled exactly:
        their projection of the forcing is 0 because f only reaches
        components that contain a held neighbour)."""
        w, V, s = self.eig()
        # y = C^1/2 T ; dy/dt = -S y + C^-1/2 f
        y0 = V.T @ (TF0 / s)
        g = V.T @ (self.f * s)
        out = []
        tol = 1e-12 * max(w.max(), 1e-300)
        for t in times:
            c = np.empty_like(w)
            zero = np.abs(w) <= tol
            nz = ~zero
            c[nz] = y0[nz] * np.exp(-w[nz] * t) + g[nz] / w[nz] * (-np.expm1(-w[nz] * t))
            c[zero] = y0[zero] + g[zero] * t
            out.append(s * (V @ c))
        return out

    def exact_expm(self, TF0, t):
        """the same by scipy.linalg.expm of the augmented matrix
        [[-A, b], [0, 0]] (independent of eig())"""
        m = len(self.F)
        A = self.LFF.toarray() / self.CF[:, None]
        b = self.f / self.CF
        M = np.zeros((m + 1, m + 1))
        M[:m, :m] = -A
        M[:m, m] = b
        E = scipy.linalg.expm(M * t)
        return E[:m, :m] @ TF0 + E[:m, m]

    def lambda_max(self):
        w, _, _ = self.eig()
        return w.max()

    # ----- time steppers

    def euler(self, TF0, dt, nsteps, every=None):
        """forward Euler as LIGGGHTS: T += (sum of fluxes) dt / (m c)"""
        T = TF0.copy()
        snaps = []
        for q in range(1, nsteps + 1):
            T = T + dt * self.rhs(T)
            if every and q % every == 0:
                snaps.append(T.copy())
        return T, snaps

    def _factor(self, a):
        """factor (C/dt' + L_FF) with dt' = dt/a as the scaled matrix
        diag(C) * a_over_dt + L_FF; here a is the coefficient of C."""
        M = scipy.sparse.diags(self.CF * a) + self.LFF
        return scipy.sparse.linalg.splu(M.tocsc())

    def integrate(self, scheme, TF0, times, dt):
        """backward Euler ('be'), Crank-Nicolson ('cn': Rannacher start, the
        first step as two BE half steps; 'cn-plain' without) or BDF2 ('bdf2',
        the first step by BE, then variable-step BDF2) at a fixed step dt, landing exactly on every
        output time (the last step before an output is shortened; a new step
        size means a new factorisation).  Returns (list of T_F, number of
        factorisations, number of steps)."""
        T = TF0.copy()
        t = 0.0
        out = []
        facs = {}
        nfac = 0
        nsteps = 0
        Tprev = None        # for BDF2
        hprev = None
        C = self.CF

        def fac(key, a):
            nonlocal nfac
            if key not in facs:
                facs[key] = self._factor(a)
                nfac += 1
            return facs[key]

        for tout in times:
            while t < tout * (1 - 1e-14):
                h = min(dt, tout - t)
                if tout - t - h < 1e-9 * dt:
                    h = tout - t
                if scheme == "be" or (scheme == "bdf2" and Tprev is None):
                    # (C/h + L) T1 = C/h T0 + f
                    lu = fac(("be", h), 1.0 / h)
                    T1 = lu.solve(C / h * T + self.f)
                elif scheme == "cn" and nsteps == 0:
                    # Rannacher start: the first step as two backward Euler
                    # half steps (the same matrix C/(h/2) + L as CN's), so
                    # the jump at the held particles does not ring
                    lu = fac(("cn", h), 2.0 / h)
                    T1 = lu.solve(2.0 * C / h * T + self.f)
                    T1 = lu.solve(2.0 * C / h * T1 + self.f)
                elif scheme in ("cn", "cn-plain"):
                    # (C/h + L/2) T1 = (C/h - L/2) T0 + f
                    lu = fac(("cn", h), 2.0 / h)
                    T1 = lu.solve(2.0 * C / h * T - self.LFF @ T + 2.0 * self.f)
                elif scheme == "bdf2":
                    # variable-step BDF2, w = h/hprev:
                    # (1+2w)/(1+w) T1 - (1+w) T0 + w^2/(1+w) Tm1 = h (-A T1 + b)
                    w = h / hprev
                    a1 = (1 + 2 * w) / (1 + w)
                    lu = fac(("bdf2", h, hprev), a1 / h)
                    rhs = C / h * ((1 + w) * T - w * w / (1 + w) * Tprev) + self.f
                    T1 = lu.solve(rhs)
                else:
                    raise ValueError(scheme)
                Tprev, T = T, T1
                hprev = h
                t += h
                nsteps += 1
            out.append(T.copy())
        return out, nfac, nsteps


    def adaptive_bdf2(self, TF0, times, tol, span, F=4.0, hmin_frac=1e-12, flc=True,
                      grow=2.0, cool=0):
        """Variable-step BDF2 with the proposed error control of gh-transient.

        - steps h0 * 2^k only, so that only a few distinct matrices are ever
          factorised (cached by step size);
        - flc=True (the proposal): fixed leading coefficient, every step the
          constant-step formula
            (1.5 C/h + L) T_{n+1} = C/h (2 T_n - 0.5 T(t_n - h)) + f,
          T(t_n - h) a past solution after a doubling (t_n - 2 h_old), else
          the quadratic through the last three solutions: ONE matrix per step
          size; flc=False: the variable-coefficient formula of ratio
          w = h/h_prev (a matrix per (h, w): about twice the factorisations);
        - the local tolerance ltol = F tol sqrt(tol / span), span the
          temperature span of the problem (max |T_hold - T_0|): a per-step
          control gives a global error that grows as ltol^(2/3) (the number
          of steps grows as ltol^(-1/3)); this scaling makes the global
          error proportional to tol (measured, adaptive.py: 0.21 to 0.39
          tol with F = 4 on four problems, tol from 1e-6 to 1e-2 span);
        - h0 from the second derivative at t = 0:
          BE's local error h^2/2 |T''| = ltol, T'' = -C^-1 L_FF T', h0 then
          rounded down to t_end / 2^j;
        - step 1 backward Euler, then BDF2; from step 3 the local error by
          Milne's device against the quadratic extrapolation T_pred through
          the last three solutions (times t_a < t_b < t_c = t_n):
            est = c h^3 / (P - c h^3) |T - T_pred|_inf,
            P = (t_n+1 - t_c)(t_n+1 - t_b)(t_n+1 - t_a) / 6,
            c = 2/9 (flc), (1+w)^2 / (6 w (1+2w)) (variable coefficients);
        - reject and halve when est > ltol; double when the doubled step's
          error (8 est) stays below ltol/grow, grow = 2 (with grow = 1 a third
          of the fixed-coefficient steps after a doubling were rejected, with
          2 none on the four problems); never step past the last time;
        - outputs by quadratic interpolation through the last three
          solutions (dense output), so outputs do not perturb the steps.
        Returns (list of T_F at times, dict of counters)."""
        times = list(times)
        tend = times[-1]
        C = self.CF
        ltol = F * tol * math.sqrt(tol / span)
        T = TF0.copy()
        d1 = self.rhs(T)
        d2 = -(self.LFF @ d1) / C
        m2 = np.abs(d2).max()
        h = math.sqrt(2 * ltol / m2) if m2 > 0 else tend
        h = min(h, tend)
        # snap to h0 = tend / 2^j
        j = max(0, math.ceil(math.log2(tend / h)))
        h = tend / 2.0 ** j
        facs = {}
        cnt = {"steps": 0, "rejected": 0, "factorisations": 0}

        def solve(a, rhs, key):
            if key not in facs:
                facs[key] = self._factor(a)
                cnt["factorisations"] += 1
            return facs[key].solve(rhs)

        hist = [(0.0, T.copy())]          # (t, T) of the last accepted steps
        wait = 0                           # steps before the next doubling
        hprev = None
        t = 0.0
        out = []
        q = 0                              # next output
        while q < len(times) and times[q] <= 0.0:
            out.append(T.copy())
            q += 1
        while t < tend * (1 - 1e-13):
            h = min(h, tend - t)
            if hprev is None:
                T1 = solve(1.0 / h, C / h * T + self.f, ("be", h))
                est = 0.0
            elif flc:
                # fixed leading coefficient: constant-step BDF2 from T(t) and
                # T(t - h); T(t - h) is a past solution after a doubling
                # (t - 2 h_old), else the quadratic through the last three
                # solutions: one matrix 1.5 C/h + L per step size h
                tb_ = t - h
                Tb_ = None
                for (th, Th) in hist:
                    if abs(th - tb_) <= 1e-12 * max(h, abs(t)):
                        Tb_ = Th
                if Tb_ is None:
                    if len(hist) >= 3:
                        (ta, Ta), (tb, Tb), (tc, Tc) = hist[-3], hist[-2], hist[-1]
                        la = (tb_ - tb) * (tb_ - tc) / ((ta - tb) * (ta - tc))
                        lb = (tb_ - ta) * (tb_ - tc) / ((tb - ta) * (tb - tc))
                        lc = (tb_ - ta) * (tb_ - tb) / ((tc - ta) * (tc - tb))
                        Tb_ = la * Ta + lb * Tb + lc * Tc
                    else:
                        (tb, Tb), (tc, Tc) = hist[-2], hist[-1]
                        s_ = (tb_ - tb) / (tc - tb)
                        Tb_ = (1 - s_) * Tb + s_ * Tc
                T1 = solve(1.5 / h, C / h * (2 * T - 0.5 * Tb_) + self.f, ("bdf2c", h))
                if len(hist) >= 3:
                    (ta, Ta), (tb, Tb), (tc, Tc) = hist[-3], hist[-2], hist[-1]
                    tn = t + h
                    la = (tn - tb) * (tn - tc) / ((ta - tb) * (ta - tc))
                    lb = (tn - ta) * (tn - tc) / ((tb - ta) * (tb - tc))
                    lc = (tn - ta) * (tn - tb) / ((tc - ta) * (tc - tb))
                    Tp = la * Ta + lb * Tb + lc * Tc
                    c = 2.0 / 9.0
                    P = (tn - tc) * (tn - tb) * (tn - ta) / 6
                    est = c * h ** 3 / (P - c * h ** 3) * np.abs(T1 - Tp).max()
                else:
                    est = 0.0
            else:
                w = h / hprev
                a1 = (1 + 2 * w) / (1 + w)
                T1 = solve(a1 / h, C / h * ((1 + w) * T - w * w / (1 + w) * hist[-2][1])
                           + self.f, ("bdf2", h, w))
                if len(hist) >= 3:
                    (ta, Ta), (tb, Tb), (tc, Tc) = hist[-3], hist[-2], hist[-1]
                    tn = t + h
                    la = (tn - tb) * (tn - tc) / ((ta - tb) * (ta - tc))
                    lb = (tn - ta) * (tn - tc) / ((tb - ta) * (tb - tc))
                    lc = (tn - ta) * (tn - tb) / ((tc - ta) * (tc - tb))
                    Tp = la * Ta + lb * Tb + lc * Tc
                    c = (1 + w) ** 2 / (6 * w * (1 + 2 * w))
                    H1 = tn - tb
                    H2 = tn - ta
                    est = c * h ** 3 / (h * H1 * H2 / 6 - c * h ** 3) * np.abs(T1 - Tp).max()
                else:
                    est = 0.0
            if est > ltol and h > hmin_frac * tend:
                h /= 2
                cnt["rejected"] += 1
                wait = cool
                continue
            tn = t + h
            hist.append((tn, T1.copy()))
            if len(hist) > 3:
                hist.pop(0)
            while q < len(times) and times[q] <= tn * (1 + 1e-13):
                to = times[q]
                if len(hist) >= 3:
                    (ta, Ta), (tb, Tb), (tc, Tc) = hist
                    la = (to - tb) * (to - tc) / ((ta - tb) * (ta - tc))
                    lb = (to - ta) * (to - tc) / ((tb - ta) * (tb - tc))
                    lc = (to - ta) * (to - tb) / ((tc - ta) * (tc - tb))
                    out.append(la * Ta + lb * Tb + lc * Tc)
                else:
                    s = (to - t) / h
                    out.append((1 - s) * T + s * T1)
                q += 1
            T = T1
            t = tn
            hprev = h
            cnt["steps"] += 1
            if wait > 0:
                wait -= 1
            elif len(hist) >= 3 and 8 * est * grow < ltol:
                h *= 2
        cnt["h0"] = tend / 2.0 ** j
        cnt["hlast"] = hprev
        return out, cnt


# ---------------------------------------------------------------- holds

def hold_mask(x, r, rules):
    """rules: list of (axis 0..2, '<' or '>', value, T).  '<': lower surface
    x_a - r below value; '>': upper surface x_a + r above value.  Returns
    (held mask, T_hold per particle, NaN where not held).  A later rule wins
    where two apply (the tool's order: the last --hold given)."""
    n = len(r)
    held = np.zeros(n, dtype=bool)
    Th = np.full(n, np.nan)
    for a, op, v, T in rules:
        if op == "<":
            m = x[:, a] - r < v
        else:
            m = x[:, a] + r > v
        held |= m
        Th[m] = T
    return held, Th


def chain(n, g, C):
    """a 1-D chain of n particles, conductance g between neighbours, capacity
    C each: (I, J, G)"""
    I = np.arange(n - 1)
    return I, I + 1, np.full(n - 1, float(g))


def chain_exact(m, g, C, Tl, Tr, T0, t):
    """Exact solution of the chain of m free particles between two held ends
    at Tl (left) and Tr (right), all free starting at T0: the eigenvectors of
    the tridiagonal Dirichlet Laplacian are sin(k pi i/(m+1)), eigenvalues
    (2g/C)(1 - cos(k pi/(m+1))).  Independent of numpy.linalg."""
    i = np.arange(1, m + 1)
    Ts = Tl + (Tr - Tl) * i / (m + 1.0)          # steady state: linear
    u0 = T0 - Ts
    T = Ts.copy()
    for kk in range(1, m + 1):
        phi = np.sin(kk * math.pi * i / (m + 1.0))
        lam = 2.0 * g / C * (1.0 - math.cos(kk * math.pi / (m + 1.0)))
        coef = (u0 @ phi) / (phi @ phi)
        T += coef * math.exp(-lam * t) * phi
    return T
