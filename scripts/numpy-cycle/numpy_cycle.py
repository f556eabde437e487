"""The particle planning cycle as a researcher would write it with numpy and filterpy.

The same problem as the `road_tracking` case of `crates/predict/benches/common/mod.rs`:
N = 10^5 road particles on a 7 x 7 grid of two-way streets (100 m blocks) tracking a car
(5-15 m/s, speed noise 1 m/s, U-turn probability 0.05 at intersections), a UAV 40 m south
of it with an 80 m field of view, P_d = 1, detection noise 3 m, and M = 10^3 candidate
destinations reachable in 1 s (10-14 m/s, at most 30 deg of turn). One cycle:

1. predict: speed draw, drive along the lanes (branch uniformly at junctions, U-turn with
   probability p at intersections, turn around at dead ends), point on the lane;
2. update: Gaussian likelihood of the detection inside the field of view, normalise;
3. resample: filterpy's `systematic_resample` when ESS < N / 2;
4. estimate: weighted mean and spread;
5. plan: M candidates, each scored by brute force (weight of the particles within the
   field of view of the candidate), the best picked.

`cycle(state, rng)` runs one cycle on a copy-free state; `tracked_state()` makes the state
after five tracked cycles, as the Rust scenario does (not timed). Written plainly, in the
style of the filterpy book: vectorised over particles, a Python loop over candidates.
"""

import numpy as np
from filterpy.monte_carlo import systematic_resample

N = 100_000
M = 1_000
FOV_M = 80.0
SIGMA_M = 3.0
P_D = 1.0
V_MIN, V_MAX, V_STD, P_UTURN = 5.0, 15.0, 1.0, 0.05
K, BLOCK_M = 7, 100.0


