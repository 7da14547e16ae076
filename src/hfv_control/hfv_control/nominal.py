"""Analytically invertible nominal models of the two channels (eqs. 13, 16, 38, 41).

The controllers never see the plant's perturbed coefficients: everything here uses the
nominal coefficients C0 of the data file and the *rigid* equations of motion (the flexible
modes enter the plant's pitch dynamics only, and are left to the FWNN and robust terms).

Velocity channel. ``f_hat_V(x, Phi)`` is eq. 1 with nominal coefficients: the thrust fit
is affine in Phi, so V_dot = a + b*Phi and ``f_hat_V_inv`` is closed-form (eq. 16). The
drag's delta_e terms use the elevator *held* over the last step (the State message's
``elevator_applied``): the velocity law does not own delta_e.

Altitude channel. ``altitude_derivatives`` returns the exact time derivatives up to the
third of V, h, gamma and Q of the nominal rigid model with the inputs held at the last
applied (Phi, delta_e0), from hand-derived gradients and Hessians of the right-hand side
(no numerical differentiation; tests compare with finite differences of simulated
trajectories). From it:

* the controlled output y = gamma - k*Q and its derivatives. With ``k = 0`` this is the
  paper's gamma. With ``k = synthetic_gain(V)`` = C_L^de Iyy / (m V cbar c_e), the elevator's
  direct lift in gamma_dot is cancelled exactly by its pitching moment in Q_dot (both are
  qbar*S times a coefficient times delta_e), so y_dot does not depend on delta_e at all:
  the "synthetic output" of output-redefinition control (see docs/controllers.md). The
  ratio C_L^de / c_e is unchanged by eq. 60 (one common factor), so the cancellation
  survives the uncertainty. ``output_derivatives`` treats k as frozen at the current V
  (the k_dot Q = -k (V_dot/V) Q term is dropped: at most 5e-8 rad/s in the paper scenario).
* ``F_hat_h(x, de) = y'''(x, de0) + b(x)*(de - de0)``: the third derivative with every force
  at the held de0 except the pitching moment's c_e*de, which is what makes it affine in de
  (eq. 38) with slope b = (dy_dot/dalpha) * (qbar S cbar c_e / Iyy) < 0 and the closed-form
  inverse of eq. 41. The neglected part is the change of lift and drag with de over one
  step (a fast, left-half-plane zero for the synthetic output; see docs) and, for k != 0,
  the moment's growth with the dynamic pressure: -k Q''' carries -k qbar''(t) S cbar c_e de
  / Iyy, so the model's own slope of y''' is b - k q_de qbar''/qbar (under 1e-4 of b over the
  paper scenario, measured; tests/test_nominal.py).
* ``elevator_lift=False`` drops C_L^de from the controller's model altogether (the usual
  assumption that gives gamma relative degree 3); ``True`` keeps it (the plant's truth).
* gamma_d = arcsin((h_ref_dot - h_tilde/kappa_h)/V) and its first three derivatives from
  Taylor-jet arithmetic on the model's h, V derivatives and the reference's analytic ones.

Array-generic: with ``xp=hfv_plant.backend.NUMPY`` every state argument may be a (B,)
array (one entry per run of a batch); the scalar laws use the default ``SCALAR``.
"""
from __future__ import annotations

from typing import NamedTuple

from hfv_plant.backend import SCALAR
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, ModelParams, load_params


class AltitudeDerivatives(NamedTuple):
    """Time derivatives (1st, 2nd, 3rd) of the nominal rigid model with held inputs."""

    V1: float
    V2: float
    V3: float
    h1: float
    h2: float
    h3: float
    g1: float  # gamma
    g2: float
    g3: float
    Q1: float
    Q2: float
    Q3: float
    #: d(gamma_dot)/d(alpha) and d(Q_dot)/d(alpha): the path by which Q_dot reaches gamma'''
    G_alpha: float
    q_alpha: float
    #: d(Q_dot)/d(delta_e) = qbar S cbar c_e / Iyy
    q_de: float


class GammaDemand(NamedTuple):
    """gamma_d and its derivatives; ``clipped`` when the arcsin argument hit its bound."""

    value: float
    d1: float
    d2: float
    d3: float
    clipped: bool
    argument: float


