"""Pinocchio models of the seed 000 arm and its hydrodynamics (seed 000 section 2; README.md "Model", our definition).

* :func:`build_model` builds the rigid-body model in code (``JointModelRZ`` per joint at the DH
  placement of README.md eq. (1), ``appendBodyToJoint`` with a uniform solid cylinder, ``armature``, a tool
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
  m g (1 - rho_w / rho_a)); the rank-1 axial remainders are six rows R_i J_i, built from the
  world Jacobian and the link placements.  Drag and the remainders' Kirchhoff wrenches reach
  RNEA as ``fext``.  ``augmented`` (fast variant): link inertias augmented isotropically by
  Cm rho_w / rho_a and gravity g (rho_a - rho_w) / (rho_a + Cm rho_w), one ABA with the drag as
  ``fext`` (diag(M) overstated by 2-12 %, README.md "Model").
* :func:`nominal_model`: the controllers' model (rigid body, masses / inertias / armature x 0.8,
  reduced gravity, no hydrodynamics).

Slightly over 400 lines: the fused per-call pipeline of :class:`Arm6Dynamics` needs its
precomputed maps (:func:`_wrench_maps`, :func:`_axial_line_map`) next to the model they encode.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
import pinocchio as pin

from marine_msgs_py.pinocchio_views import packed_elements
from marine_vehicles.arm6.description import Arm6Description

__all__ = [
    "ADDED_MASS_MODES", "Arm6Dynamics", "MorisonDrag", "TOOL_FRAME", "added_mass_inertias", "added_mass_rigid_part",
    "build_model",
    "nominal_model", "dh_placement",
]

TOOL_FRAME = "tool"
ADDED_MASS_MODES = ("exact", "augmented")
_LOCAL = pin.ReferenceFrame.LOCAL
_BODIES = range(1, 7)
# the per-call functions, bound once (module attribute lookups are a measurable part of a call)
_multiply, _subtract, _hypot = np.multiply, np.subtract, np.hypot
_forward_kinematics, _joint_jacobians, _rnea, _crba, _aba = (pin.forwardKinematics, pin.computeJointJacobians,
                                                             pin.rnea, pin.crba, pin.aba)
_decompose, _solve = pin.cholesky.decompose, pin.cholesky.solve


def dh_placement(a: float, alpha: float, d: float) -> pin.SE3:
    """Tz(d) Tx(a) Rx(alpha): where joint i+1 sits in the joint-i frame (README.md eq. (1))."""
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
    """The controllers' model (README.md "Nominal model"): rigid body x ``nominal_scale``, reduced gravity, no fluid."""
    return build_model(description, scale=description.nominal_scale)


