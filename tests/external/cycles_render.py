"""Renders an appear scene with Blender's Cycles, the independent reference (issue 17, point 5).

Run by Blender: blender -b --factory-startup --python cycles_render.py -- SCENE.json OUT.exr
    --spp N --bounces B [--camera K] [--size WxH] [--seed S]

SCENE.json is a scene file written by `appear scene export` (its OBJ, its MTL with kd textures,
cameras, point lights and the environment map). The mapping between the two models, documented
in docs/rendering.md:
- kd -> a Diffuse BSDF of roughness 0 (Lambertian), ks and g -> a Glossy BSDF (Beckmann,
  Cycles roughness r = (2 / (g + 2))^(1/4), so that its alpha r² matches the Phong lobe's width;
  the lobe shapes still differ), added; no Fresnel on either side;
- map_Kd -> an Image Texture (linear, bilinear, repeat) times kd into the diffuse colour;
- the environment -> the world's Environment Texture (equirectangular, linear), turned to
  appear's layout (build_world), its scale as the Background strength;
- emission Ke -> an Emission shader of strength 1 (radiance), on the front face only as
  appear's area lights (Geometry.Backfacing selects the diffuse part alone behind);
- point lights -> Blender point lights of radius 0 and power 4π² I (Cycles divides a point
  light's watts by 4π for intensity and by π once more for its radiance convention);
- appear's B reflections -> Cycles max_bounces B - 1 (Cycles counts bounces after the first);
- Cycles' biasing defaults turned off: no indirect or direct clamp, no glossy filter, a 1-pixel
  box pixel filter, no denoising (Debian's build has no OpenImageDenoise anyway).
"""

import argparse
import json
import math
import os
import sys

import bpy
from mathutils import Vector


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(prog="cycles_render.py")
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--bounces", type=int, default=8)
    ap.add_argument("--camera", type=int, default=0)
    ap.add_argument("--size", default="")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=0)
    return ap.parse_args(argv)


def read_mtl(path):
    materials, current = {}, None
    for line in open(path, encoding="utf-8"):
        words = line.split()
        if not words or words[0].startswith("#"):
            continue
        if words[0] == "newmtl":
            current = materials.setdefault(words[1], {"Kd": [0.5] * 3, "Ks": [0.0] * 3,
                                                      "Ns": 1.0, "Ke": [0.0] * 3})
        elif current is not None and words[0] in ("Kd", "Ks", "Ke"):
            current[words[0]] = [float(v) for v in words[1:4]]
        elif current is not None and words[0] == "Ns":
            current["Ns"] = float(words[1])
        elif current is not None and words[0] == "map_Kd":
            # appear scene export writes linear EXR textures, named with no options or spaces.
            current["map_Kd"] = os.path.join(os.path.dirname(path), words[-1])
        elif current is not None and words[0].startswith("map_") or words[0] == "bump":
            raise SystemExit(f"cycles_render.py: only map_Kd is mapped ({line.strip()})")
    return materials


def to_blender(v):
    """OBJ's (x, y, z), y up, as the OBJ importer (forward -Z, up Y) places it: (x, -z, y)."""
    return Vector((v[0], -v[2], v[1]))


def linear_image(path):
    image = bpy.data.images.load(path)
    image.colorspace_settings.name = "Non-Color"  # appear's values are linear Rec.709 already
    return image


def build_world(environment, folder):
    """appear's latitude-longitude map: its centre column looks along appear's -z (Blender's +Y),
    x growing towards +x (Blender's +X), the top row up; Blender's equirectangular lookup
    (u = 1/2 - atan2(y, x) / 2 pi) has its centre along +X with u growing towards -Y, so the lookup
    direction is turned -90 degrees about +Z, and by appear's rotation about its +y (Blender's
    +Z, the same sense) the other way."""
    world = bpy.data.worlds.new("environment")
    world.use_nodes = True
    nodes, links = world.node_tree.nodes, world.node_tree.links
    background = nodes["Background"]
    background.inputs["Strength"].default_value = environment.get("scale", 1.0)
    texture = nodes.new("ShaderNodeTexEnvironment")
    texture.image = linear_image(os.path.join(folder, environment["file"]))
    texture.interpolation = "Linear"
    texture.projection = "EQUIRECTANGULAR"
    coordinates = nodes.new("ShaderNodeTexCoord")
    mapping = nodes.new("ShaderNodeMapping")
    mapping.vector_type = "POINT"
    mapping.inputs["Rotation"].default_value = (
        0.0, 0.0, math.radians(-90.0 - environment.get("rotation_degrees", 0.0)))
    links.new(coordinates.outputs["Generated"], mapping.inputs["Vector"])
    links.new(mapping.outputs["Vector"], texture.inputs["Vector"])
    links.new(texture.outputs["Color"], background.inputs["Color"])
    return world


