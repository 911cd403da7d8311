"""Step the ground-truth MuJoCo model one sample interval and label its contact mode.

State vector ``x = [q; v]`` with ``q = qpos`` and ``v = qvel``: every joint in these
systems is 1-dof (limited revolute or prismatic), so MuJoCo's qpos/qvel order is the
URDF's depth-first joint order, which is also Pinocchio's (tests/test_sim.py checks it).

Contact labels. Every substep, the contact frames whose contacts carry a normal force
above ``spec.simulation.contact_force_threshold`` (``mj_contactForce``) join the step's
contact set; for the cart, the wall frame joins while it penetrates the wall. The label of
a transition is the union over its substeps, mapped to the index of the spec's mode with
exactly that contact set, or -1 when no mode matches.

The cart's elastic wall is an exact one-sided spring-damper, applied at every substep
through ``qfrc_applied = J^T n F`` between ``mj_step1`` and ``mj_step2``:
``F = k * pen - b * (n · pdot)`` while ``pen = offset - n · p > 0``. This is the force of
the paper's white-box wall equation; MuJoCo's own soft contact (``solref = [-k, -b]``)
does not give it, because MuJoCo scales its reference acceleration by the constraint's
impedance and effective mass.

The unmodelled drive effects of ``[effects.unmodelled]`` (ripple, Stribeck friction, droop,
gear loss, dead zone: :mod:`graybox.sim.unmodelled`) enter the same way, at every substep:
the actuator applies the (delayed) command as usual and ``qfrc_applied`` adds, on each
actuated joint, the effects' torque at the substep's ``(q, v)`` minus the drive's own. An
input delay of N periods applies the command of N steps before (:class:`InputDelay`);
:meth:`Simulator.set_state` starts a trajectory whose first command was held before it.
"""

from __future__ import annotations

import mujoco
import numpy as np

from graybox.errors import ShapeError
from graybox.sim.build import build_model
from graybox.sim.floating import Q_NAMES, ROOT, V_NAMES, from_mujoco, to_mujoco
from graybox.sim.unmodelled import InputDelay, UnmodelledDrive
from graybox.spec import SystemSpec
from graybox.vocabulary import RootJoint


def state_names(joints: tuple[str, ...], floating: bool) -> tuple[str, ...]:
    """Return ``q:<joint>`` for every position and ``v:<joint>`` for every velocity
    coordinate; a floating base's are ``q:root_joint:x`` ... ``q:root_joint:qw`` and
    ``v:root_joint:vx`` ... ``v:root_joint:wz``."""
    rest = joints[1:] if floating else joints
    q = tuple(f"q:{ROOT}:{c}" for c in Q_NAMES) if floating else ()
    v = tuple(f"v:{ROOT}:{c}" for c in V_NAMES) if floating else ()
    return q + tuple(f"q:{j}" for j in rest) + v + tuple(f"v:{j}" for j in rest)


def spec_state_names(spec: SystemSpec) -> tuple[str, ...]:
    """Return the state names of ``spec`` without building MuJoCo's model: its URDF's joints
    in Pinocchio's order, which is the simulator's (a URDF whose meshes MuJoCo cannot open,
    such as example-robot-data's ``package://`` paths, still names its states)."""
    from graybox.robot import Robot

    joints = Robot.from_urdf(spec.urdf, root_joint=spec.root_joint).joint_names
    return state_names(joints, spec.root_joint == RootJoint.FREE_FLYER)