def _skew(p: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def _twist_to_point(p: np.ndarray) -> np.ndarray:
    """3x6 map of a body twist (v, w) at the frame origin to the velocity of point p: v - [p]x w."""
    return np.hstack([np.eye(3), -_skew(p)])


def added_mass_inertias(description: Arm6Description) -> np.ndarray:
    """(6, 6, 6): each link's added-mass matrix at its joint-frame origin, (linear, angular) order.

    At the cylinder centre in the cylinder's frame: m_a = Cm rho_w V in the two normal directions
    and m_a L^2 / 12 about the two normal axes, nothing axial (README.md eq. (5)).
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
    :class:`Arm6Dynamics` runs the same maps, fused with the added-mass terms (:func:`_wrench_maps`).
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
        #: (36, 2 * points): point forces (same layout) -> body wrenches at the joint origins
        self.point_wrench = np.zeros((36, 2 * count))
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
                    self.point_wrench[6 * b:6 * b + 6, c * count + k] = to_point.T @ plane[:, c]
                coefs.append(-0.5 * desc.water_density * desc.drag_coefficient * 2.0 * desc.radius[b] * w * half)
        #: (points,) -c_k of each point: force = coefficients * |v_n| * v_n
        self.coefficients = scale * np.array(coefs)
        self.count = count

    def wrenches(self, twists: np.ndarray) -> np.ndarray:
        """(36,) drag wrench (force, moment) on each body at its joint origin, joint frame, stacked.

        ``twists``: (36,) twist (v, w) of each body in its own joint frame, stacked (still water).
        """
        n = self.count
        normal = self.normal_velocity.dot(twists)
        speed = np.hypot(normal[:n], normal[n:])
        return self.point_wrench.dot((normal.reshape(2, n) * (self.coefficients * speed)).ravel())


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


def _wrench_maps(description: Arm6Description, drag: MorisonDrag, *, exact: bool) -> tuple[np.ndarray, np.ndarray]:
    """(lift, wrench map) of the fused link wrenches: one product X * Y gives every bilinear term.

    ``lift`` maps the stacked twists to [X (2, n + h); Y (n + h)]: X holds the scaled normal
    velocities v'_k = sqrt(c_k) E_k^T (v - [p_k]x w) of the n points (two coordinates, one per
    row) and, in ``exact`` mode (h = 18), K_i V_i of the axial remainders (three of each link's six
    entries per row); Y is a zero slot that receives |v'_k| (then |v'| v' = c_k |v_n| v_n) and
    R_i V_i three times per link.  The wrench map takes [X * Y; bias accelerations] to the link
    wrenches: -drag force maps, identities for (R_i V_i) K_i V_i and R^T R for the bias term.
    """
    n = drag.count
    normal = drag.normal_velocity * np.sqrt(-np.tile(drag.coefficients, 2))[:, None]
    if not exact:
        return np.vstack([normal, np.zeros((n, 36))]), -drag.point_wrench
    rows, cross = _axial_remainder(description)
    first = np.array([6 * i + m for i in range(6) for m in range(3)])
    pick = np.eye(36)
    lift = np.vstack([normal[:n], cross[first], normal[n:], cross[first + 3], np.zeros((n, 36)),
                      np.repeat(rows, 3, axis=0)])
    wrench_map = np.hstack([-drag.point_wrench[:, :n], pick[:, first], -drag.point_wrench[:, n:],
                            pick[:, first + 3], rows.T.dot(rows)])
    return lift, wrench_map


def _axial_line_map(description: Arm6Description) -> np.ndarray:
    """(108, 72) linear map of the six joint placements oMi (rotation column-major, translation; 12
    each, as Pinocchio stores them) to [L (6, 6); P (2, 6, 3); Q (2, 6, 3)] with L_i = [d_i, 0],
    d_i = sqrt(m_a,i) R_i a_i, and P = [p_i[r + 1], d_i[r + 1]], Q = [d_i[r + 2], p_i[r + 2]]
    (indices mod 3), p_i = o_i + R_i c_i the cylinder centre in the base frame: the moment
    p_i x d_i of link i's (scaled) axis line is (P Q)[0] - (P Q)[1], to be written into L_i[3:]."""
    desc = description
    direction = np.zeros((6, 3, 72))
    point = np.zeros((6, 3, 72))
    for i in range(6):
        root = math.sqrt(desc.added_mass_coefficient * desc.water_density * desc.volumes[i])
        a, c = np.asarray(desc.axis[i], dtype=float), np.asarray(desc.centre[i], dtype=float)
        for r in range(3):
            for col in range(3):
                direction[i, r, 12 * i + 3 * col + r] = root * a[col]
                point[i, r, 12 * i + 3 * col + r] = c[col]
            point[i, r, 12 * i + 9 + r] = 1.0
    lines = np.concatenate([direction, np.zeros((6, 3, 72))], axis=1)
    plus_one, plus_two = (np.arange(3) + 1) % 3, (np.arange(3) + 2) % 3
    blocks = [lines, point[:, plus_one], direction[:, plus_one], direction[:, plus_two], point[:, plus_two]]
    return np.concatenate([b.reshape(-1, 72) for b in blocks])


