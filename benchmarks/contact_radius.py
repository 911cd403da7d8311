"""Contact radii estimated from URDF geometry (graybox.robot.contact_radius), against known sizes.

For each robot's feet: the radius graybox uses (and its source), the mesh fit alone (collision
spheres ignored), and the foot's collision sphere where the URDF has one (the oracle for the
mesh fit). Run: ``python benchmarks/contact_radius.py``.
"""

from __future__ import annotations

from graybox.robot.contact_radius import estimate_radii, link_geometry
from graybox.robot.sources import resolve

ROBOTS = {
    "solo12": ("FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"),
    "go1": ("FL_foot", "FR_foot", "RL_foot", "RR_foot"),
    "urdf/solo12.urdf": ("FL_FOOT", "HR_FOOT"),
}


def main() -> None:
    """Print one row per foot."""
    print(
        f"{'robot':18} {'frame':8} {'used [m]':>9} {'source':17} {'mesh fit [m]':>12} {'sphere':>8}"
    )
    for source, frames in ROBOTS.items():
        path, root = resolve(source)
        used = estimate_radii(path, frames, {}, root)
        mesh = estimate_radii(path, frames, {}, root, spheres=False)
        geometry = link_geometry(path, set(frames))
        for u, m in zip(used, mesh):
            sphere = max(geometry[u.frame].spheres, default=None) if u.frame in geometry else None
            print(
                f"{source:18} {u.frame:8} {u.radius:9.4f} {u.source:17} "
                f"{m.radius:12.4f} {'' if sphere is None else f'{sphere:8.4f}':>8}"
            )


if __name__ == "__main__":
    main()
