"""URDF export of the seed 000 arm (for RViz / Foxglove / robot_state_publisher users).

The simulation never reads it: the model is built in code (:func:`marine_vehicles.arm6.model.build_model`).
The export carries the same kinematics, link masses, inertias and cylinder shapes; URDF has no
armature, buoyancy or hydrodynamics, and needs a joint velocity limit (``velocity_limit``, ours).

    python -m marine_vehicles.arm6.urdf > arm6.urdf
"""

from __future__ import annotations

import math
import sys
from xml.sax.saxutils import quoteattr

from marine_vehicles.arm6.description import Arm6Description, load_arm6_description

__all__ = ["BASE_LINK", "urdf_text"]

BASE_LINK = "arm_base"


def _f(x: float) -> str:
    return repr(float(x))


def _inertia(mass: float, radius: float, length: float, axis: tuple[float, ...]) -> dict[str, float]:
    axial = 0.5 * mass * radius * radius
    transverse = mass * (3.0 * radius * radius + length * length) / 12.0
    diagonal = [axial if a == 1.0 else transverse for a in axis]
    return {"ixx": diagonal[0], "iyy": diagonal[1], "izz": diagonal[2]}


def urdf_text(description: Arm6Description | None = None, *, velocity_limit: float = 3.0) -> str:
    """The arm as URDF XML: links ``arm_base``, ``link1`` .. ``link6``, ``tool``; joints ``joint1`` .. ``joint6``."""
    d = description or load_arm6_description()
    lines = ['<?xml version="1.0"?>', f"<robot name={quoteattr(d.name)}>", f'  <link name="{BASE_LINK}"/>']
    parent = BASE_LINK
    origin_xyz, origin_rpy = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    for i in range(6):
        link = f"link{i + 1}"
        cx, cy, cz = d.centre[i]
        along_x = d.axis[i][0] == 1.0
        shape_rpy = f"0 {_f(math.pi / 2)} 0" if along_x else "0 0 0"
        inertia = _inertia(d.masses[i], d.radius[i], d.length[i], d.axis[i])
        lines += [
            f'  <joint name="{d.joints[i]}" type="revolute">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{link}"/>',
            f'    <origin xyz="{" ".join(map(_f, origin_xyz))}" rpy="{" ".join(map(_f, origin_rpy))}"/>',
            '    <axis xyz="0 0 1"/>',
            f'    <limit lower="{_f(-d.joint_limit)}" upper="{_f(d.joint_limit)}" effort="{_f(d.torque_limit[i])}" '
            f'velocity="{_f(velocity_limit)}"/>',
            "  </joint>",
            f'  <link name="{link}">',
            "    <inertial>",
            f'      <origin xyz="{_f(cx)} {_f(cy)} {_f(cz)}" rpy="0 0 0"/>',
            f'      <mass value="{_f(d.masses[i])}"/>',
            f'      <inertia ixx="{_f(inertia["ixx"])}" ixy="0" ixz="0" iyy="{_f(inertia["iyy"])}" iyz="0" '
            f'izz="{_f(inertia["izz"])}"/>',
            "    </inertial>",
        ]
        for tag in ("visual", "collision"):
            lines += [
                f"    <{tag}>",
                f'      <origin xyz="{_f(cx)} {_f(cy)} {_f(cz)}" rpy="{shape_rpy}"/>',
                f'      <geometry><cylinder radius="{_f(d.radius[i])}" length="{_f(d.length[i])}"/></geometry>',
                f"    </{tag}>",
            ]
        lines.append("  </link>")
        origin_xyz, origin_rpy = (d.dh_a[i], 0.0, d.dh_d[i]), (d.dh_alpha[i], 0.0, 0.0)
        parent = link
    lines += [
        '  <joint name="tool_mount" type="fixed">',
        '    <parent link="link6"/>',
        '    <child link="tool"/>',
        f'    <origin xyz="{" ".join(map(_f, d.tool_offset))}" rpy="0 0 0"/>',
        "  </joint>",
        '  <link name="tool"/>',
        "</robot>",
    ]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(urdf_text())