class Arm6Dynamics:
    """Forward dynamics of the true arm: rigid body + reduced gravity + drag + added mass.

    ``added_mass``: ``"exact"`` (reference plant) or ``"augmented"`` (fast variant); ``drag``
    turns the Morison drag off (model tests).  :meth:`acceleration` returns q_ddot for the joint
    torques ``tau`` actually applied (saturated command - friction + disturbance).

    One evaluation is one forward pass (link twists and bias accelerations, read through zero-copy
    views of ``data.v`` / ``data.a``, :mod:`marine_msgs_py.pinocchio_views`), the link wrenches of
    all 24 Gauss points and the axial added-mass remainders in a few array operations written
    straight into the ``fext`` storage, one RNEA with ``fext`` (or ABA in the fast variant), and in
    ``exact`` mode the axial rows R_i J_i from the world Jacobian ``data.J`` and the link placements
    (no per-link Jacobian getters), CRBA and Pinocchio's Cholesky.
    """

    def __init__(self, description: Arm6Description, *, added_mass: Literal["exact", "augmented"] = "exact",
                 drag: bool = True) -> None:
        if added_mass not in ADDED_MASS_MODES:
            msg = f"added_mass = {added_mass!r} must be one of {ADDED_MASS_MODES}"
            raise ValueError(msg)
        desc = description
        self.description = desc
        self.added_mass = added_mass
        self._exact = added_mass == "exact"
        self.drag_on = drag
        heavy_gravity = desc.gravity * (desc.arm_density - desc.water_density) / (
            desc.arm_density + desc.added_mass_coefficient * desc.water_density)
        if added_mass == "exact":
            self.model = build_model(desc, added_rigid_part=True, gravity=heavy_gravity)
        else:
            ratio = desc.added_mass_coefficient * desc.water_density / desc.arm_density
            self.model = build_model(desc, added_mass_ratio=ratio, gravity=heavy_gravity)
        self.data = data = self.model.createData()
        self.drag = drag_model = MorisonDrag(desc, scale=1.0 if drag else 0.0)
        self.tool_frame = self.model.getFrameId(TOOL_FRAME)
        zero = np.zeros(6)
        # zero-copy views (data and fext live as long as self)
        fext = pin.StdVec_Force()
        for _ in range(7):
            fext.append(pin.Force.Zero())
        link_wrenches = packed_elements([[fext[i].vector] for i in _BODIES])
        twists = packed_elements([[data.v[i].vector] for i in _BODIES])
        bias_accelerations = packed_elements([[data.a[i].vector] for i in _BODIES])
        placements = packed_elements([[data.oMi[i].rotation, data.oMi[i].translation] for i in _BODIES])
        # The per-call code reads its arrays and bound methods from one tuple each (one attribute
        # load instead of about thirty: a tenth of an evaluation on this VM) and passes every
        # output positionally into a buffer made here.
        # The fused link wrenches (:func:`_wrench_maps`):
        n = drag_model.count
        width = n + (18 if self._exact else 0)
        lift, wrench_map = _wrench_maps(desc, drag_model, exact=self._exact)
        lifted, stacked = np.zeros(lift.shape[0]), np.zeros(wrench_map.shape[1])
        self._wrench_pipeline = (
            lift.dot, twists, lifted, lifted[:n], lifted[width:width + n], lifted[2 * width:2 * width + n],
            lifted[:2 * width].reshape(2, width), lifted[2 * width:], stacked[:2 * width].reshape(2, width),
            stacked[2 * width:], bias_accelerations, wrench_map.dot, stacked, link_wrenches)
        # Axial rows R_i J_i from the world Jacobian, (d_i . v_j + (p_i x d_i) . w_j) for j <= i
        # (:func:`_axial_line_map`):
        lines = np.zeros(108)
        rows = lines[:36].reshape(6, 6)
        line_products = np.zeros((2, 6, 3))
        axial = np.zeros((6, 6))
        self._axial_pipeline = (
            _axial_line_map(desc).dot, placements, lines, lines[36:72].reshape(2, 6, 3), lines[72:].reshape(2, 6, 3),
            line_products, line_products[0], line_products[1], rows[:, 3:], rows.dot, data.J, axial,
            np.tril(np.ones((6, 6))))
        self._dynamics_pipeline = (self.model, data, zero, fext, axial.T.dot, np.zeros((6, 6)), data.M)

    # --- pieces ---------------------------------------------------------------------------
    def jacobians(self, q: np.ndarray) -> np.ndarray:
        """(36, 6) body Jacobians J_i (LOCAL) stacked; twists = J @ v."""
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        return np.concatenate([pin.getJointJacobian(model, data, i, _LOCAL) for i in _BODIES])

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """Joint-space inertia incl. armature (and the exact added mass in ``exact`` mode), symmetric.

        ``exact``: the M that :meth:`acceleration` builds and factorises (one home of the axial
        rows), taken from an evaluation at rest."""
        model, data = self.model, self.data
        if self._exact:
            self.acceleration(q, np.zeros(6), np.zeros(6))
            m = np.array(data.M)
        else:
            m = np.array(pin.crba(model, data, q))
        return 0.5 * (m + m.T)

    def energy(self, q: np.ndarray, v: np.ndarray) -> float:
        """Kinetic (incl. armature and added mass) + potential energy in the model's gravity (J)."""
        kinetic = 0.5 * float(v @ self.mass_matrix(q) @ v)
        return kinetic + float(pin.computePotentialEnergy(self.model, self.data, q))

    # --- forward dynamics -----------------------------------------------------------------
    def acceleration(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """q_ddot of the arm for applied joint torques ``tau`` (N m).

        ``exact``: (CRBA' - (R J)^T (R J)) q_ddot = tau - RNEA'(q, v, 0, fext), fext = f_drag
        + (R V) K V + R^T R a_bias per link, primes on the model with the rigid part of the added
        mass (module docstring, :func:`_axial_remainder`).  ``augmented``: ABA with the drag as fext.
        """
        model, data, zero, fext, axial_transposed, axial_mass, mass = self._dynamics_pipeline
        exact = self._exact
        if exact:
            _forward_kinematics(model, data, q, v, zero)
            _joint_jacobians(model, data)
        else:
            _forward_kinematics(model, data, q, v)
        # link wrenches of the twists (and bias accelerations) just computed, into the fext storage
        (lift, twists, lifted, first, second, speed, factors, partners, products, bias_slot, bias, to_wrenches,
         stacked, wrenches) = self._wrench_pipeline
        lift(twists, lifted)
        _hypot(first, second, speed)
        _multiply(factors, partners, products)
        if not exact:
            to_wrenches(stacked, wrenches)
            return _aba(model, data, q, v, tau, fext)
        bias_slot[:] = bias
        to_wrenches(stacked, wrenches)
        # axial rows R_i J_i = sqrt(m_a) (d_i . v_j + (p_i x d_i) . w_j), j <= i, from data.oMi and data.J
        (line_map, placements, lines, line_factors, line_partners, line_products, first_products, second_products,
         moments, rows, jacobian, axial, lower) = self._axial_pipeline
        line_map(placements, lines)
        _multiply(line_factors, line_partners, line_products)
        _subtract(first_products, second_products, moments)
        rows(jacobian, axial)
        axial *= lower
        rhs = tau - _rnea(model, data, q, v, zero, fext)
        _crba(model, data, q)
        axial_transposed(axial, axial_mass)
        mass -= axial_mass                   # data.M, in place
        _decompose(model, data)
        return _solve(model, data, rhs)
