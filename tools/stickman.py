#!/usr/bin/env python3
"""Authors the built-in stick-man: skeleton, walk and run cycles, poses.

Writes src/builtin/data.rs (run from the repository root:
`python3 tools/stickman.py > src/builtin/data.rs`). Edit this script, not the
output. The cycles are keyframed from textbook gait curves (hip flexion,
knee flexion in swing with a small bump at loading, ankle, toe push-off, pelvis
rotation, tilt and bob, arms swinging against the legs); each curve is a sum
of a cosine and circular Gaussian bumps, sampled at KEYS keys per cycle with
the last key equal to the first so the clip loops. The poses are hand-set
angles.

Conventions: y up, the character faces +z, its left is +x. Angles are degrees
as (heading about y, pitch about x, bank about z), composed
q = Ry(heading) Rx(pitch) Rz(bank) (the thesis's convertToQuaternion).
Negative thigh pitch swings the leg forward; positive calf pitch bends the knee;
negative foot pitch lifts the toes; positive bank on the left upper arm raises
it sideways (negative on the right).
"""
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
KEYS = 12


def bump(phase, centre, width):
    d = (phase - centre + 0.5) % 1.0 - 0.5
    return math.exp(-0.5 * (d / width) ** 2)


def cos1(phase, shift=0.0):
    return math.cos(2 * math.pi * (phase - shift))


def gait(p):
    """p: gait parameters. Returns a function phase -> (rotations, root position)."""

    def frame(phase):
        rot = {n: [0.0, 0.0, 0.0] for n in NAMES}
        for side, off, sgn in (("l", 0.0, 1.0), ("r", 0.5, -1.0)):
            ph = (phase + off) % 1.0
            hip = p["hip_mean"] + p["hip_amp"] * cos1(ph)
            knee = (p["knee_base"] + p["knee_load"] * bump(ph, 0.12, 0.07)
                    + p["knee_swing"] * bump(ph, p["swing_peak"], p["swing_width"]))
            dorsi = p["ankle_mean"] + p["ankle_amp"] * cos1(ph, 0.85)
            toe = p["toe_push"] * bump(ph, 0.58, 0.06)
            rot["thigh_" + side][1] = -hip
            rot["calf_" + side][1] = knee
            rot["foot_" + side][1] = -dorsi
            rot["toe_" + side][1] = toe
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
        bob = (1 - math.cos(4 * math.pi * phase)) / 2
        root = (p["sway"] * math.sin(2 * math.pi * phase), p["height"] + p["bob"] * bob, 0.0)
        # each thigh abducts against the pelvis' sway, tilt and turn, so each
        # ankle keeps its own line across the body (a foot on the ground
        # does not slide sideways)
        for side in ("l", "r"):
            track = p["track"] if side == "l" else -p["track"]
            keep_ankle_on_track(rot, root, side, track)
        return rot, root

    return frame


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


def ankle_x(rot, root, side):
    """The ankle's x (across the body) by forward kinematics of pelvis, thigh and calf."""
    chain = ["pelvis", "thigh_" + side, "calf_" + side, "foot_" + side]
    offsets = {b[0]: b[2] for b in BONES}
    q = [1.0, 0.0, 0.0, 0.0]
    pos = root
    for k, name in enumerate(chain):
        if k > 0:
            d = qrot(q, offsets[name])
            pos = tuple(a + b for a, b in zip(pos, d))
        q = qmul(q, quat(rot[name]))
    return pos[0]


def keep_ankle_on_track(rot, root, side, track):
    """Sets the thigh's bank so the ankle's x is `track` (secant steps)."""
    thigh = rot["thigh_" + side]
    b0, b1 = thigh[2], thigh[2] + 1.0
    def err(b):
        thigh[2] = b
        return ankle_x(rot, root, side) - track
    e0, e1 = err(b0), err(b1)
    for _ in range(20):
        if abs(e1) < 1e-7 or e1 == e0:
            break
        b0, b1, e0 = b1, b1 - e1 * (b1 - b0) / (e1 - e0), e1
        e1 = err(b1)
    thigh[2] = b1


WALK = dict(cycle=1.1, phase0=0.0, hip_mean=5.0, hip_amp=22.0, knee_base=5.0, knee_load=15.0,
            knee_swing=58.0, swing_peak=0.72, swing_width=0.11, ankle_mean=2.0, ankle_amp=10.0,
            toe_push=20.0, arm_mean=0.0, arm_amp=18.0, arm_out=6.0, elbow_mean=12.0, elbow_amp=14.0,
            pelvis_turn=6.0, pelvis_tilt=3.0, lean=4.0, sway=0.02, height=0.90, bob=0.035, track=0.09)
RUN = dict(cycle=0.7, phase0=0.25, hip_mean=12.0, hip_amp=35.0, knee_base=15.0, knee_load=25.0,
           knee_swing=95.0, swing_peak=0.70, swing_width=0.13, ankle_mean=5.0, ankle_amp=18.0,
           toe_push=30.0, arm_mean=-5.0, arm_amp=35.0, arm_out=10.0, elbow_mean=80.0, elbow_amp=15.0,
           pelvis_turn=9.0, pelvis_tilt=5.0, lean=14.0, sway=0.01, height=0.86, bob=0.06, track=0.08)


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
    frames = [frame((p["phase0"] + k / KEYS) % 1.0) for k in range(KEYS + 1)]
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
    print(clip_table("WALK", "walk", WALK))
    print()
    print(clip_table("RUN", "run", RUN))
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