class Simulator:
    """A MuJoCo simulator of one system, stepped at the spec's ``dt``.

    Args:
        spec: the system spec.
        effects: apply the spec's hard-to-model effects (False: plain rigid bodies).
    """

    def __init__(self, spec: SystemSpec, *, effects: bool = True):
        built = build_model(spec, effects=effects)
        self.spec = spec
        self.model = built.model
        self.data = mujoco.MjData(self.model)
        self.nq, self.nv, self.nu = self.model.nq, self.model.nv, self.model.nu
        self.joint_names = tuple(self.model.joint(i).name for i in range(self.model.njnt))
        self.floating = spec.root_joint == RootJoint.FREE_FLYER
        self.state_names = state_names(self.joint_names, self.floating)
        self.input_names = spec.actuated_joints
        self._gear = np.array([a.gear for a in spec.actuators])
        self._init_drive(spec, effects)
        self._frame_bodies = built.frame_bodies
        self._geom_frame = np.full(self.model.ngeom, -1, dtype=int)
        for i, geoms in enumerate(built.frame_geoms):
            self._geom_frame[list(geoms)] = i
        self._floor = built.floor_geom
        self._mode_of_mask = {}
        for index, mode in enumerate(spec.modes):
            mask = sum(1 << spec.contact_frames.index(f) for f in mode.contacts)
            self._mode_of_mask[mask] = index
        self._force = np.zeros(6)
        self._wall = None
        if spec.wall is not None:
            w = spec.wall
            self._wall = (
                spec.contact_frames.index(w.frame),
                self.model.body(w.frame).id,
                np.array(w.normal, dtype=float),
                w.offset,
                w.stiffness,
                w.damping,
            )
            self._jacp = np.zeros((3, self.nv))
        self.last_mask = 0

    @property
    def nx(self) -> int:
        """State dimension nq + nv."""
        return self.nq + self.nv

    def _init_drive(self, spec: SystemSpec, effects: bool) -> None:
        """Set up the unmodelled drive effects and the input delay (none without effects)."""
        table = spec.effects.unmodelled
        self.input_delay = InputDelay(table.input_delay if effects else 0, self.nu)
        self._drive = None
        if effects and any(table.of(j).active for j in spec.actuated_joints):
            self._drive = UnmodelledDrive.of(table, spec.actuated_joints)
            ids = [self.model.joint(j).id for j in spec.actuated_joints]
            self._drive_q = self.model.jnt_qposadr[ids].copy()
            self._drive_v = self.model.jnt_dofadr[ids].copy()
            self._drive_limit = np.array([a.limit for a in spec.actuators])
            self._drive_gain = spec.effects.actuator_gain

    @property
    def steps_as_mujoco(self) -> bool:
        """Whether :meth:`step` is MuJoCo's own step of ``ctrl = u / gear`` and nothing else:
        no wall force, no unmodelled drive effects, no input delay (only then does e.g.
        ``mujoco.rollout`` reproduce this simulator's physics)."""
        return self._wall is None and self._drive is None and self.input_delay.periods == 0

    def set_state(self, x: np.ndarray, past_inputs: np.ndarray | None = None) -> None:
        """Set ``x = [q; v]``, shape (nq + nv,); resets time, controls and applied forces.

        This starts a trajectory: with an input delay of N periods, ``past_inputs`` (shape
        (N, nu), oldest first) are the commands before it; None holds the first command.
        """
        x = np.asarray(x, dtype=float)
        if x.shape != (self.nx,):
            raise ShapeError("state", f"({self.nx},)", str(x.shape))
        d = self.data
        d.time = 0.0
        if self.floating:
            x = to_mujoco(x, self.nq)
        d.qpos[:] = x[: self.nq]
        d.qvel[:] = x[self.nq :]
        d.qacc_warmstart[:] = 0.0
        d.ctrl[:] = 0.0
        d.qfrc_applied[:] = 0.0
        self.input_delay.reset(past_inputs)

    def get_state(self) -> np.ndarray:
        """Return a copy of the state ``[q; v]``, shape (nq + nv,) (Pinocchio's convention
        for a floating base, :mod:`graybox.sim.floating`)."""
        x = np.concatenate([self.data.qpos, self.data.qvel])
        return from_mujoco(x, self.nq) if self.floating else x

    def step(self, u: np.ndarray) -> np.ndarray:
        """Apply input ``u`` (shape (nu,), [N·m] or [N]) for ``dt``; return the next state.

        With ``[effects.unmodelled] input_delay = N`` the drive applies the command of N steps
        before (this one is kept for later). The contact set seen during the step is kept as a
        bit mask in ``last_mask``
        (bit i: ``spec.contact_frames[i]``); :meth:`last_mode` maps it to a mode index.
        """
        u = np.asarray(u, dtype=float)
        if u.shape != (self.nu,):
            raise ShapeError("input", f"({self.nu},)", str(u.shape))
        m, d = self.model, self.data
        applied = self.input_delay.push(u)
        d.ctrl[:] = applied / self._gear
        tau = None  # the drives' torques before the unmodelled effects
        if self._drive is not None:
            tau = self._drive_gain * np.clip(applied, -self._drive_limit, self._drive_limit)
        mask = 0
        for _ in range(self.spec.simulation.substeps):
            if self._wall is None and tau is None:
                mujoco.mj_step(m, d)
            else:
                mujoco.mj_step1(m, d)
                d.qfrc_applied[:] = 0.0
                if self._wall is not None:
                    mask |= self._apply_wall()
                if tau is not None:
                    self._apply_drive(tau)
                mujoco.mj_step2(m, d)
            if d.ncon:
                mask |= self._contact_mask()
        self.last_mask = mask
        return self.get_state()

    def last_mode(self) -> int:
        """Mode index of the last step's contact set, or -1 if no mode has that set."""
        return self._mode_of_mask.get(self.last_mask, -1)

    def contact_set(self) -> frozenset[str]:
        """Return the contact frames in contact at the current state (forces from mj_forward)."""
        mujoco.mj_forward(self.model, self.data)
        mask = self._contact_mask() if self.data.ncon else 0
        if self._wall is not None and self._wall_penetration()[0] > 0.0:
            mask |= 1 << self._wall[0]
        return frozenset(f for i, f in enumerate(self.spec.contact_frames) if mask >> i & 1)

    @property
    def frame_bodies(self) -> tuple[int, ...]:
        """The MuJoCo body id of each contact frame, in ``spec.contact_frames`` order."""
        return tuple(self._frame_bodies)

    def frame_radii(self) -> np.ndarray:
        """Each contact frame's collision radius [m]: the largest first size of its body's
        geoms (a sphere's radius), 0 for a body without geoms, shape (n_frames,)."""
        m = self.model
        radii = []
        for body in self._frame_bodies:
            geoms = np.flatnonzero(m.geom_bodyid == body)
            radii.append(float(m.geom_size[geoms, 0].max()) if geoms.size else 0.0)
        return np.array(radii)

    def frame_positions(self) -> np.ndarray:
        """World positions of the contact frames at the current q, shape (n_frames, 3)."""
        mujoco.mj_kinematics(self.model, self.data)
        return self.data.xpos[list(self._frame_bodies)].copy()

    def wall_force(self) -> float:
        """Wall force [N] along the wall normal at the current state (0 when not touching)."""
        mujoco.mj_forward(self.model, self.data)
        pen, vn = self._wall_penetration()
        _, _, _, _, k, b = self._wall
        return k * pen - b * vn if pen > 0.0 else 0.0

    def _contact_mask(self) -> int:
        m, d = self.model, self.data
        mask = 0
        threshold = self.spec.simulation.contact_force_threshold
        for i in range(d.ncon):
            g1, g2 = d.contact.geom[i]
            frame = self._geom_frame[g2] if g1 == self._floor else self._geom_frame[g1]
            if frame < 0:
                continue
            mujoco.mj_contactForce(m, d, i, self._force)
            if self._force[0] > threshold:
                mask |= 1 << int(frame)
        return mask

    def _wall_penetration(self) -> tuple[float, float]:
        _, body, n, offset, _, _ = self._wall
        mujoco.mj_jacBody(self.model, self.data, self._jacp, None, body)
        pen = offset - float(n @ self.data.xpos[body])
        vn = float(n @ (self._jacp @ self.data.qvel))
        return pen, vn

    def _apply_drive(self, tau: np.ndarray) -> None:
        """Add the unmodelled drive effects at the substep's (q, v) to qfrc_applied."""
        d = self.data
        q, v = d.qpos[self._drive_q], d.qvel[self._drive_v]
        d.qfrc_applied[self._drive_v] += self._drive.extra_torque(q, v, tau)

    def _apply_wall(self) -> int:
        """Add the wall force to qfrc_applied; needs mj_step1's kinematics."""
        frame, _, n, _, k, b = self._wall
        pen, vn = self._wall_penetration()
        if pen <= 0.0:
            return 0
        self.data.qfrc_applied[:] += self._jacp.T @ (n * (k * pen - b * vn))
        return 1 << frame
