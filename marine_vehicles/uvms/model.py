"""Pinocchio model of the planar floating-base UVMS (seed 003 eq. (1)-(10), SPEC 8.5).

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
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
import pinocchio as pin

from marine_msgs_py.errors import ParameterError
from marine_vehicles.uvms.description import BoxBody, UVMSDescription

__all__ = ["VARIANTS", "UVMSModel"]

VARIANTS = ("replica", "physical")


def _box_inertia(body: BoxBody, mass: float) -> pin.Inertia:
    lx, ly, lz = body.lx, body.ly, body.lz
    inertia = np.diag([ly * ly + lz * lz, lx * lx + lz * lz, lx * lx + ly * ly]) * mass / 12.0
    return pin.Inertia(mass, np.array([body.com_x, 0.0, 0.0]), inertia)


class UVMSModel:
    """Rigid-body model (Pinocchio) plus the hydrodynamic generalized forces of one variant.

    Buffers (pinocchio ``data``, strip arrays) are built once and reused on every call.
    """

    def __init__(self, description: UVMSDescription, *, variant: str = "physical", scale: float = 1.0) -> None:
        if variant not in VARIANTS:
            msg = f"parameter 'variant' = {variant!r} breaks the rule variant in {VARIANTS}"
            raise ParameterError(msg)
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
        if self.ballast > 0.0:   # a point mass at the base centre: mass, no rotational inertia
            model.appendBodyToJoint(j0, pin.Inertia(self.ballast, np.zeros(3), np.zeros((3, 3))), pin.SE3.Identity())
        offset = d.joint1_offset
        parent = j0
        for link in d.links:
            placement = pin.SE3(np.eye(3), np.array([offset, 0.0, 0.0]))
            joint = model.addJoint(parent, pin.JointModelRZ(), placement, link.name)
            model.appendBodyToJoint(joint, _box_inertia(link, scale * link.mass), pin.SE3.Identity())
            parent, offset = joint, link.lx
        model.gravity = pin.Motion(np.array([0.0, -d.gravity, 0.0]), np.zeros(3))   # vertical plane: -y
        self.model = model
        self.data = model.createData()
        self._build_strips()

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
            faces = ((0, [(body.com_x, y) for y in frac * body.ly], body.ly),
                     (1, [(body.com_x + x, 0.0) for x in frac * body.lx], body.lx))
            for axis, points, span in faces:
                for rx, ry in points:
                    arm = rx if axis == 1 else -ry          # r_x n_y - r_y n_x
                    g_row = np.zeros(9)
                    g_row[3 * axis + b] = 1.0
                    g_row[6 + b] = arm
                    s_col = np.zeros(9)
                    s_col[3 * axis + b] = 1.0
                    s_col[6 + b] = arm
                    select.append(g_row)
                    resultant.append(s_col)
                    weight.append(-coeff * span / n)
        self._strip_select = np.array(select)            # (N, 9)
        self._strip_resultant = np.array(resultant).T    # (9, N)
        self._strip_weight = np.array(weight)
        self._buoyancy = tuple(self.scale * d.water_density * b.volume * d.gravity for b in d.bodies)
        self._centre_x = tuple(b.com_x for b in d.bodies)
        self._arms = (d.joint1_offset, d.link_lengths[0])

    def body_frames(self, q: Sequence[float], v: Sequence[float]) -> list[tuple[float, ...]]:
        """Per body (base, link 1, link 2): (cos phi, sin phi, o_x, o_y, v_ox, v_oy, w), world frame."""
        x, y, t0, t1, t2 = (float(a) for a in q)
        xd, yd, w0, w1, w2 = (float(a) for a in v)
        phis = (t0, t0 + t1, t0 + t1 + t2)
        rates = (w0, w0 + w1, w0 + w1 + w2)
        frames = []
        ox, oy, vx, vy = x, y, xd, yd
        for b in range(3):
            c, s = math.cos(phis[b]), math.sin(phis[b])
            frames.append((c, s, ox, oy, vx, vy, rates[b]))
            if b < 2:
                arm = self._arms[b]
                ox, oy = ox + arm * c, oy + arm * s
                vx, vy = vx - rates[b] * arm * s, vy + rates[b] * arm * c
        return frames

    def hydro_forces(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Q_hydro = buoyancy + strip-theory drag as generalized forces (zeros for ``replica``)."""
        if self.variant == "replica":
            return np.zeros(5)
        frames = self.body_frames(q, v)
        rates = [c * vx + s * vy for c, s, _, _, vx, vy, _ in frames]
        rates += [c * vy - s * vx for c, s, _, _, vx, vy, _ in frames]
        rates += [f[6] for f in frames]
        vn = self._strip_select @ rates
        local = (self._strip_resultant @ (self._strip_weight * np.abs(vn) * vn)).tolist()
        forces = []                                  # world force and moment about the body origin
        for b, (c, s, *_rest) in enumerate(frames):
            fx_l, fy_l, moment = local[b], local[3 + b], local[6 + b]
            up = self._buoyancy[b]
            forces.append((c * fx_l - s * fy_l, s * fx_l + c * fy_l + up, moment + self._centre_x[b] * c * up))
        out = [sum(f[0] for f in forces), sum(f[1] for f in forces), 0.0, 0.0, 0.0]
        for j in range(3):                           # moment about joint j's axis of the bodies it moves
            oxj, oyj = frames[j][2], frames[j][3]
            out[2 + j] = sum(m + (frames[b][2] - oxj) * fy - (frames[b][3] - oyj) * fx
                             for b, (fx, fy, m) in enumerate(forces) if b >= j)
        return np.array(out)