class Grid:
    """A K x K grid of two-way streets: lanes (two per edge) and their neighbours."""

    def __init__(self):
        self.nodes = np.array([[(i % K) * BLOCK_M, (i // K) * BLOCK_M] for i in range(K * K)])
        edges = []
        for y in range(K):
            for x in range(K):
                i = y * K + x
                if x + 1 < K:
                    edges.append((i, i + 1))
                if y + 1 < K:
                    edges.append((i, i + K))
        lane_from, lane_to = [], []
        for a, b in edges:
            lane_from += [a, b]
            lane_to += [b, a]
        self.lane_from = np.array(lane_from)
        self.lane_to = np.array(lane_to)
        self.reverse = np.arange(len(lane_from)) ^ 1
        self.length = np.linalg.norm(
            self.nodes[self.lane_to] - self.nodes[self.lane_from], axis=1
        )
        outs = [[] for _ in range(len(self.nodes))]
        for lane, node in enumerate(lane_from):
            outs[node].append(lane)
        self.degree = np.array([len(o) for o in outs])
        self.out = np.full((len(self.nodes), 4), -1)
        for node, o in enumerate(outs):
            self.out[node, : len(o)] = o

    def closest(self, p):
        """The lane and offset of the road point closest to each row of p."""
        a = self.nodes[self.lane_from]
        b = self.nodes[self.lane_to]
        ab = b - a
        t = np.clip(
            ((p[:, None, :] - a[None]) * ab[None]).sum(-1) / (ab * ab).sum(-1), 0.0, 1.0
        )
        q = a[None] + t[..., None] * ab[None]
        lane = np.linalg.norm(p[:, None, :] - q, axis=2).argmin(1)
        return lane, t[np.arange(len(p)), lane] * self.length[lane]

    def point(self, lane, off):
        a = self.nodes[self.lane_from[lane]]
        b = self.nodes[self.lane_to[lane]]
        return a + (b - a) * (off / self.length[lane])[:, None]


def predict(g, s, rng, dt=1.0):
    lane, off = s["lane"], s["off"]
    speed = np.clip(s["base"] + V_STD * rng.standard_normal(len(lane)), V_MIN, V_MAX)
    rem = speed * dt
    active = np.arange(len(lane))
    while active.size:
        l = lane[active]
        left = g.length[l] - off[active]
        done = rem[active] < left
        off[active[done]] += rem[active[done]]
        cross = active[~done]
        if cross.size == 0:
            break
        rem[cross] -= left[~done]
        off[cross] = 0.0
        lc = lane[cross]
        node = g.lane_to[lc]
        rev = g.reverse[lc]
        uturn = (g.degree[node] >= 3) & (rng.random(cross.size) < P_UTURN)
        n_fwd = g.degree[node] - 1
        pick = (rng.random(cross.size) * n_fwd).astype(int)
        cand = g.out[node]
        valid = (cand >= 0) & (cand != rev[:, None])
        sel = valid & (np.cumsum(valid, axis=1) - 1 == pick[:, None])
        nxt = cand[np.arange(cross.size), sel.argmax(1)]
        nxt = np.where((n_fwd == 0) | uturn, rev, nxt)
        lane[cross] = nxt
        active = cross
    s["speed"] = speed
    s["pos"] = g.point(lane, off)


def update(s, uav, z):
    pos, w = s["pos"], s["w"]
    in_view = np.linalg.norm(pos - uav, axis=1) <= FOV_M
    d2 = np.sum((pos - z) ** 2, axis=1)
    w *= P_D * in_view * np.exp(-d2 / (2 * SIGMA_M**2))
    w += 1e-300
    w /= np.sum(w)


def resample_if_needed(s):
    w = s["w"]
    if 1.0 / np.sum(np.square(w)) < len(w) / 2:
        idx = systematic_resample(w)
        for k in ("lane", "off", "base", "speed", "pos"):
            s[k] = s[k][idx]
        s["w"] = np.full(len(w), 1.0 / len(w))


def estimate(s):
    mean = np.average(s["pos"], weights=s["w"], axis=0)
    spread = np.sqrt(np.average(np.sum((s["pos"] - mean) ** 2, axis=1), weights=s["w"]))
    return mean, spread


def candidates(uav, heading, rng):
    """M points reachable in 1 s: 10-14 m, at most 30 deg either side of the heading."""
    r = rng.uniform(10.0, 14.0, M)
    a = heading + np.radians(30.0) * rng.uniform(-1.0, 1.0, M)
    return uav + np.stack([r * np.cos(a), r * np.sin(a)], axis=1)


def plan(s, uav, heading, rng):
    cands = candidates(uav, heading, rng)
    pos, w = s["pos"], s["w"]
    scores = np.empty(M)
    for j, c in enumerate(cands):
        scores[j] = w[np.linalg.norm(pos - c, axis=1) <= FOV_M].sum()
    return cands[np.argmax(scores)]


def cycle(g, s, uav, z, rng):
    predict(g, s, rng)
    update(s, uav, z)
    resample_if_needed(s)
    estimate(s)
    return plan(s, uav, np.pi / 2, rng)


def tracked_state(rng):
    """The grid, the particles after five tracked cycles, the UAV and the next detection."""
    g = Grid()
    start = np.array([290.0, 300.0])
    drawn = start + 10.0 * rng.standard_normal((N, 2))
    lane = np.empty(N, dtype=int)
    off = np.empty(N)
    for k in range(0, N, 5_000):
        lane[k : k + 5_000], off[k : k + 5_000] = g.closest(drawn[k : k + 5_000])
    flip = rng.random(N) < 0.5
    off = np.where(flip, g.length[lane] - off, off)
    lane = np.where(flip, g.reverse[lane], lane)
    base = rng.uniform(V_MIN, V_MAX, N)
    s = {"lane": lane, "off": off, "base": base, "speed": base.copy(), "w": np.full(N, 1.0 / N)}
    s["pos"] = g.point(lane, off)
    # The target: a particle of its own, driven the same way.
    t = {k: v[:1].copy() for k, v in s.items()}
    for _ in range(5):
        predict(g, t, rng)
        predict(g, s, rng)
        uav = t["pos"][0] - np.array([0.0, 40.0])
        z = t["pos"][0] + SIGMA_M * rng.standard_normal(2)
        update(s, uav, z)
        resample_if_needed(s)
    predict(g, t, rng)
    uav = t["pos"][0] - np.array([0.0, 40.0])
    z = t["pos"][0] + SIGMA_M * rng.standard_normal(2)
    return g, s, uav, z


def copy_state(s):
    return {k: v.copy() for k, v in s.items()}
