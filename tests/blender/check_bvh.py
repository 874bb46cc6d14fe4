"""Imports a `signloom animate --format bvh` file into Blender with Blender's own BVH importer
and compares every bone's head, every frame, with the joint positions of the matching
`--format json` document (same INPUT, avatar and fps). Not part of `cargo test` (it needs
Blender); run by hand:

    signloom animate signs.txt --format bvh -o signs.bvh
    signloom animate signs.txt --format json -o signs.json
    blender -b --python tests/blender/check_bvh.py -- signs.bvh signs.json

It prints the number of bones and the worst distance (m); it exits with status 1 if any bone
is more than 0.1 mm from the json position.
"""

import builtins
import json
import sys

import bpy
from mathutils import Vector

# Debian's Blender 3.4 runs on Python 3.11, where the importer's open(path, 'rU') fails.
_open = builtins.open
builtins.open = lambda f, mode="r", *a, **k: _open(f, mode.replace("U", ""), *a, **k)

TOLERANCE_M = 1e-4

bvh_path, json_path = sys.argv[sys.argv.index("--") + 1 :][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
# The file is in centimetres; Blender's default axes (Forward -Z, Up Y) are H-Anim's.
bpy.ops.import_anim.bvh(filepath=bvh_path, global_scale=0.01, update_scene_fps=True)
armature = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
document = json.load(open(json_path))
names = document["joints"]
worst, worst_at = 0.0, None
for frame, positions in enumerate(document["frames"]):
    bpy.context.scene.frame_set(frame + 1)  # Blender's first frame is 1
    for bone in armature.pose.bones:
        p = positions["joints"][names.index(bone.name)]
        wanted = Vector((p[0], -p[2], p[1]))  # H-Anim (x, y up, z forward) in Blender's axes
        distance = ((armature.matrix_world @ bone.head) - wanted).length
        if distance > worst:
            worst, worst_at = distance, (frame, bone.name)
print(f"{len(armature.data.bones)} bones, {len(document['frames'])} frames")
print(f"worst {worst * 1e3:.4f} mm at frame/bone {worst_at}")
sys.exit(1 if worst > TOLERANCE_M else 0)
