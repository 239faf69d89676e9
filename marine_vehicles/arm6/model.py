"""Pinocchio models of the SPEC 8.4 arm and its hydrodynamics (seed 000 section 2, our definition).

* :func:`build_model` builds the rigid-body model in code (``JointModelRZ`` per joint at the DH
  placement of SPEC 8.4, ``appendBodyToJoint`` with a uniform solid cylinder, ``armature``, a tool
  frame).  Buoyancy is reduced gravity g (1 - rho_w / rho_a) (seed 000 eq. (11)): the centre of
  buoyancy of a uniform cylinder is its centre of mass.
* :class:`MorisonDrag`: 1/2 rho Cd D |v_n| v_n per unit length on the velocity normal to each link
  axis (seed 000 eq. (12), Cd = 1.1, D = 2 r), integrated with Gauss-Legendre points; all 24
  points in one vectorised pass (linear maps precomputed), returned as one wrench per body.
* :func:`added_mass_inertias`: Cm rho V in the two normal directions, m_a L^2 / 12 about the two
  normal axes, nothing axial, at the cylinder centre, moved to the joint frame (6x6 each).
* :class:`Arm6Dynamics`: forward dynamics of the true arm.  ``exact`` (reference plant):
  M = CRBA + sum J_i^T A_i J_i with the Kirchhoff bias A_i a_i + v_i x* A_i v_i, a 6x6 Cholesky
  solve.  Computed as: each A_i = (a rigid-body inertia: mass m_a and the rotational added
  inertia at the cylinder centre) - m_a r_i r_i^T (the axial mass that a rigid body would have
  and the fluid lacks, r_i = [a_i, c_i x a_i]).  Pinocchio's CRBA and RNEA take the rigid part
  exactly (link inertias + it, gravity g (rho_a - rho_w) / (rho_a + Cm rho_w) so the weight stays
  m g (1 - rho_w / rho_a)); the rank-1 axial remainders are six rows.  ``augmented`` (fast
  variant): link inertias augmented isotropically by Cm rho_w / rho_a and gravity
  g (rho_a - rho_w) / (rho_a + Cm rho_w), one ABA with the drag as J^T f (M overstated by
  5.5-12.5 %, SPEC 8.4).
* :func:`nominal_model`: the controllers' model (rigid body, masses / inertias / armature x 0.8,
  reduced gravity, no hydrodynamics).
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
import pinocchio as pin

from marine_vehicles.arm6.description import Arm6Description

__all__ = [
    "ADDED_MASS_MODES", "Arm6Dynamics", "MorisonDrag", "TOOL_FRAME", "added_mass_inertias", "added_mass_rigid_part",
    "build_model",
    "nominal_model", "dh_placement",
]

TOOL_FRAME = "tool"
ADDED_MASS_MODES = ("exact", "augmented")
_LOCAL = pin.ReferenceFrame.LOCAL


def dh_placement(a: float, alpha: float, d: float) -> pin.SE3:
    """Tz(d) Tx(a) Rx(alpha): where joint i+1 sits in the joint-i frame (SPEC 8.4)."""
    ca, sa = math.cos(alpha), math.sin(alpha)
    rotation = np.array([[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]])
    return pin.SE3(rotation, np.array([a, 0.0, d]))


def _cylinder_inertia(mass: float, radius: float, length: float, axis: tuple[float, ...],
                      centre: tuple[float, ...]) -> pin.Inertia:
    """Uniform solid cylinder with its axis along ``axis`` (x, y or z of the joint frame)."""
    axial = 0.5 * mass * radius * radius
    transverse = mass * (3.0 * radius * radius + length * length) / 12.0
    a = np.asarray(axis)
    rotational = transverse * (np.eye(3) - np.outer(a, a)) + axial * np.outer(a, a)
    return pin.Inertia(mass, np.asarray(centre, dtype=float), rotational)


def added_mass_rigid_part(description: Arm6Description, i: int) -> pin.Inertia:
    """The rigid-body-shaped part of link ``i``'s added mass: mass m_a and m_a L^2 / 12 about the
    two normal axes at the cylinder centre.  It exceeds the added mass by m_a along the axis only."""
    desc = description
    m_a = desc.added_mass_coefficient * desc.water_density * desc.volumes[i]
    a = np.asarray(desc.axis[i])
    rotational = m_a * desc.length[i] ** 2 / 12.0 * (np.eye(3) - np.outer(a, a))
    return pin.Inertia(m_a, np.asarray(desc.centre[i], dtype=float), rotational)


def build_model(description: Arm6Description, *, scale: float = 1.0, added_mass_ratio: float = 0.0,
                gravity: float | None = None, added_rigid_part: bool = False) -> pin.Model:
    """The rigid-body arm in Pinocchio, built in code.

    ``scale`` multiplies masses, inertias and armature (the nominal model uses 0.8);
    ``added_mass_ratio`` augments every link inertia isotropically by that fraction (the fast
    variant); ``added_rigid_part`` adds :func:`added_mass_rigid_part` to every link (the exact
    plant); ``gravity`` (m/s^2, along -z of the base) defaults to the reduced gravity.
    """
    desc = description
    model = pin.Model()
    model.name = desc.name
    parent = 0
    placement = pin.SE3.Identity()
    factor = scale * (1.0 + added_mass_ratio)
    for i in range(6):
        joint = model.addJoint(parent, pin.JointModelRZ(), placement, desc.joints[i])
        inertia = _cylinder_inertia(factor * desc.masses[i], desc.radius[i], desc.length[i], desc.axis[i],
                                    desc.centre[i])
        if added_rigid_part:
            inertia = inertia + added_mass_rigid_part(desc, i)
        model.appendBodyToJoint(joint, inertia, pin.SE3.Identity())
        model.addFrame(pin.Frame(f"link{i + 1}", joint, 0, pin.SE3.Identity(), pin.FrameType.BODY))
        placement = dh_placement(desc.dh_a[i], desc.dh_alpha[i], desc.dh_d[i])
        parent = joint
    model.addFrame(pin.Frame(TOOL_FRAME, parent, 0, pin.SE3(np.eye(3), np.asarray(desc.tool_offset, dtype=float)),
                             pin.FrameType.OP_FRAME))
    model.armature = scale * np.asarray(desc.armature, dtype=float)
    limit = desc.joint_limit
    model.lowerPositionLimit = -limit * np.ones(6)
    model.upperPositionLimit = limit * np.ones(6)
    model.effortLimit = np.asarray(desc.torque_limit, dtype=float)
    g = desc.reduced_gravity if gravity is None else gravity
    model.gravity = pin.Motion(np.array([0.0, 0.0, -g]), np.zeros(3))
    return model


def nominal_model(description: Arm6Description) -> pin.Model:
    """The controllers' model (SPEC 8.4): rigid body x ``nominal_scale``, reduced gravity, no fluid."""
    return build_model(description, scale=description.nominal_scale)


