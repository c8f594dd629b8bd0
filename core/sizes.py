"""Work sizes estimated before the work starts: a parameter a widget allows either finishes or is refused up
front with the size it would make and the parameter to change (never a run that hangs for hours).

The limits are what the 2-core, 24 GiB reference machine does in minutes (each figure below), not a tuning."""

import math

from .errors import InputError

MAX_MESH_CELLS = 3_000_000  # cells: APB's 54 220 mesh edges at 1 m build in ~10 s; 3 M is ~10 min and ~6 GiB
MAX_SKELETON_POINTS = 3_000_000  # outline points of the Voronoi centerline (same order of cost per point)
MAX_SIMULATED_SAMPLES = 100_000_000  # IMU samples: 1 h at 200 Hz is 0.7 M (5 s); 100 M is a 6-day walk at 200 Hz
# particle-steps of one filter run: 1 M particles × the 352 steps of the sample walk (3.5e8) took 170 s;
# the HCU walk's default replay is 2 000 × 1 058 (2e6, ~10 s); 2e8 is about 100 s
MAX_PARTICLE_STEPS = 200_000_000
MAX_TREES = 10_000  # random-forest trees: the default is 500; 10 000 on the 203-walk dataset is hours and GiBs


def _rounded_up(value):
    """``value`` rounded up to two significant digits (a bound that is enough when used as given)."""
    scale = 10 ** (math.floor(math.log10(value)) - 1)
    return math.ceil(value / scale) * scale


def check_size(estimate, limit, what, parameter, advice):
    """Raise an InputError when ``estimate`` exceeds ``limit``, naming the size and ``parameter``."""
    if not math.isfinite(estimate) or estimate > limit:
        size = f"{estimate:,.0f}" if estimate < 1e15 else f"{estimate:.3g}"
        raise InputError(f"{what}: about {size}, more than the {limit:,} PedNav builds in reasonable "
                         f"time and memory; {advice}", field=parameter)


def check_mesh_size(scene_set, cell_size):
    """Cells of a mesh graph of ``cell_size`` m over the scenes (their area / a cell's area)."""
    area = sum(scene.geometry.area for scene in scene_set.scenes)
    check_size(area / cell_size / cell_size, MAX_MESH_CELLS, f"a {cell_size:g} m mesh over {area:,.0f} m² of scenes",
               "CELL_SIZE", f"use a CELL_SIZE of at least {_rounded_up(math.sqrt(area / MAX_MESH_CELLS)):g} m")


def check_skeleton_size(scene_set, spacing):
    """Outline points of the centerline skeleton (the scenes' perimeter / ``spacing``)."""
    perimeter = sum(scene.geometry.length for scene in scene_set.scenes)
    check_size(perimeter / spacing, MAX_SKELETON_POINTS, f"outline points at {spacing:g} m along {perimeter:,.0f} m "
               "of scene outlines", "SPACING",
               f"use a SPACING of at least {_rounded_up(perimeter / MAX_SKELETON_POINTS):g} m")


def check_simulation_size(route_length, rate, cadence, step_length=0.7):
    """IMU samples of a simulated walk of ``route_length`` m (walking at ``cadence`` steps/s of about
    ``step_length`` m)."""
    duration = route_length / max(cadence * step_length, 1e-9)
    check_size(duration * rate, MAX_SIMULATED_SAMPLES, f"IMU samples of a {route_length / 1000:,.1f} km walk "
               f"({duration / 3600:,.1f} h at {rate:g} Hz)", "INPUT",
               "simulate a shorter route, or several walks")


def check_particle_size(particles, steps, filters=1):
    """Particle-steps of a replay: ``particles`` moved ``steps`` times by each of ``filters`` particle filters."""
    check_size(float(particles) * steps * filters, MAX_PARTICLE_STEPS,
               f"{particles:,} particles × {steps:,} steps" + (f" × {filters} filters" if filters > 1 else "")
               + " (particle-steps)", "PARTICLES",
               f"use at most {MAX_PARTICLE_STEPS // max(1, steps * filters):,} particles for this trace")


def check_tree_count(trees):
    """Trees of the motion model's random forest."""
    check_size(float(trees), MAX_TREES, f"{trees:g} random-forest trees", "TREES",
               f"use at most {MAX_TREES:,} trees (the default 500 is enough: docs/motion.md)")