class NominalModel:
    """The controllers' nominal rigid model (nominal coefficients, no flexible modes)."""

    def __init__(self, params: ModelParams | None = None, elevator_lift: bool = True, xp=SCALAR):
        p = params if params is not None else load_params()
        self.params = p
        self.xp = xp
        self.elevator_lift = bool(elevator_lift)
        self.m, self.Iyy, self.S, self.cbar = p.m, p.Iyy, p.S, p.cbar
        self.z_T, self.h0, self.rho0, self.hs, self.g = p.z_T, p.h0, p.rho0, p.hs, p.g
        self.use_coefficients(p.coefficient_vector())

    def use_coefficients(self, vector) -> None:
        """The model's coefficients from a vector in UNCERTAIN_COEFFICIENTS order (floats, or (B,)
        arrays): the nominal ones at construction; an oracle law's (``model: true``) the plant's
        own at each instant."""
        c = dict(zip(UNCERTAIN_COEFFICIENTS, vector))
        self.beta = tuple(c[f"beta{j}"] for j in range(1, 9))
        self.CLa, self.CL0 = c["CL_alpha"], c["CL_0"]
        self.CLde = c["CL_delta_e"] if self.elevator_lift else 0.0
        self.CLde_true = c["CL_delta_e"]
        self.CDa2, self.CDa, self.CDde2, self.CDde, self.CD0 = (
            c["CD_alpha2"], c["CD_alpha"], c["CD_delta_e2"], c["CD_delta_e"], c["CD_0"])
        self.CMa2, self.CMa, self.CM0, self.ce = c["CM_alpha2"], c["CM_alpha"], c["CM_0"], c["c_e"]

    # ------------------------------------------------------------------ common pieces
    def rho(self, h: float) -> float:
        return self.rho0 * self.xp.exp(-(h - self.h0) / self.hs)

    def synthetic_gain(self, V: float) -> float:
        """k(V) such that y = gamma - k Q has no delta_e in y_dot (uses the true C_L^de)."""
        return self.CLde_true * self.Iyy / (self.m * V * self.cbar * self.ce)

    # ------------------------------------------------------------------ velocity channel
    def velocity_affine(self, V, h, gamma, alpha, de0):
        """(a, b) with f_hat_V = a + b*Phi (eq. 1, nominal coefficients, held de0)."""
        b1, b2, b3, b4, b5, b6, b7, b8 = self.beta
        a2 = alpha * alpha
        a3 = a2 * alpha
        TPhi = b1 * a3 + b3 * a2 + b5 * alpha + b7
        T0 = b2 * a3 + b4 * a2 + b6 * alpha + b8
        qS = 0.5 * self.rho(h) * V * V * self.S
        D = qS * (self.CDa2 * a2 + self.CDa * alpha + (self.CDde2 * de0 + self.CDde) * de0 + self.CD0)
        ca = self.xp.cos(alpha)
        m = self.m
        return (T0 * ca - D) / m - self.g * self.xp.sin(gamma), TPhi * ca / m

    def f_hat_V(self, V, h, gamma, alpha, de0, Phi):
        a, b = self.velocity_affine(V, h, gamma, alpha, de0)
        return a + b * Phi

    def f_hat_V_inv(self, V, h, gamma, alpha, de0, v):
        """Phi such that f_hat_V(x, Phi) = v (eq. 16); b > 0 over the envelope."""
        a, b = self.velocity_affine(V, h, gamma, alpha, de0)
        return (v - a) / b

    # ------------------------------------------------------------------ altitude channel
    def altitude_derivatives(self, V, h, gamma, alpha, Q, Phi, de0) -> AltitudeDerivatives:
        """Exact 1st-3rd time derivatives of the nominal rigid model with (Phi, de0) held.

        Variables s = (V, h, gamma, alpha), s_dot = w = (F, H, G, Q - G), Q_dot = q(s), with
        F = V_dot, H = h_dot, G = gamma_dot. Then f_dot = grad f . s_dot and
        f_ddot = s_dot' Hess(f) s_dot + grad f . s_ddot for f in (F, H, G, q).
        """
        m, S, g, hs, Iyy = self.m, self.S, self.g, self.hs, self.Iyy
        b1, b2, b3, b4, b5, b6, b7, b8 = self.beta
        rho = self.rho(h)
        sin, cos = self.xp.sin, self.xp.cos
        sg, cg = sin(gamma), cos(gamma)
        sa, ca = sin(alpha), cos(alpha)
        t3, t2, t1, t0 = b1 * Phi + b2, b3 * Phi + b4, b5 * Phi + b6, b7 * Phi + b8
        T = ((t3 * alpha + t2) * alpha + t1) * alpha + t0
        T1 = (3.0 * t3 * alpha + 2.0 * t2) * alpha + t1
        T2 = 6.0 * t3 * alpha + 2.0 * t2
        # lift: A = S CL / 2m (linear in alpha); thrust components B = T sin(a)/m, E = T cos(a)/m
        A = S * (self.CLa * alpha + self.CL0 + self.CLde * de0) / (2.0 * m)
        A1 = S * self.CLa / (2.0 * m)
        B = T * sa / m
        B1 = (T1 * sa + T * ca) / m
        B2 = (T2 * sa + 2.0 * T1 * ca - T * sa) / m
        E = T * ca / m
        E1 = (T1 * ca - T * sa) / m
        E2 = (T2 * ca - 2.0 * T1 * sa - T * ca) / m
        # drag R = S CD / 2m, moment P = S cbar Cm / 2 Iyy, thrust moment Z T
        R = S * ((self.CDa2 * alpha + self.CDa) * alpha + (self.CDde2 * de0 + self.CDde) * de0 + self.CD0) / (2.0 * m)
        R1 = S * (2.0 * self.CDa2 * alpha + self.CDa) / (2.0 * m)
        R2 = S * 2.0 * self.CDa2 / (2.0 * m)
        kP = S * self.cbar / (2.0 * Iyy)
        P = kP * ((self.CMa2 * alpha + self.CMa) * alpha + self.CM0 + self.ce * de0)
        P1 = kP * (2.0 * self.CMa2 * alpha + self.CMa)
        P2 = kP * 2.0 * self.CMa2
        Z = self.z_T / Iyy
        V2 = V * V
        rV, rV2 = rho * V, rho * V2
        iV = 1.0 / V
        # F = E - rho V^2 R - g sin(gamma)
        F = E - rV2 * R - g * sg
        F_V, F_h, F_g, F_a = -2.0 * rV * R, rV2 * R / hs, -g * cg, E1 - rV2 * R1
        F_VV, F_Vh, F_Va = -2.0 * rho * R, 2.0 * rV * R / hs, -2.0 * rV * R1
        F_hh, F_ha, F_gg, F_aa = -rV2 * R / (hs * hs), rV2 * R1 / hs, g * sg, E2 - rV2 * R2
        # H = V sin(gamma)
        H = V * sg
        # G = rho V A + B/V - g cos(gamma)/V
        G = rV * A + B * iV - g * cg * iV
        G_V = rho * A - B * iV * iV + g * cg * iV * iV
        G_h = -rV * A / hs
        G_g = g * sg * iV
        G_a = rV * A1 + B1 * iV
        iV3 = iV * iV * iV
        G_VV = 2.0 * B * iV3 - 2.0 * g * cg * iV3
        G_Vh = -rho * A / hs
        G_Vg = -g * sg * iV * iV
        G_Va = rho * A1 - B1 * iV * iV
        G_hh = rV * A / (hs * hs)
        G_ha = -rV * A1 / hs
        G_gg = g * cg * iV
        G_aa = B2 * iV
        # q = Z T + rho V^2 P  (Q_dot)
        q = Z * T + rV2 * P
        q_V, q_h, q_a = 2.0 * rV * P, -rV2 * P / hs, Z * T1 + rV2 * P1
        q_VV, q_Vh, q_Va = 2.0 * rho * P, -2.0 * rV * P / hs, 2.0 * rV * P1
        q_hh, q_ha, q_aa = rV2 * P / (hs * hs), -rV2 * P1 / hs, Z * T2 + rV2 * P2

        # first derivatives
        w0, w1, w2, w3 = F, H, G, Q - G
        # second derivatives
        Fd = F_V * w0 + F_h * w1 + F_g * w2 + F_a * w3
        Hd = sg * w0 + V * cg * w2
        Gd = G_V * w0 + G_h * w1 + G_g * w2 + G_a * w3
        qd = q_V * w0 + q_h * w1 + q_a * w3
        s0, s1, s2, s3 = Fd, Hd, Gd, q - Gd  # s_ddot
        # third derivatives: w' Hess w + grad . s_ddot
        Fdd = (F_VV * w0 * w0 + F_hh * w1 * w1 + F_gg * w2 * w2 + F_aa * w3 * w3
               + 2.0 * (F_Vh * w0 * w1 + F_Va * w0 * w3 + F_ha * w1 * w3)
               + F_V * s0 + F_h * s1 + F_g * s2 + F_a * s3)
        Hdd = 2.0 * cg * w0 * w2 - V * sg * w2 * w2 + sg * s0 + V * cg * s2
        Gdd = (G_VV * w0 * w0 + G_hh * w1 * w1 + G_gg * w2 * w2 + G_aa * w3 * w3
               + 2.0 * (G_Vh * w0 * w1 + G_Vg * w0 * w2 + G_Va * w0 * w3 + G_ha * w1 * w3)
               + G_V * s0 + G_h * s1 + G_g * s2 + G_a * s3)
        qdd = (q_VV * w0 * w0 + q_hh * w1 * w1 + q_aa * w3 * w3
               + 2.0 * (q_Vh * w0 * w1 + q_Va * w0 * w3 + q_ha * w1 * w3)
               + q_V * s0 + q_h * s1 + q_a * s3)
        q_de = rV2 * kP * self.ce
        return AltitudeDerivatives(F, Fd, Fdd, H, Hd, Hdd, G, Gd, Gdd, q, qd, qdd, G_a, q_a, q_de)

    def strict_feedback_terms(self, V, h, gamma, alpha, Phi, de0):
        """(gamma_dot, its alpha-slope, Q_dot at de0, its alpha-slope, d Q_dot/d delta_e)."""
        m, S = self.m, self.S
        b1, b2, b3, b4, b5, b6, b7, b8 = self.beta
        rho = self.rho(h)
        sa, ca = self.xp.sin(alpha), self.xp.cos(alpha)
        t3, t2, t1, t0 = b1 * Phi + b2, b3 * Phi + b4, b5 * Phi + b6, b7 * Phi + b8
        T = ((t3 * alpha + t2) * alpha + t1) * alpha + t0
        T1 = (3.0 * t3 * alpha + 2.0 * t2) * alpha + t1
        A = S * (self.CLa * alpha + self.CL0 + self.CLde * de0) / (2.0 * m)
        rV = rho * V
        G = rV * A + T * sa / (m * V) - self.g * self.xp.cos(gamma) / V
        G_a = rV * S * self.CLa / (2.0 * m) + (T1 * sa + T * ca) / (m * V)
        kP = S * self.cbar / (2.0 * self.Iyy)
        rV2 = rV * V
        q = self.z_T * T / self.Iyy + rV2 * kP * ((self.CMa2 * alpha + self.CMa) * alpha + self.CM0 + self.ce * de0)
        q_a = self.z_T * T1 / self.Iyy + rV2 * kP * (2.0 * self.CMa2 * alpha + self.CMa)
        return G, G_a, q, q_a, rV2 * kP * self.ce

    def output_derivatives(self, d: AltitudeDerivatives, k: float):
        """(y_dot, y_ddot, y''' at de0, b = dF_hat_h/d de) for y = gamma - k Q."""
        b = (d.G_alpha - k * d.q_alpha) * d.q_de
        return d.g1 - k * d.Q1, d.g2 - k * d.Q2, d.g3 - k * d.Q3, b

    @staticmethod
    def F_hat_h(y3_at_de0: float, b: float, de0: float, de: float) -> float:
        """Eq. 38: nominal y''' as an affine function of delta_e."""
        return y3_at_de0 + b * (de - de0)

    @staticmethod
    def F_hat_h_inv(y3_at_de0: float, b: float, de0: float, v: float) -> float:
        """Eq. 41: delta_e such that F_hat_h = v (b < 0 since c_e < 0)."""
        return de0 + (v - y3_at_de0) / b

    # ------------------------------------------------------------------ gamma_d
    @staticmethod
    def gamma_demand(h_jet, V_jet, href_jet, kappa: float, arg_limit: float, xp=SCALAR) -> GammaDemand:
        """gamma_d = arcsin(u), u = (h_ref_dot - (h - h_ref)/kappa)/V, with 3 derivatives.

        ``h_jet`` = (h, h', h'', h'''), ``V_jet`` likewise, ``href_jet`` = (h_ref, ..., h_ref'''').
        |u| is clipped at ``arg_limit``; while clipped gamma_d is held (its derivatives are 0).
        """
        ik = 1.0 / kappa
        n0 = href_jet[1] - (h_jet[0] - href_jet[0]) * ik
        n1 = href_jet[2] - (h_jet[1] - href_jet[1]) * ik
        n2 = href_jet[3] - (h_jet[2] - href_jet[2]) * ik
        n3 = href_jet[4] - (h_jet[3] - href_jet[3]) * ik
        V0, V1, V2, V3 = V_jet
        iV = 1.0 / V0
        u_raw = n0 * iV
        clipped = (u_raw > arg_limit) | (u_raw < -arg_limit)
        u0 = xp.clip(u_raw, -arg_limit, arg_limit)   # the derivatives below are 0 where clipped
        u1 = (n1 - u0 * V1) * iV
        u2 = (n2 - 2.0 * u1 * V1 - u0 * V2) * iV
        u3 = (n3 - 3.0 * u2 * V1 - 3.0 * u1 * V2 - u0 * V3) * iV
        r = 1.0 / xp.sqrt(1.0 - u0 * u0)
        r3 = r * r * r
        d1 = r * u1
        d2 = r * u2 + u0 * u1 * u1 * r3
        d3 = r * u3 + 3.0 * u0 * u1 * u2 * r3 + u1 ** 3 * r3 + 3.0 * u0 * u0 * u1 ** 3 * r3 * r * r
        w = xp.where
        return GammaDemand(xp.asin(u0), w(clipped, 0.0, d1), w(clipped, 0.0, d2), w(clipped, 0.0, d3),
                           clipped, u_raw)
