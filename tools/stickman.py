#!/usr/bin/env python3
"""Authors the built-in stick-man: skeleton, walk and run cycles, poses.

Writes src/builtin/data.rs (run from the repository root:
`python3 tools/stickman.py > src/builtin/data.rs`). Edit this script, not the
output. The legs of the cycles are authored from where the feet go: in stance
the ball of the foot stays on the ground while it moves back under the body
at the gait's speed (the world moves under an in-place cycle) and the heel
rises about it; the swing carries the ankle a stride on over the ground,
leaving at the speed it had and settling over its next spot before it comes
down; each leg is solved to that path by two-bone IK (its line across the
body kept) and the foot turned to the path's pitch. The rest of the body
(pelvis rotation, tilt and bob, spine, arms swinging against the legs) is
sums of cosines, sampled at KEYS keys per cycle with the last key equal to
the first so the clip loops. The poses are hand-set angles.
`python3 -c 'import stickman; stickman.check(stickman.WALK)'` (in tools/)
prints what a cycle's feet do.

Conventions: y up, the character faces +z, its left is +x. Angles are degrees
as (heading about y, pitch about x, bank about z), composed
q = Ry(heading) Rx(pitch) Rz(bank) (the thesis's convertToQuaternion).
Negative thigh pitch swings the leg forward; positive calf pitch bends the knee;
negative foot pitch lifts the toes; positive bank on the left upper arm raises
it sideways (negative on the right).
"""
import math
import math

BONES = [
    # name, parent, rest offset from the parent's joint (metres)
    ("pelvis", None, (0.0, 0.95, 0.0)),
    ("spine", "pelvis", (0.0, 0.10, 0.0)),
    ("chest", "spine", (0.0, 0.20, 0.0)),
    ("neck", "chest", (0.0, 0.22, 0.0)),
    ("head", "neck", (0.0, 0.10, 0.0)),
    ("clavicle_l", "chest", (0.04, 0.17, 0.0)),
    ("upperarm_l", "clavicle_l", (0.15, 0.0, 0.0)),
    ("forearm_l", "upperarm_l", (0.0, -0.28, 0.0)),
    ("hand_l", "forearm_l", (0.0, -0.25, 0.0)),
    ("clavicle_r", "chest", (-0.04, 0.17, 0.0)),
    ("upperarm_r", "clavicle_r", (-0.15, 0.0, 0.0)),
    ("forearm_r", "upperarm_r", (0.0, -0.28, 0.0)),
    ("hand_r", "forearm_r", (0.0, -0.25, 0.0)),
    ("thigh_l", "pelvis", (0.10, -0.05, 0.0)),
    ("calf_l", "thigh_l", (0.0, -0.43, 0.0)),
    ("foot_l", "calf_l", (0.0, -0.42, 0.0)),
    ("toe_l", "foot_l", (0.0, -0.05, 0.13)),
    ("thigh_r", "pelvis", (-0.10, -0.05, 0.0)),
    ("calf_r", "thigh_r", (0.0, -0.43, 0.0)),
    ("foot_r", "calf_r", (0.0, -0.42, 0.0)),
    ("toe_r", "foot_r", (0.0, -0.05, 0.13)),
]
NAMES = [b[0] for b in BONES]
KEYS = 48


def cos1(phase, shift=0.0):
    return math.cos(2 * math.pi * (phase - shift))


def quint(x0, v0, x1, v1, s):
    """Quintic Hermite on [0, 1]: positions and velocities at both ends, no acceleration there."""
    h0 = 1 - 10 * s**3 + 15 * s**4 - 6 * s**5
    h1 = s - 6 * s**3 + 8 * s**4 - 3 * s**5
    h3 = -4 * s**3 + 7 * s**4 - 3 * s**5
    h2 = 1 - h0
    return h0 * x0 + h1 * v0 + h2 * x1 + h3 * v1


def smooth(x):
    x = min(max(x, 0.0), 1.0)
    return x * x * (3 - 2 * x)


# the ball of the foot from the ankle, at rest (the toe bone's offset)
BALL = (0.0, -0.05, 0.13)


def rx(a, v):
    """v turned by a (radians) about x: positive a lowers a point ahead (+z)."""
    c, s_ = math.cos(a), math.sin(a)
    return (v[0], v[1] * c - v[2] * s_, v[1] * s_ + v[2] * c)


