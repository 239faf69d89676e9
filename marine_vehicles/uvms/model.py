"""Pinocchio model of the planar floating-base UVMS (seed 003 eq. (1)-(10); README.md, "Model").

Joints PX, PY, RZ (the base: world x, world y up, pitch theta0 in the vertical plane), then two RZ
links with relative angles; gravity along -y.  q = v-coordinates = [x, y, theta0, theta1, theta2]
(nq = nv = 5, world-frame base velocities; JointModelPlanar is avoided because its velocities are
body-frame and nq != nv).

Variants (one parameter): ``replica`` = rigid body + gravity only, which reproduces the paper's
open-loop figures; ``physical`` = plus buoyancy rho V g at each box centre, strip-theory drag
1/2 rho Cd h |v_n| v_n on every projected face, and a ballast mass at the base centre that makes the
whole system neutrally buoyant.  ``scale`` multiplies masses, inertias, volumes and Cd (0.85: the
controllers' nominal model).

Equation of motion (eq. (7) with the hydrodynamic terms as generalized forces):
M(q) q_ddot + C(q, q_dot) q_dot + g(q) = tau + Q_hydro(q, q_dot) - d(t).

The controllers' nominal model is this model at ``scale`` 0.85; it is the
:class:`~controller_nodes.multibody_models.MultibodyModel` the laws are written against (gains given in
the paper's order, converted by :meth:`UVMSModel.from_parameter_order`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from marine_msgs_py.errors import ParameterError
from marine_vehicles.uvms.description import BoxBody, UVMSDescription, model_from_paper, paper_from_model

__all__ = ["VARIANTS", "UVMSModel", "check_variant"]

VARIANTS = ("replica", "physical")


def check_variant(variant: str) -> str:
    """``variant`` if it names a plant variant; ParameterError naming the rule otherwise."""
    if variant not in VARIANTS:
        msg = f"parameter 'variant' = {variant!r} breaks the rule variant in {VARIANTS}"
        raise ParameterError(msg)
    return variant


def _box_inertia(body: BoxBody, mass: float) -> pin.Inertia:
    lx, ly, lz = body.lx, body.ly, body.lz
    inertia = np.diag([ly * ly + lz * lz, lx * lx + lz * lz, lx * lx + ly * ly]) * mass / 12.0
    return pin.Inertia(mass, np.array([body.com_x, 0.0, 0.0]), inertia)


class UVMSModel:
    """Rigid-body model (Pinocchio) plus the hydrodynamic generalized forces of one variant.

    Buffers (pinocchio ``data``, strip arrays) are built once and reused on every call.
    """

    def __init__(self, description: UVMSDescription, *, variant: str = "physical", scale: float = 1.0) -> None:
        check_variant(variant)
        if not (math.isfinite(scale) and scale > 0.0):
            msg = f"parameter 'scale' = {scale} breaks the rule scale > 0"
            raise ParameterError(msg)
        self.description = description
        self.variant = variant
        self.scale = scale
        d = description
        self.ballast = scale * d.neutral_ballast if variant == "physical" else 0.0
        model = pin.Model()
        model.name = "uvms"
        jx = model.addJoint(0, pin.JointModelPX(), pin.SE3.Identity(), "base_x")
        jy = model.addJoint(jx, pin.JointModelPY(), pin.SE3.Identity(), "base_y")
        j0 = model.addJoint(jy, pin.JointModelRZ(), pin.SE3.Identity(), "base_pitch")
        model.appendBodyToJoint(j0, _box_inertia(d.base, scale * d.base.mass), pin.SE3.Identity())
        if self.ballast > 0.0:  # a point mass at the base centre: mass, no rotational inertia
            model.appendBodyToJoint(j0, pin.Inertia(self.ballast, np.zeros(3), np.zeros((3, 3))), pin.SE3.Identity())
        offset = d.joint1_offset
        parent = j0
        for link in d.links:
            placement = pin.SE3(np.eye(3), np.array([offset, 0.0, 0.0]))
            joint = model.addJoint(parent, pin.JointModelRZ(), placement, link.name)
            model.appendBodyToJoint(joint, _box_inertia(link, scale * link.mass), pin.SE3.Identity())
            parent, offset = joint, link.lx
        model.gravity = pin.Motion(np.array([0.0, -d.gravity, 0.0]), np.zeros(3))  # vertical plane: -y
        self.model = model
        self.data = model.createData()
        self._build_strips()

    @property
    def nv(self) -> int:
        """Number of generalized coordinates (5)."""
        return int(self.model.nv)

    @staticmethod
    def from_parameter_order(values: Sequence[float] | np.ndarray) -> np.ndarray:
        """A vector in the paper's order [theta0, theta1, theta2, x, y] (gains, set points), in model order."""
        return model_from_paper(values)

    @staticmethod
    def to_parameter_order(values: Sequence[float] | np.ndarray) -> np.ndarray:
        """A model-order vector in the paper's order."""
        return paper_from_model(values)

    # --- rigid body ------------------------------------------------------------------------------

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q), symmetrized (Pinocchio 3 fills only the upper triangle)."""
        m = pin.crba(self.model, self.data, q)
        return np.triu(m) + np.triu(m, 1).T

    def coriolis_matrix(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """C(q, q_dot) of Pinocchio (M_dot - 2C skew-symmetric)."""
        return pin.computeCoriolisMatrix(self.model, self.data, q, v).copy()

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """g(q) (weight only; buoyancy is in :meth:`hydro_forces`)."""
        return pin.computeGeneralizedGravity(self.model, self.data, q).copy()

    def forward_dynamics(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """q_ddot for the generalized force ``tau`` (hydrodynamics added here)."""
        return pin.aba(self.model, self.data, q, v, tau + self.hydro_forces(q, v))

    def inverse_dynamics(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """tau = M a + C q_dot + g - Q_hydro (one RNEA call)."""
        return pin.rnea(self.model, self.data, q, v, a) - self.hydro_forces(q, v)

    # --- hydrodynamics (physical variant) -------------------------------------------------------

    def _build_strips(self) -> None:
        """Strip points of every projected face, folded into two constant matrices.

        Each box has two projected faces in the plane: normal to its x axis (strips along y over ly)
        and normal to its y axis (strips along x over lx), both of height lz.  A strip at r (body
        frame) with normal n sees v_n = n . v_local + w_b (r_x n_y - r_y n_x); the normal velocity and
        the moment arm do not depend on where along the normal the strip sits, so the points lie on
        the box's centre lines.  With body rates stacked as [u_0..u_2, v_0..v_2, w_0..w_2] (body-frame
        velocities of the body origins, angular rates), v_n = G @ rates and the body-frame resultants
        [F_x0..F_x2, F_y0..F_y2, M_0..M_2] (moment about the body origin) = S @ f, with
        f = -1/2 rho Cd lz ds |v_n| v_n.  Vectorised: one pass over all strips per call.
        """
        d = self.description
        n = d.strips_per_face
        frac = (np.arange(n) + 0.5) / n - 0.5
        select, resultant, weight = [], [], []
        for b, body in enumerate(d.bodies):
            coeff = 0.5 * d.water_density * self.scale * d.drag_coefficient * body.lz
            faces = (
                (0, [(body.com_x, y) for y in frac * body.ly], body.ly),
                (1, [(body.com_x + x, 0.0) for x in frac * body.lx], body.lx),
            )
            for axis, points, span in faces:
                for rx, ry in points:
                    arm = rx if axis == 1 else -ry  # r_x n_y - r_y n_x
                    g_row = np.zeros(9)
                    g_row[3 * axis + b] = 1.0
                    g_row[6 + b] = arm
                    s_col = np.zeros(9)
                    s_col[3 * axis + b] = 1.0
                    s_col[6 + b] = arm
                    select.append(g_row)
                    resultant.append(s_col)
                    weight.append(-coeff * span / n)
        self._strip_select = np.array(select)  # (N, 9)
        self._strip_resultant = np.array(resultant).T  # (9, N)
        self._strip_weight = np.array(weight)
        self._buoyancy = tuple(self.scale * d.water_density * b.volume * d.gravity for b in d.bodies)
        self._centre_x = tuple(b.com_x for b in d.bodies)
        if self._centre_x[0] != 0.0:
            msg = "vehicle description: the base box must be centred on the base frame"
            raise ParameterError(msg)
        self._arms = (d.joint1_offset, d.link_lengths[0])

    def hydro_forces(self, q: Sequence[float] | np.ndarray, v: Sequence[float] | np.ndarray) -> np.ndarray:
        """Q_hydro = buoyancy + strip-theory drag as generalized forces (zeros for ``replica``).

        Written out for the three bodies in plain floats around one vectorised pass over the strips
        (numpy's per-call overhead, not arithmetic, dominates a call of this size).
        """
        if self.variant == "replica":
            return np.zeros(5)
        x, y, t0, t1, t2 = q.tolist() if isinstance(q, np.ndarray) else q
        xd, yd, w0, w1, w2 = v.tolist() if isinstance(v, np.ndarray) else v
        l0, l1 = self._arms
        p1, p2 = t0 + t1, t0 + t1 + t2
        r1, r2 = w0 + w1, w0 + w1 + w2
        c0, s0, c1, s1, c2, s2 = math.cos(t0), math.sin(t0), math.cos(p1), math.sin(p1), math.cos(p2), math.sin(p2)
        d1x, d1y = l0 * c0, l0 * s0  # o1 - o0
        d2x, d2y = l1 * c1, l1 * s1  # o2 - o1
        v1x, v1y = xd - w0 * d1y, yd + w0 * d1x  # origin velocities
        v2x, v2y = v1x - r1 * d2y, v1y + r1 * d2x
        rates = (
            c0 * xd + s0 * yd,
            c1 * v1x + s1 * v1y,
            c2 * v2x + s2 * v2y,
            c0 * yd - s0 * xd,
            c1 * v1y - s1 * v1x,
            c2 * v2y - s2 * v2x,
            w0,
            r1,
            r2,
        )
        vn = self._strip_select @ rates
        fx0, fx1, fx2, fy0, fy1, fy2, m0, m1, m2 = (
            self._strip_resultant @ (self._strip_weight * np.abs(vn) * vn)
        ).tolist()
        b0, b1, b2 = self._buoyancy
        _, a1, a2 = self._centre_x
        # world forces (buoyancy up at the box centres) and moments about each body origin
        f0x, f0y = c0 * fx0 - s0 * fy0, s0 * fx0 + c0 * fy0 + b0
        f1x, f1y = c1 * fx1 - s1 * fy1, s1 * fx1 + c1 * fy1 + b1
        f2x, f2y = c2 * fx2 - s2 * fy2, s2 * fx2 + c2 * fy2 + b2
        m1 += a1 * c1 * b1
        m2 += a2 * c2 * b2
        q2 = m2
        q1 = m1 + q2 + d2x * f2y - d2y * f2x
        q0 = m0 + q1 + d1x * (f1y + f2y) - d1y * (f1x + f2x)
        return np.array((f0x + f1x + f2x, f0y + f1y + f2y, q0, q1, q2))