def build_material(name, m):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.clear()
    out = nodes.new("ShaderNodeOutputMaterial")
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*m["Kd"], 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    if "map_Kd" in m:
        # kd times the texture (linear values, so no colour transform), bilinear and repeated
        # as appear samples it, on the OBJ's uvs.
        texture = nodes.new("ShaderNodeTexImage")
        texture.image = linear_image(m["map_Kd"])
        texture.interpolation = "Linear"
        texture.extension = "REPEAT"
        times = nodes.new("ShaderNodeMixRGB")
        times.blend_type = "MULTIPLY"
        times.inputs["Fac"].default_value = 1.0
        links.new(texture.outputs["Color"], times.inputs["Color1"])
        times.inputs["Color2"].default_value = (*m["Kd"], 1.0)
        links.new(times.outputs["Color"], diffuse.inputs["Color"])
    surface = diffuse.outputs["BSDF"]
    if any(c > 0 for c in m["Ks"]):
        glossy = nodes.new("ShaderNodeBsdfGlossy")
        glossy.distribution = "BECKMANN"
        glossy.inputs["Color"].default_value = (*m["Ks"], 1.0)
        glossy.inputs["Roughness"].default_value = (2.0 / (m["Ns"] + 2.0)) ** 0.25
        add = nodes.new("ShaderNodeAddShader")
        links.new(surface, add.inputs[0])
        links.new(glossy.outputs["BSDF"], add.inputs[1])
        surface = add.outputs["Shader"]
    if any(c > 0 for c in m["Ke"]):
        emission = nodes.new("ShaderNodeEmission")
        emission.inputs["Color"].default_value = (*m["Ke"], 1.0)
        emission.inputs["Strength"].default_value = 1.0
        lit = nodes.new("ShaderNodeAddShader")
        links.new(surface, lit.inputs[0])
        links.new(emission.outputs["Emission"], lit.inputs[1])
        # Front only: behind, the reflection alone.
        geometry = nodes.new("ShaderNodeNewGeometry")
        mix = nodes.new("ShaderNodeMixShader")
        links.new(geometry.outputs["Backfacing"], mix.inputs["Fac"])
        links.new(lit.outputs["Shader"], mix.inputs[1])
        links.new(surface, mix.inputs[2])
        surface = mix.outputs["Shader"]
    links.new(surface, out.inputs["Surface"])
    return mat


def main():
    a = parse_args()
    scene_file = json.load(open(a.scene, encoding="utf-8"))
    folder = os.path.dirname(os.path.abspath(a.scene))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    for mesh in scene_file["meshes"]:
        obj_path = os.path.join(folder, mesh["file"])
        bpy.ops.wm.obj_import(filepath=obj_path, forward_axis="NEGATIVE_Z", up_axis="Y")
        mtl = read_mtl(os.path.splitext(obj_path)[0] + ".mtl")
        made = {name: build_material("appear_" + name, m) for name, m in mtl.items()}
        for obj in scene.objects:
            if obj.type != "MESH":
                continue
            for slot in obj.material_slots:
                if slot.material and slot.material.name.split(".")[0] in made:
                    slot.material = made[slot.material.name.split(".")[0]]
    for i, light in enumerate(scene_file.get("point_lights", [])):
        data = bpy.data.lights.new(light.get("name", f"light{i}"), type="POINT")
        intensity = light["intensity"]
        peak = max(intensity)
        data.energy = 4 * math.pi * math.pi * peak
        data.color = [c / peak for c in intensity] if peak > 0 else (0, 0, 0)
        data.shadow_soft_size = 0.0
        obj = bpy.data.objects.new(data.name, data)
        obj.location = to_blender(light["position"])
        scene.collection.objects.link(obj)

    cam = scene_file["cameras"][a.camera]
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"
    data.angle_y = math.radians(cam.get("fov_degrees", 40.0))
    # Scene units are whatever the file uses (the Cornell box is in millimetres): no clipping.
    data.clip_start, data.clip_end = 1e-4, 1e8
    camera = bpy.data.objects.new("camera", data)
    eye, target = to_blender(cam["eye"]), to_blender(cam["target"])
    up = to_blender(cam.get("up", [0, 1, 0]))
    camera.location = eye
    camera.rotation_mode = "QUATERNION"
    camera.rotation_quaternion = (target - eye).to_track_quat("-Z", "Y")
    if up.normalized().dot(Vector((0, 0, 1))) < 0.999:
        raise SystemExit("cycles_render.py: only cameras with up = +y are mapped")
    scene.collection.objects.link(camera)
    scene.camera = camera

    if scene_file.get("environment"):
        scene.world = build_world(scene_file["environment"], folder)
    else:
        world = bpy.data.worlds.new("black")
        world.use_nodes = True
        world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
        scene.world = world

    width, height = cam.get("width", 640), cam.get("height", 480)
    if a.size:
        width, height = (int(v) for v in a.size.split("x"))
    r = scene.render
    r.engine = "CYCLES"
    r.resolution_x, r.resolution_y, r.resolution_percentage = width, height, 100
    r.filter_size = 1.0
    r.image_settings.file_format = "OPEN_EXR"
    r.image_settings.color_depth = "32"
    r.image_settings.color_mode = "RGB"
    r.threads_mode = "FIXED" if a.threads > 0 else "AUTO"
    if a.threads > 0:
        r.threads = a.threads
    c = scene.cycles
    c.device = "CPU"
    c.samples = a.spp
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.seed = a.seed
    c.pixel_filter_type = "BOX"
    c.filter_width = 1.0
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.blur_glossy = 0.0
    c.caustics_reflective = True
    c.caustics_refractive = True
    bounces = max(0, a.bounces - 1)
    c.max_bounces = bounces
    c.diffuse_bounces = bounces
    c.glossy_bounces = bounces
    c.transmission_bounces = 0
    c.volume_bounces = 0
    c.transparent_max_bounces = 0
    scene.view_layers[0].cycles.denoising_store_passes = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    r.filepath = os.path.abspath(a.out)
    bpy.ops.render.render(write_still=True)


main()
