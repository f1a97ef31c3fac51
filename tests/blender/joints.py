# Run by Blender: blender -b --factory-startup --python joints.py -- FILE OUT.json RATE FRAMES [ACTION]
# Imports FILE (.bvh or .glb/.gltf) with Blender's own importer, and writes
# every bone's head in the world at each of FRAMES frames (0-based sample
# indices at RATE Hz), keyed by bone name, for the posewarp test to compare
# with its own forward kinematics; with ACTION (a glTF animation's name),
# that animation is played, and each skinned mesh's deformed bounds are
# written too. Blender is Z-up; posewarp's files are
# Y-up: the importers convert, and the positions are written as Blender has
# them (the test maps the axes back).
import json
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
path, out, rate, frames = argv[0], argv[1], float(argv[2]), [int(f) for f in argv[3].split(",")]
wanted = argv[4] if len(argv) > 4 else None

scene = bpy.context.scene
scene.render.fps = int(round(rate))
scene.render.fps_base = scene.render.fps / rate
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj, do_unlink=True)
if path.endswith(".bvh"):
    # Debian's Blender 3.4 BVH importer opens files with mode "rU", which
    # Python 3.11 refuses: its module gets an open that drops the "U"
    import builtins

    import io_anim_bvh.import_bvh as import_bvh

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

    import_bvh.open = open_without_u
    bpy.ops.import_anim.bvh(filepath=path, frame_start=1, use_fps_scale=False, update_scene_fps=False,
                            update_scene_duration=True, rotate_mode="NATIVE")
    first = 1
else:
    # Debian's Blender 3.4 glTF importer uses numpy.bool, which numpy 1.24
    # (Debian's) no longer has: the builtin it stood for
    import numpy

    if not hasattr(numpy, "bool") or numpy.bool is not bool:
        numpy.bool = bool
    bpy.ops.import_scene.gltf(filepath=path)
    first = None
arm = next(o for o in scene.objects if o.type == "ARMATURE")
if wanted is not None:
    # the importer names an action after its animation (and, in some
    # versions, the armature after an underscore)
    named = [a for a in bpy.data.actions if a.name == wanted or a.name.startswith(wanted + "_")]
    if not named:
        raise SystemExit("no action %r among %r" % (wanted, [a.name for a in bpy.data.actions]))
    arm.animation_data_create()
    arm.animation_data.action = named[0]
if first is None:
    # the glTF importer puts time 0 on the scene's frame of 0 s
    action = arm.animation_data.action if arm.animation_data else None
    first = int(round(action.frame_range[0])) if action else 1
result = {"first": first, "frames": {}}
for f in frames:
    scene.frame_set(first + f)
    bpy.context.view_layer.update()
    mw = arm.matrix_world
    result["frames"][str(f)] = {b.name: list(mw @ b.head) for b in arm.pose.bones}
    if wanted is not None:
        graph = bpy.context.evaluated_depsgraph_get()
        boxes = []
        for o in scene.objects:
            if o.type == "MESH" and any(m.type == "ARMATURE" for m in o.modifiers):
                e = o.evaluated_get(graph)
                mesh = e.to_mesh()
                pts = [e.matrix_world @ v.co for v in mesh.vertices]
                boxes.append([[min(p[i] for p in pts) for i in range(3)], [max(p[i] for p in pts) for i in range(3)]])
                e.to_mesh_clear()
        result.setdefault("skinned", {})[str(f)] = boxes
with open(out, "w") as fh:
    json.dump(result, fh)