def foot_path(p, ph):
    """Where one leg's ankle is (y, z from under the hip's rest line) and its
    foot's pitch (radians, heel up positive) at that leg's phase `ph` (0:
    the foot lands). In stance the ball of the foot moves back at the gait's
    speed on the ground (in place: the world moves under it), the heel rising
    about it over the stance's last part; the swing carries the ankle from
    lift-off to the next landing, leaving at the velocity the stance ends
    with and arriving at the next stance's (no step where the foot leaves or
    meets the ground), with a clearance bump that rises early and settles
    late, so the foot is up before it moves fast and has stopped over its
    spot by the time it is down."""
    duty, cycle, v = p["duty"], p["cycle"], p["speed"]
    land = p["land"]  # the ball's z at landing

    def stance(u):
        t = u * cycle
        ball_z = land - v * t
        x = min(max((u - p["heel_from"] * duty) / ((1 - p["heel_from"]) * duty), 0.0), 1.0)
        # (slowly while the ankle is low, then faster: a heel just off the
        # ground moves the ankle along it; it leaves still turning)
        lift = p["heel_off"] * x ** p["heel_pow"]
        off = rx(lift, BALL)
        return (0.0 - off[1], ball_z - off[2], lift)

    if ph < duty:
        return stance(ph)
    # the swing, s in [0, 1]: up by the clearance early and down late (the
    # heel's rise has it off the ground already)
    s_ = (ph - duty) / (1 - duty)
    y0, z0, a0 = stance(duty)
    y1, z1, a1 = stance(0.0)
    swing_t = (1 - duty) * cycle
    # the ankle's velocity as it leaves the stance (the heel still turning
    # about the ball), per unit of the swing's s, over the ground
    e = 1e-5
    yb, zb, ab = stance(duty - e)
    k = (1 - duty) / e
    vy0, vz0, va0 = (y0 - yb) * k, (z0 - zb) * k + v * swing_t, (a0 - ab) * k
    # over the ground: from there a stride on, leaving at the speed it had
    # and arriving at rest with no acceleration or jerk (it settles over
    # its spot before it is down)
    way = z1 - z0 + v * swing_t
    zw = way * (35 * s_**4 - 84 * s_**5 + 70 * s_**6 - 20 * s_**7) + vz0 * s_ * (1 - s_) ** 4
    z = z0 + zw - v * swing_t * s_
    up = smooth(s_ / p["rise"]) * smooth((1 - s_) / p["fall"])
    y = quint(y0, vy0, y1, 0.0, s_) + p["clear"] * up
    a = quint(a0, va0, a1, 0.0, s_) - p["toe_up"] * up
    return (y, z, a)


def gait(p):
    """p: gait parameters. Returns a function phase -> (rotations, root position)."""

    def frame(phase, guess):
        rot = {n: [0.0, 0.0, 0.0] for n in NAMES}
        for side, off, sgn in (("l", 0.0, 1.0), ("r", 0.5, -1.0)):
            ph = (phase + off) % 1.0
            # the arm on this side swings against this side's leg
            rot["upperarm_" + side][1] = p["arm_mean"] + p["arm_amp"] * cos1(ph)
            rot["upperarm_" + side][2] = sgn * p["arm_out"]
            rot["forearm_" + side][1] = -(p["elbow_mean"] + p["elbow_amp"] * (1 - cos1(ph)) / 2)
            rot["hand_" + side][1] = -5.0
        # the pelvis drops on the swinging leg's side, once a cycle (its
        # obliquity peaks at mid-stance, about 0.3 of each leg's cycle)
        tilt = p["pelvis_tilt"] * cos1(phase, 0.3)
        rot["pelvis"] = [-p["pelvis_turn"] * cos1(phase), p["lean"] * 0.3, tilt]
        rot["spine"] = [0.5 * p["pelvis_turn"] * cos1(phase), p["lean"] * 0.4, -0.5 * tilt]
        rot["chest"] = [0.9 * p["pelvis_turn"] * cos1(phase), p["lean"] * 0.3, 0.0]
        rot["neck"] = [-0.2 * p["pelvis_turn"] * cos1(phase), -0.5 * p["lean"], 0.0]
        rot["head"] = [-0.2 * p["pelvis_turn"] * cos1(phase), -0.3 * p["lean"], 0.0]
        # the pelvis bobs twice a cycle: a walk is highest at mid-stance
        # (the stance leg vaults over its foot), a run lowest (it loads)
        mid = p["duty"] / 2
        bob = p["bob"] * (1 + math.cos(4 * math.pi * (phase - mid))) / 2
        root = (p["sway"] * math.sin(2 * math.pi * phase), p["height"] + bob, 0.0)
        # each leg reaches its ankle's path (two-bone, by Gauss-Newton on the
        # thigh's pitch and bank and the calf's pitch), its own line across
        # the body kept, then the foot turns to the path's pitch
        for side in ("l", "r"):
            ph = (phase + (0.0 if side == "l" else 0.5)) % 1.0
            track = p["track"] if side == "l" else -p["track"]
            y, z, lift = foot_path(p, ph)
            reach_leg(rot, root, side, (track, y, z), guess)
            pitch_foot(rot, root, side, lift)
        return rot, root

    return frame


