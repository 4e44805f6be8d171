// libFuzzer target: the scene readers (plugins/openmesh: the JSON scene file, OBJ through
// tinyobjloader, OFF and PLY through OpenMesh) must either return a scene that validates and
// renders finite values, or throw InputError, for any bytes; never crash, hang or read out of
// bounds. The first byte picks the format (mod 4: 0 .json, 1 .obj, 2 .off, 3 .ply); the rest is
// written to a file of that kind (the readers take paths, as their callers do).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include <appear/openmesh/scene_io.h>
#include <appear/render/render_frame.h>
#include <appear/scene/cameras.h>
#include <appear/scene/texture_coverage.h>
#include <appear/util/error.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    static const char* kExtensions[] = {".json", ".obj", ".off", ".ply"};
    const std::string path = "fuzz-scene-" + std::to_string(getpid()) + kExtensions[data[0] % 4];
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data + 1, 1, size - 1, f);
        std::fclose(f);
    } else {
        return 0;
    }
    try {
        const appear::openmesh::LoadedScene loaded = appear::openmesh::readScene(path);
        loaded.scene.validate();
        // Whatever reads renders: one direct-light sample per pixel of a tiny frame, finite.
        const std::vector<appear::Camera> cameras = appear::camerasToRender(loaded.scene, 0, 8, 6);
        appear::RenderParams p;
        p.method = appear::RenderMethod::Direct, p.samplesPerPixel = 1, p.lightSamples = 1;
        const appear::RenderResult r = appear::renderFrame(loaded.scene, cameras[0], p, {}, 1);
        for (float v : r.layers.beauty.values())
            if (!std::isfinite(v)) __builtin_trap();
        // Whatever has uvs gives every material a texture's coverage (the manifold acquisition
        // of textured models): the rasteriser on fuzzed uvs, in bounds, 0 or 1 everywhere.
        if (!loaded.scene.mesh.uvs.empty()) {
            appear::Scene textured = loaded.scene;
            textured.textures.push_back({"fuzz", appear::Image(16, 8, 3, 0.5f)});
            for (appear::Material& m : textured.materials)
                m.kdTexture = int(textured.textures.size()) - 1;
            const appear::ReflectanceAtlas atlas = appear::reflectanceAtlas(textured);
            for (size_t i = 3; i < atlas.rgba.values().size(); i += 4)
                if (atlas.rgba.values()[i] != 0.0f && atlas.rgba.values()[i] != 1.0f)
                    __builtin_trap();
        }
    } catch (const appear::InputError&) {
    }
    std::remove(path.c_str());
    return 0;
}