def _skew(p: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def _twist_to_point(p: np.ndarray) -> np.ndarray:
    """3x6 map of a body twist (v, w) at the frame origin to the velocity of point p: v - [p]x w."""
    return np.hstack([np.eye(3), -_skew(p)])


def added_mass_inertias(description: Arm6Description) -> np.ndarray:
    """(6, 6, 6): each link's added-mass matrix at its joint-frame origin, (linear, angular) order.

    At the cylinder centre in the cylinder's frame: m_a = Cm rho_w V in the two normal directions
    and m_a L^2 / 12 about the two normal axes, nothing axial (SPEC 8.4).
    """
    desc = description
    out = np.zeros((6, 6, 6))
    for i in range(6):
        m_a = desc.added_mass_coefficient * desc.water_density * desc.volumes[i]
        a = np.asarray(desc.axis[i])
        normal = np.eye(3) - np.outer(a, a)
        at_centre = np.zeros((6, 6))
        at_centre[:3, :3] = m_a * normal
        at_centre[3:, 3:] = m_a * desc.length[i] ** 2 / 12.0 * normal
        shift = np.eye(6)
        shift[:3, :] = _twist_to_point(np.asarray(desc.centre[i], dtype=float))   # twist at origin -> at centre
        out[i] = shift.T @ at_centre @ shift
    return out


def _normal_plane(axis: np.ndarray) -> np.ndarray:
    """(3, 2) orthonormal basis of the plane normal to the unit ``axis``."""
    helper = np.eye(3)[int(np.argmin(np.abs(axis)))]
    first = np.cross(axis, helper)
    first /= np.linalg.norm(first)
    return np.column_stack([first, np.cross(axis, first)])


class MorisonDrag:
    """Morison drag of the six links by Gauss-Legendre strip integration, all points in one pass.

    For point k on link b at p_k (joint frame) with axis a and normal-plane basis E (3x2):
    v_n = E^T (v_b - [p_k]x w_b) (the normal velocity in two coordinates), force
    F_k = -c_k |v_n| E v_n with c_k = 1/2 rho Cd (2 r) w_k L / 2, wrench at the joint origin
    (F_k, p_k x F_k).  Both linear maps are stacked into block matrices (the first coordinates of
    all points, then the second ones), so one call is two matrix products and a few element-wise
    operations whatever the number of points.  ``scale`` = 0 turns the drag off (exact zeros).
    """

    def __init__(self, description: Arm6Description, points: int | None = None, *, scale: float = 1.0) -> None:
        desc = description
        n = desc.gauss_points if points is None else int(points)
        if n < 1:
            msg = f"Gauss points per link = {n} must be >= 1"
            raise ValueError(msg)
        nodes, weights = np.polynomial.legendre.leggauss(n)
        self.points_per_link = n
        count = 6 * n
        #: (2 * points, 36): stacked twists -> normal velocities (first coordinates, then second ones)
        self.normal_velocity = np.zeros((2 * count, 36))
        self._wrench = np.zeros((36, 2 * count))          # point forces (same layout) -> body wrenches
        coefs = []
        for b in range(6):
            a = np.asarray(desc.axis[b], dtype=float)
            centre = np.asarray(desc.centre[b], dtype=float)
            plane = _normal_plane(a)
            half = 0.5 * desc.length[b]
            for j, (s, w) in enumerate(zip(nodes, weights)):
                k = b * n + j
                to_point = _twist_to_point(centre + s * half * a)
                for c in range(2):
                    self.normal_velocity[c * count + k, 6 * b:6 * b + 6] = plane[:, c] @ to_point
                    self._wrench[6 * b:6 * b + 6, c * count + k] = to_point.T @ plane[:, c]
                coefs.append(-0.5 * desc.water_density * desc.drag_coefficient * 2.0 * desc.radius[b] * w * half)
        self._coef = scale * np.array(coefs)
        self._count = count

    def wrenches_from_normal_velocities(self, normal_velocities: np.ndarray) -> np.ndarray:
        """(36,) drag wrenches for the (2 * points,) ``normal_velocity @ twists``."""
        n = self._count
        speed = np.hypot(normal_velocities[:n], normal_velocities[n:])
        return self._wrench.dot((normal_velocities.reshape(2, n) * (self._coef * speed)).ravel())

    def wrenches(self, twists: np.ndarray) -> np.ndarray:
        """(36,) drag wrench (force, moment) on each body at its joint origin, joint frame, stacked.

        ``twists``: (36,) twist (v, w) of each body in its own joint frame, stacked (still water).
        """
        return self.wrenches_from_normal_velocities(self.normal_velocity.dot(twists))


def _force_cross_basis() -> np.ndarray:
    """(6, 36) linear map V -> vec(crf(V)), crf(v, w) = [[w x, 0], [v x, w x]] (Featherstone's x*)."""
    basis = np.zeros((6, 36))
    for j in range(6):
        unit = np.zeros(6)
        unit[j] = 1.0
        v, w = unit[:3], unit[3:]
        crf = np.zeros((6, 6))
        crf[:3, :3] = _skew(w)
        crf[3:, :3] = _skew(v)
        crf[3:, 3:] = _skew(w)
        basis[j] = crf.ravel()
    return basis


def _block_diagonal(blocks: np.ndarray) -> np.ndarray:
    out = np.zeros((36, 36))
    for i in range(6):
        out[6 * i:6 * i + 6, 6 * i:6 * i + 6] = blocks[i]
    return out


def _axial_remainder(description: Arm6Description) -> tuple[np.ndarray, np.ndarray]:
    """(R (6, 36), K (36, 36)) of the axial remainders of the six links.

    Link i's added mass is its rigid part minus m_a r_i r_i^T, r_i = [a_i, c_i x a_i] (the
    axial velocity of the cylinder centre is r_i . V_i).  R stacks the rows sqrt(m_a) r_i (so
    the remainders are blockdiag(R_i^T R_i)); K = blockdiag(sqrt(m_a) K_i) with K_i V = V x* r_i.
    The Kirchhoff wrench of the remainder on body i, with the sign the fluid puts on the body, is
    R_i^T (R_i a_i) + (R_i V_i) K_i V_i (a_i the bias acceleration; R_i J_i q_ddot goes to M).
    """
    desc = description
    rows, cross = np.zeros((6, 36)), np.zeros((36, 36))
    for i in range(6):
        root = math.sqrt(desc.added_mass_coefficient * desc.water_density * desc.volumes[i])
        a = np.asarray(desc.axis[i], dtype=float)
        moment = np.cross(np.asarray(desc.centre[i], dtype=float), a)
        block = slice(6 * i, 6 * i + 6)
        rows[i, block] = root * np.concatenate([a, moment])
        k_i = np.zeros((6, 6))                       # crf(v, w) (f, n) = (w x f, v x f + w x n)
        k_i[:3, 3:] = -_skew(a)
        k_i[3:, :3] = -_skew(a)
        k_i[3:, 3:] = -_skew(moment)
        cross[block, block] = root * k_i
    return rows, cross


_BODIES = range(1, 7)


class Arm6Dynamics:
    """Forward dynamics of the true arm: rigid body + reduced gravity + drag + added mass.

    ``added_mass``: ``"exact"`` (reference plant) or ``"augmented"`` (fast variant); ``drag``
    turns the Morison drag off (model tests).  :meth:`acceleration` returns q_ddot for the joint
    torques ``tau`` actually applied (saturated command - friction + disturbance).

    The link wrenches (drag, and the Kirchhoff bias of the axial added-mass remainder) enter as
    J_i^T f_i, which is what RNEA / ABA do with ``fext``: it saves building six ``pin.Force``
    objects per call.  :meth:`acceleration_with_fext` is the slow reference (the whole added mass
    A_i as Kirchhoff wrenches through ``fext`` on the plain rigid model, a generic solve), tested
    against the fast path.
    """

    def __init__(self, description: Arm6Description, *, added_mass: Literal["exact", "augmented"] = "exact",
                 drag: bool = True) -> None:
        if added_mass not in ADDED_MASS_MODES:
            msg = f"added_mass = {added_mass!r} must be one of {ADDED_MASS_MODES}"
            raise ValueError(msg)
        desc = description
        self.description = desc
        self.added_mass = added_mass
        self.drag_on = drag
        heavy_gravity = desc.gravity * (desc.arm_density - desc.water_density) / (
            desc.arm_density + desc.added_mass_coefficient * desc.water_density)
        if added_mass == "exact":
            self.model = build_model(desc, added_rigid_part=True, gravity=heavy_gravity)
        else:
            ratio = desc.added_mass_coefficient * desc.water_density / desc.arm_density
            self.model = build_model(desc, added_mass_ratio=ratio, gravity=heavy_gravity)
        self.data = self.model.createData()
        self.rigid_model = build_model(desc)                              # the reference path's model
        self._rigid_data = self.rigid_model.createData()
        self.drag = MorisonDrag(desc, scale=1.0 if drag else 0.0)
        self.added_inertia = added_mass_inertias(desc)                 # (6, 6, 6)
        self._added_block = _block_diagonal(self.added_inertia)         # (36, 36)
        self._crf_basis = _force_cross_basis()
        self._axial_rows, axial_cross = _axial_remainder(desc)
        self._axial_block = self._axial_rows.T.dot(self._axial_rows)          # blockdiag(m_a r_i r_i^T)
        #: twists -> [normal velocities of the drag points; K V; m_a u per wrench entry], one product
        self._lift = np.vstack([self.drag.normal_velocity, axial_cross, np.repeat(self._axial_rows, 6, axis=0)])
        self._drag_rows = self.drag.normal_velocity.shape[0]
        self._zero = np.zeros(6)
        self.tool_frame = self.model.getFrameId(TOOL_FRAME)

    # --- pieces ---------------------------------------------------------------------------
    def jacobians(self, q: np.ndarray) -> np.ndarray:
        """(36, 6) body Jacobians J_i (LOCAL) stacked; twists = J @ v."""
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        return np.concatenate([pin.getJointJacobian(model, data, i, _LOCAL) for i in _BODIES])

    def _jacobians_and_rates(self, model: pin.Model, data: pin.Data, q: np.ndarray,
                             v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(J (36, 6), J_dot v (36,)): body Jacobians and bias accelerations (LOCAL), stacked."""
        pin.computeJointJacobiansTimeVariation(model, data, q, v)
        jac = np.concatenate([pin.getJointJacobian(model, data, i, _LOCAL) for i in _BODIES])
        djac = np.concatenate([pin.getJointJacobianTimeVariation(model, data, i, _LOCAL) for i in _BODIES])
        return jac, djac @ v

    def kirchhoff_wrenches(self, twists: np.ndarray, bias_accelerations: np.ndarray) -> np.ndarray:
        """(36,) A_i a_i + v_i x* (A_i v_i) per body (the added-mass wrench the fluid takes), stacked."""
        block = self._added_block
        crf = (twists.reshape(6, 6) @ self._crf_basis).reshape(6, 6, 6)
        momentum = (block @ twists).reshape(6, 6, 1)
        return block @ bias_accelerations + np.matmul(crf, momentum).ravel()

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """Joint-space inertia incl. armature (and the exact added mass in ``exact`` mode), symmetric."""
        m = np.array(pin.crba(self.model, self.data, q))
        if self.added_mass == "exact":
            axial = self._axial_rows.dot(self.jacobians(q))
            m -= axial.T.dot(axial)
        return 0.5 * (m + m.T)

    def energy(self, q: np.ndarray, v: np.ndarray) -> float:
        """Kinetic (incl. armature and added mass) + potential energy in the model's gravity (J)."""
        kinetic = 0.5 * float(v @ self.mass_matrix(q) @ v)
        return kinetic + float(pin.computePotentialEnergy(self.model, self.data, q))

    # --- forward dynamics -----------------------------------------------------------------
    def acceleration(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """q_ddot of the arm for applied joint torques ``tau`` (N m).

        ``exact``: (CRBA' - (R J)^T (R J)) q_ddot = tau - RNEA'(q, v, 0) + J^T (f_drag + (R V) K V
        + R^T R a_bias), primes on the model with the rigid part of the added mass (module
        docstring, :func:`_axial_remainder`).  Small products use ``ndarray.dot`` (a third of the
        per-call cost of ``@`` on this machine) and no block matrix wastes products on zeros.
        """
        model, data = self.model, self.data
        if self.added_mass == "augmented":
            pin.computeJointJacobians(model, data, q)
            jac = np.concatenate([pin.getJointJacobian(model, data, i, _LOCAL) for i in _BODIES])
            return pin.aba(model, data, q, v, tau + jac.T.dot(self.drag.wrenches(jac.dot(v))))
        pin.computeJointJacobiansTimeVariation(model, data, q, v)
        stacked = np.concatenate([*(pin.getJointJacobian(model, data, i, _LOCAL) for i in _BODIES),
                                  *(pin.getJointJacobianTimeVariation(model, data, i, _LOCAL) for i in _BODIES)])
        motion = stacked.dot(v)
        jac = stacked[:36]
        lifted = self._lift.dot(motion[:36])
        n = self._drag_rows
        wrenches = (self.drag.wrenches_from_normal_velocities(lifted[:n]) + lifted[n:n + 36] * lifted[n + 36:]
                    + self._axial_block.dot(motion[36:]))
        rhs = tau - pin.rnea(model, data, q, v, self._zero) + jac.T.dot(wrenches)
        axial = self._axial_rows.dot(jac)
        mass = pin.crba(model, data, q)
        mass -= axial.T.dot(axial)
        data.M = mass
        pin.cholesky.decompose(model, data)
        return pin.cholesky.solve(model, data, rhs)

    def acceleration_with_fext(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """The same q_ddot with the link wrenches passed to Pinocchio as ``fext`` (slower; for tests).

        ``exact``: the plain rigid model, the whole added mass A_i as Kirchhoff wrenches and
        M = CRBA + sum J_i^T A_i J_i, solved by numpy (independent of the rigid-part split).
        """
        if self.added_mass == "augmented":
            model, data = self.model, self.data
        else:
            model, data = self.rigid_model, self._rigid_data
        jac, bias_accelerations = self._jacobians_and_rates(model, data, q, v)
        twists = jac @ v
        wrenches = self.drag.wrenches(twists) if self.drag_on else np.zeros(36)
        fext = pin.StdVec_Force()
        fext.append(pin.Force.Zero())
        if self.added_mass == "augmented":
            for i in range(6):
                fext.append(pin.Force(wrenches[6 * i:6 * i + 6]))
            return pin.aba(model, data, q, v, tau, fext)
        wrenches = wrenches - self.kirchhoff_wrenches(twists, bias_accelerations)
        for i in range(6):
            fext.append(pin.Force(wrenches[6 * i:6 * i + 6]))
        bias = pin.rnea(model, data, q, v, self._zero, fext)
        mass = np.array(pin.crba(model, data, q)) + jac.T @ (self._added_block @ jac)
        return np.linalg.solve(0.5 * (mass + mass.T), tau - bias)