def leg_points(rot, root, side):
    """World positions of hip, knee, ankle and ball."""
    chain = ["pelvis", "thigh_" + side, "calf_" + side, "foot_" + side, "toe_" + side]
    offsets = {b[0]: b[2] for b in BONES}
    q = [1.0, 0.0, 0.0, 0.0]
    pos = root
    pts = []
    for k, name in enumerate(chain):
        if k > 0:
            d = qrot(q, offsets[name])
            pos = tuple(a + b for a, b in zip(pos, d))
            pts.append(pos)
        q = qmul(q, quat(rot[name]))
    return pts


def reach_leg(rot, root, side, goal, guess):
    """Sets the thigh's pitch and bank and the calf's pitch so the ankle is at
    `goal` (Gauss-Newton from the last solution in `guess`, which it updates)."""
    thigh, calf = rot["thigh_" + side], rot["calf_" + side]
    thigh[1], thigh[2], calf[1] = guess.get(side, (-10.0, 0.0, 30.0))

    def err():
        a = leg_points(rot, root, side)[2]
        return [a[i] - goal[i] for i in range(3)]

    vars_ = [(thigh, 1), (thigh, 2), (calf, 1)]
    for _ in range(30):
        e = err()
        if max(abs(x) for x in e) < 1e-7:
            break
        jac = []
        for (arr, i) in vars_:
            arr[i] += 1e-3
            e2 = err()
            arr[i] -= 1e-3
            jac.append([(e2[k] - e[k]) / 1e-3 for k in range(3)])
        # the step d with sum_j jac[j][k] d_j = -e[k]
        m = [[jac[j][k] for j in range(3)] for k in range(3)]
        d = solve3(m, [-x for x in e])
        for (arr, i), dj in zip(vars_, d):
            arr[i] += max(-20.0, min(20.0, dj))
    if calf[1] < 0:
        hip = leg_points(rot, root, side)[0]
        raise SystemExit(f"knee bent backwards: {side} {goal}, {math.dist(hip, goal) / 0.85:.3f} of the leg")
    if max(abs(x) for x in err()) > 1e-5:
        MISSED.append((side, goal, max(abs(x) for x in err())))
    guess[side] = (thigh[1], thigh[2], calf[1])


# legs that did not reach their path (main refuses to write a cycle with any)
MISSED = []


def solve3(m, b):
    """x with m x = b, 3 x 3 (Cramer's rule)."""
    det = lambda a: (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                     - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                     + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    d = det(m)
    out = []
    for j in range(3):
        mj = [row_[:] for row_ in m]
        for k in range(3):
            mj[k][j] = b[k]
        out.append(det(mj) / d)
    return out


def pitch_foot(rot, root, side, lift):
    """Sets the foot's pitch so its ball lies at `lift` (heel up) from the ankle, in the sagittal plane."""
    foot = rot["foot_" + side]
    want = rx(lift, BALL)
    want_angle = math.atan2(want[1], want[2])

    def err(p_):
        foot[1] = p_
        pts = leg_points(rot, root, side)
        ank, ball = pts[2], pts[3]
        return math.atan2(ball[1] - ank[1], ball[2] - ank[2]) - want_angle

    b0, b1 = foot[1], foot[1] + 1.0
    e0, e1 = err(b0), err(b1)
    for _ in range(30):
        if abs(e1) < 1e-9 or e1 == e0:
            break
        b0, b1, e0 = b1, b1 - e1 * (b1 - b0) / (e1 - e0), e1
        e1 = err(b1)
    foot[1] = b1
    # the toe stays flat on the ground while the heel rises
    rot["toe_" + side][1] = 0.0


def quat(hpb):
    """(w, x, y, z) of Ry(heading) Rx(pitch) Rz(bank), degrees."""
    def axis(a, i):
        h = math.radians(a) / 2
        q = [math.cos(h), 0.0, 0.0, 0.0]
        q[1 + i] = math.sin(h)
        return q
    return qmul(qmul(axis(hpb[0], 1), axis(hpb[1], 0)), axis(hpb[2], 2))


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw]


