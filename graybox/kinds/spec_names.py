"""A system spec's joint and link names, checked against its URDF before any work is done.

A spec names joints (``[[actuators]] joint``, ``[whitebox.limits] joints`` and ``ranges``)
and links (``[parameters] masses`` and ``lengths``) that only its URDF can confirm. The
simulator and the white box read them when they are built, which in a sysid run is after
data were simulated and the run folder was written; :func:`check_spec_names` refuses a wrong
name first, with its dotted key, while there is nothing to clean up.
"""

from __future__ import annotations

from graybox.errors import SpecError
from graybox.kinds.physics import joint_limits
from graybox.robot import Robot
from graybox.robot.parameter_choice import body_names
from graybox.spec.schema import SystemSpec


def check_spec_names(spec: SystemSpec) -> Robot:
    """Return the spec's URDF robot after checking every joint and link name the spec gives.

    Raises:
        URDFError: the URDF does not load.
        SpecError: a name the URDF lacks, naming its dotted key (``actuators[1].joint``,
            ``whitebox.limits.joints``, ``parameters.masses``, ...) and the names it has.
    """
    robot = Robot.from_urdf(spec.urdf, root_joint=spec.root_joint)
    model = robot.model
    joints = tuple(model.names[1:])
    for i, actuator in enumerate(spec.actuators):
        if actuator.joint not in joints:
            raise SpecError(
                spec.path,
                f"actuators[{i}].joint",
                f"{actuator.joint!r} is not a joint of the URDF (joints: {', '.join(joints)})",
            )
    joint_limits(spec, robot)  # raises naming whitebox.limits.joints or .ranges.<joint>
    links = body_names(model)[1:]
    for key, chosen in (("masses", spec.parameters.masses), ("lengths", spec.parameters.lengths)):
        unknown = [] if isinstance(chosen, bool) else [n for n in chosen if n not in links]
        if unknown:
            raise SpecError(
                spec.path,
                f"parameters.{key}",
                f"{', '.join(map(repr, unknown))}: not a moving link of the URDF "
                f"(moving links: {', '.join(links)})",
            )
    return robot
