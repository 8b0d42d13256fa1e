"""The data acyclic does not ship (docs/testing.md, "External data"), for the scripts.

ACYCLIC_EXTERNAL_DATA names a folder laid out as robots/example-robot-data/,
scenes/hpp-environments/ and equilibrium/cases.json. package_env() puts its robots/ and scenes/
in front of ROS_PACKAGE_PATH; packages_found() says whether both packages then resolve (from
that folder or from a search path the user set).
"""
import os

MARKERS = ("example-robot-data/robots/hyq_description/robots/hyq_no_sensors.urdf",
           "hpp-environments/meshes/multicontact/darpareduced.stl")


def package_env(env=None):
    env = dict(os.environ if env is None else env)
    root = env.get("ACYCLIC_EXTERNAL_DATA", "")
    dirs = [os.path.join(root, d) for d in ("robots", "scenes") if root and os.path.isdir(os.path.join(root, d))]
    old = [d for d in env.get("ROS_PACKAGE_PATH", "").split(":") if d]
    if dirs:
        env["ROS_PACKAGE_PATH"] = ":".join(dirs + [d for d in old if d not in dirs])
    return env


def packages_found(env):
    dirs = [d for d in env.get("ROS_PACKAGE_PATH", "").split(":") if d]
    for var in ("AMENT_PREFIX_PATH", "CMAKE_PREFIX_PATH"):
        dirs += [os.path.join(d, "share") for d in env.get(var, "").split(":") if d]

    def found(marker):
        name, rest = marker.split("/", 1)
        return any(os.path.isfile(os.path.join(d, marker)) or
                   (os.path.basename(os.path.normpath(d)) == name and os.path.isfile(os.path.join(d, rest)))
                   for d in dirs)
    return all(found(m) for m in MARKERS)


MISSING = "example-robot-data / hpp-environments not found (set ACYCLIC_EXTERNAL_DATA, docs/testing.md)"