def qrot(q, v):
    w, x, y, z = qmul(qmul(q, [0.0] + list(v)), [q[0], -q[1], -q[2], -q[3]])
    return (x, y, z)


# duty: the stance's share of the cycle; speed: the ground's under the
# planted foot (m/s); land: the ball's z (ahead of the hip's rest) as it
# lands; heel_off: the heel's rise at lift-off (radians) from heel_from of
# the stance, as the power heel_pow of the time (slowly while the ankle is
# low); clear: the swing's ankle clearance (m); toe_up: the foot's
# pitch up mid-swing (radians); bob: the pelvis' rise at mid-stance
# over its height at mid-swing (negative: its fall)
WALK = dict(cycle=1.1, phase0=0.0, duty=0.62, speed=1.07, land=0.40, heel_off=0.9, heel_from=0.5, heel_pow=2.0,
            clear=0.06, rise=0.3, fall=0.2, toe_up=0.15, arm_mean=0.0, arm_amp=18.0, arm_out=6.0, elbow_mean=12.0, elbow_amp=14.0,
            pelvis_turn=6.0, pelvis_tilt=3.0, lean=4.0, sway=0.02, height=0.88, bob=0.055, track=0.09)
RUN = dict(cycle=0.7, phase0=0.25, duty=0.32, speed=2.57, land=0.31, heel_off=0.8, heel_from=0.1, heel_pow=2.0,
           clear=0.16, rise=0.3, fall=0.25, toe_up=0.2, arm_mean=-5.0, arm_amp=35.0, arm_out=10.0, elbow_mean=80.0, elbow_amp=15.0,
           pelvis_turn=9.0, pelvis_tilt=5.0, lean=14.0, sway=0.01, height=0.93, bob=-0.02, track=0.08)


def pose(**angles):
    rot = {n: [0.0, 0.0, 0.0] for n in NAMES}
    for name, hpb in angles.items():
        rot[name] = list(hpb)
    return rot


POSES = {
    "stoop": pose(spine=(0, 30, 0), chest=(0, 20, 0), neck=(0, -15, 0), head=(0, -12, 0),
                  upperarm_l=(0, -35, 6), upperarm_r=(0, -35, -6), forearm_l=(0, -15, 0), forearm_r=(0, -15, 0)),
    "crouch": pose(pelvis=(0, 10, 0), spine=(0, 25, 0), chest=(0, 10, 0), neck=(0, -20, 0), head=(0, -10, 0),
                   thigh_l=(0, -85, 0), thigh_r=(0, -85, 0), calf_l=(0, 110, 0), calf_r=(0, 110, 0),
                   foot_l=(0, -25, 0), foot_r=(0, -25, 0),
                   upperarm_l=(0, -30, 8), upperarm_r=(0, -30, -8), forearm_l=(0, -40, 0), forearm_r=(0, -40, 0)),
    "arms_raised": pose(chest=(0, -5, 0), head=(0, -10, 0), upperarm_l=(0, 0, 165), upperarm_r=(0, 0, -165),
                        forearm_l=(0, -10, 0), forearm_r=(0, -10, 0)),
    "sad": pose(spine=(0, 10, 0), chest=(0, 15, 0), neck=(0, 25, 0), head=(0, 20, 0),
                clavicle_l=(-12, 0, 0), clavicle_r=(12, 0, 0), upperarm_l=(0, 5, 2), upperarm_r=(0, 5, -2),
                forearm_l=(0, -5, 0), forearm_r=(0, -5, 0)),
    "enthusiastic": pose(spine=(0, -5, 0), chest=(0, -10, 0), neck=(0, -5, 0), head=(0, -15, 0),
                         upperarm_l=(0, -50, 25), upperarm_r=(0, -50, -25), forearm_l=(0, -100, 0), forearm_r=(0, -100, 0),
                         hand_l=(0, -20, 0), hand_r=(0, -20, 0)),
}
POSE_ROOT = {"crouch": (0.0, 0.62, 0.0)}


