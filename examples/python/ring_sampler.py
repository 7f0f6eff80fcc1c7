"""Grasp samplers written in Python: approaches on a ring around the object.

A grasp_pose value is the pre-grasp position of the tool frame relative to the object's
centre (docs/refinement.md); the gripper then points horizontally at the object's axis.
`RingGrasp` draws that position on a horizontal ring of `radius` around the object, at an
angle uniform in [0, 2 pi) and a height uniform in [-height, height] — continuous support,
like `uniform`, but only at a sensible distance. With `approaches: N` it is discrete instead:
N angles at two heights, which backtracking refinement enumerates. `LearnedRing` learns which angles
work (one weight per angle sector, per parameter type, trained by `refinery.train`).

Run it on the paper's scenario 1 (from the repository's folder, after the build):

    PYTHONPATH=build/python python3 examples/python/ring_sampler.py
"""

import math
import os
import sys

import numpy as np

import refinery


class RingGrasp(refinery.ParameterSampler):
    """Pre-grasp positions on a horizontal ring around the object"""

    # The keys a config may give ({plugin: ring, radius: 0.12}), with their defaults.
    # approaches > 0 makes the ring discrete: that many angles at two heights, which
    # backtracking refinement enumerates (and sample() draws from them only).
    settings = {"radius": 0.10, "height": 0.03, "approaches": 0}

    def __init__(self, radius=0.10, height=0.03, approaches=0):
        if radius <= 0 or height < 0 or approaches < 0:
            raise refinery.ConfigError(
                f"ring: radius must be > 0, height >= 0, approaches >= 0 "
                f"(got {radius}, {height}, {approaches})")
        self.radius, self.height, self.approaches = radius, height, approaches

    def point(self, context, angle, z):
        value = np.array([self.radius * math.cos(angle), self.radius * math.sin(angle), z])
        return np.clip(value, context.bounds.lower, context.bounds.upper)

    def sample(self, context, rng):
        if self.approaches > 0:
            listed = self.enumerate(context)
            return listed[rng.index(len(listed))]
        angle = rng.uniform(0.0, 2.0 * math.pi)
        z = rng.uniform(-self.height, self.height) if self.height > 0 else 0.0
        return self.point(context, angle, z)

    def can_enumerate(self):
        return self.approaches > 0

    def enumerate(self, context):
        if self.approaches == 0:
            raise refinery.PluginError("ring: set approaches > 0 to enumerate")
        angles = [2.0 * math.pi * k / self.approaches for k in range(self.approaches)]
        return [self.point(context, a, z) for z in (0.0, self.height) for a in angles]


class LearnedRing(refinery.LearnableSampler):
    """RingGrasp with a learned preference for angle sectors (REINFORCE, softmax weights)"""

    settings = {"radius": 0.10, "sectors": 8}

    def __init__(self, radius=0.10, sectors=8):
        self.radius, self.sectors = radius, sectors
        self.features = [f"sector_{k}" for k in range(sectors)]
        self.theta = {}     # parameter type -> weights, one per sector
        self.pending = {}   # parameter type -> [(sector, reward or None)] since update()
        self.last_type = None

    def weights(self, kind):
        return self.theta.setdefault(kind, np.zeros(self.sectors))

    def probabilities(self, kind):
        w = self.weights(kind)
        e = np.exp(w - w.max())
        return e / e.sum()

    def sample(self, context, rng):
        p = self.probabilities(context.type)
        u, sector = rng.uniform01(), 0
        while sector < self.sectors - 1 and u >= p[: sector + 1].sum():
            sector += 1
        angle = 2.0 * math.pi * (sector + rng.uniform01()) / self.sectors
        self.pending.setdefault(context.type, []).append([sector, None])
        self.last_type = context.type
        value = np.array([self.radius * math.cos(angle), self.radius * math.sin(angle), 0.0])
        return np.clip(value, context.bounds.lower, context.bounds.upper)

    def observe(self, reward):
        if self.last_type is not None and self.pending.get(self.last_type):
            self.pending[self.last_type][-1][1] = reward

    def update(self, step_size):
        # theta += alpha * (R / epsilon) * sum_i (f(x_i) - E_q[f]), as the learned sampler does.
        for kind, draws in self.pending.items():
            rewarded = [(s, r) for s, r in draws if r is not None]
            if not rewarded:
                continue
            total = sum(r for _, r in rewarded)
            p = self.probabilities(kind)
            gradient = np.zeros(self.sectors)
            for sector, _ in rewarded:
                gradient[sector] += 1.0
                gradient -= p
            self.theta[kind] = self.weights(kind) + step_size * total / len(rewarded) * gradient
        self.pending = {}

    def log_density(self, context, x):
        angle = math.atan2(x[1], x[0]) % (2.0 * math.pi)
        sector = min(int(angle / (2.0 * math.pi) * self.sectors), self.sectors - 1)
        return float(self.weights(context.type)[sector])

    def save(self):
        return {"features": list(self.features),
                "theta": {kind: [float(v) for v in w] for kind, w in sorted(self.theta.items())}}

    def load(self, weights, source):
        if list(weights.get("features", [])) != self.features:
            raise refinery.ConfigError(
                f"{source}: the weights are for features {weights.get('features')}, "
                f"this sampler has {self.features}")
        self.theta = {kind: np.array(w, dtype=float) for kind, w in weights["theta"].items()}
        self.pending = {}


def register():
    refinery.register_sampler("ring", RingGrasp)
    refinery.register_sampler("learned_ring", LearnedRing)


# Scenario 1 with randomized refinement, grasps from the ring, the rest as in the file.
RING_GRASPS = {"plugins": {"samplers": {"grasp_pose": {"plugin": "ring"}}}}


def main():
    register()
    here = os.path.dirname(os.path.abspath(__file__))
    config = refinery.load_config(
        os.path.join(here, "..", "pick_place", "scenario1_randomized.yaml"),
        overrides=RING_GRASPS)
    result = refinery.run(config)
    print(f"solved: {result.solved} ({result.status}); "
          f"{result.final_refinement.mp_calls} motion-planner calls, "
          f"{result.final_refinement.samples} samples")
    for name, parameter in result.parameters.items():
        print(f"  {name:<22} {parameter.type:<18} {np.round(parameter.value, 3)}")
    return 0 if result.solved else 1


if __name__ == "__main__":
    sys.exit(main())
