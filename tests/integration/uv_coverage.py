#!/usr/bin/python3
"""The texels a textured OBJ's surface shows, counted independently of appear (thesis §7.2.1:
draw the UV polygons into the texture's alpha): Debian's tinyobjloader reads the model, iinfo
(OpenImageIO) gives each texture's size, and every texel centre of every tile a triangle touches
is tested against it with barycentric coordinates (a triangle holding no centre counts the texel
under its centroid). Prints {"covered_texels": N, "textures": [...]} as JSON.
Usage: uv_coverage.py MODEL.obj"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import tinyobjloader


def texture_size(path):
    out = subprocess.run(["iinfo", path], check=True, capture_output=True, text=True).stdout
    w, _, h = out.split(":", 1)[1].split(",")[0].split()[:3]
    return int(w), int(h)


def covered(uv_tris, w, h):
    mask = np.zeros((h, w), dtype=bool)
    for tri in uv_tris:
        p = np.array([[u * w, (1.0 - v) * h] for u, v in tri])
        lo, hi = np.floor(p.min(axis=0)), np.ceil(p.max(axis=0))
        xs = np.arange(lo[0], hi[0]) + 0.5
        ys = np.arange(lo[1], hi[1]) + 0.5
        X, Y = np.meshgrid(xs, ys)
        a, b, c = p
        d = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1])
        hit = np.zeros(X.shape, dtype=bool)
        if abs(d) > 1e-12:
            l1 = ((b[1] - c[1]) * (X - c[0]) + (c[0] - b[0]) * (Y - c[1])) / d
            l2 = ((c[1] - a[1]) * (X - c[0]) + (a[0] - c[0]) * (Y - c[1])) / d
            l3 = 1.0 - l1 - l2
            e = -1e-9
            hit = (l1 >= e) & (l2 >= e) & (l3 >= e)
        if hit.any():
            mask[(Y[hit] - 0.5).astype(int) % h, (X[hit] - 0.5).astype(int) % w] = True
        else:
            g = p.mean(axis=0)
            mask[int(math.floor(g[1])) % h, int(math.floor(g[0])) % w] = True
    return mask


def main():
    path = sys.argv[1]
    reader = tinyobjloader.ObjReader()
    if not reader.ParseFromFile(path):
        sys.exit(f"{path}: {reader.Error()}")
    attrib = reader.GetAttrib()
    uv = np.array(attrib.texcoords).reshape(-1, 2)
    materials = reader.GetMaterials()
    per_material = {}
    for shape in reader.GetShapes():
        mesh = shape.mesh
        offset = 0
        for f, n in enumerate(mesh.num_face_vertices):
            corners = mesh.indices[offset:offset + n]
            offset += n
            m = mesh.material_ids[f]
            for k in range(1, n - 1):  # fans, as appear splits polygons
                tri = [corners[0], corners[k], corners[k + 1]]
                per_material.setdefault(m, []).append([tuple(uv[i.texcoord_index]) for i in tri])
    total, textures = 0, []
    folder = os.path.dirname(path)
    for m, tris in sorted(per_material.items()):
        name = materials[m].diffuse_texname.replace("\\", "/") if m >= 0 else ""
        if not name:
            continue
        w, h = texture_size(os.path.normpath(os.path.join(folder, name)))
        n = int(covered(tris, w, h).sum())
        total += n
        textures.append({"material": materials[m].name, "texture": name, "size": [w, h],
                         "covered_texels": n})
    print(json.dumps({"covered_texels": total, "textures": textures}))


main()