def fmt(v):
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s + ".0" if "." not in s else s


def row(vals):
    return "[" + ", ".join(fmt(v) for v in vals) + "]"


def clip_table(ident, name, p):
    frame = gait(p)
    times = [p["cycle"] * k / KEYS for k in range(KEYS + 1)]
    # (each key's legs solved from the last key's)
    guess = {}
    frames = [frame((p["phase0"] + k / KEYS) % 1.0, guess) for k in range(KEYS + 1)]
    frames[-1] = frames[0]
    out = [f"/// The built-in {name} cycle: {p['cycle']} s, {KEYS} keys per cycle plus the closing key.",
           f"pub(super) const {ident}: ClipTable = ClipTable {{",
           f"    name: \"{name}\",",
           "    times: &[" + ", ".join(fmt(t) for t in times) + "],",
           "    // per bone, one (heading, pitch, bank) in degrees per key",
           "    rotations: &["]
    for n in NAMES:
        out.append(f"        // {n}")
        out.append("        &[" + ", ".join(row(f[0][n]) for f in frames) + "],")
    out.append("    ],")
    out.append("    // pelvis position per key (metres)")
    out.append("    root: &[" + ", ".join(row(f[1]) for f in frames) + "],")
    out.append("};")
    return "\n".join(out)


def main():
    print("// Generated by tools/stickman.py: edit the script, not this file.")
    print("//! The built-in stick-man's tables (see `tools/stickman.py` for how they were authored).")
    print()
    print("use super::{BoneTable, ClipTable, PoseTable};")
    print()
    print("/// Bones in order: name, parent index, rest offset from the parent's joint (metres).")
    print("pub(super) const BONES: &[BoneTable] = &[")
    for name, parent, off in BONES:
        pi = "None" if parent is None else f"Some({NAMES.index(parent)})"
        print(f"    BoneTable {{ name: \"{name}\", parent: {pi}, offset: {row(off)} }},")
    print("];")
    print()
    walk, run = clip_table("WALK", "walk", WALK), clip_table("RUN", "run", RUN)
    if MISSED:
        raise SystemExit(f"{len(MISSED)} keys' legs did not reach their paths (worst {max(m[2] for m in MISSED):.2e} m)")
    print(walk)
    print()
    print(run)
    print()
    print("/// The built-in poses: one (heading, pitch, bank) in degrees per bone.")
    print("pub(super) const POSES: &[PoseTable] = &[")
    for pname, rot in POSES.items():
        root = POSE_ROOT.get(pname)
        print("    PoseTable {")
        print(f"        name: \"{pname}\",")
        print("        rotations: &[")
        for n in NAMES:
            print(f"            {row(rot[n])}, // {n}")
        print("        ],")
        print(f"        root: {'None' if root is None else 'Some(' + row(root) + ')'},")
        print("    },")
    print("];")


if __name__ == "__main__":
    main()


def check(p):
    """Prints what the cycle's feet do (run: python3 -c 'import stickman; stickman.check(stickman.WALK)')."""
    frame = gait(p)
    guess = {}
    n = 480
    pts = []
    for k in range(n + 1):
        rot, root = frame(k / n, guess)
        a = leg_points(rot, root, "l")
        pts.append((a, rot["calf_l"][1], rot["thigh_l"][1]))
    low = min(q[0][2][1] for q in pts)
    dt = p["cycle"] / n
    skating = 0
    reach = max(math.dist(q[0][0], q[0][2]) / 0.85 for q in pts)
    for k in range(1, n + 1):
        a0, a1 = pts[k - 1][0][2], pts[k][0][2]
        vz = (a1[2] - a0[2]) / dt + p["speed"]
        vx = (a1[0] - a0[0]) / dt
        if a1[1] <= low + 0.05 and math.hypot(vx, vz) > 0.5:
            skating += 1
    ball_low = min(q[0][3][1] for q in pts)
    print(f"missed {len(MISSED)} (worst {max((m[2] for m in MISSED), default=0):.4f} m)")
    MISSED.clear()
    print(f"reach {reach:.3f} of the leg; skating {skating} of {n} ({100*skating/n:.1f} %); ankle low {low:.3f}; ball low {ball_low:.3f}; knee {min(q[1] for q in pts):.1f}..{max(q[1] for q in pts):.1f}; thigh {min(q[2] for q in pts):.1f}..{max(q[2] for q in pts):.1f}")
