#include <appear/openmesh/model_acquisition.h>

#include <appear/files/file_name.h>
#include <appear/openmesh/scene_io.h>
#include <appear/scene/texture_coverage.h>
#include <appear/util/error.h>

namespace appear::openmesh {

bool isSceneFileName(const std::string& path) {
    const std::string e = files::lowerExtension(path);
    return e == ".obj" || e == ".ply" || e == ".off" || e == ".stl" || e == ".json";
}

AcquisitionInput readModelReflectances(const std::string& path) {
    // The albedos as the file gives them: scaling kd for energy conservation would change the
    // very colours being learnt (the texture is the artist's reflectance).
    SceneReadOptions options;
    options.conserveEnergy = false;
    const LoadedScene loaded = readScene(path, options);
    ReflectanceAtlas atlas = reflectanceAtlas(loaded.scene);
    if (atlas.parts.empty())
        throw InputError(path +
                         ": no material its triangles use has a colour texture (map_Kd): a "
                         "model's colours are sampled from its textures (" +
                         std::to_string(atlas.untexturedMaterials) + " material" +
                         (atlas.untexturedMaterials == 1 ? "" : "s") + " with a constant kd)");
    AcquisitionInput in;
    in.image = std::move(atlas.rgba);
    in.hasAlpha = true;
    in.alphaIsCoverage = true;
    in.kind = "model";
    in.name = path;
    return in;
}

AcquisitionInput readAcquisitionInput(const std::string& path,
                                      const oiio::SpectraLighting& lighting) {
    if (isSceneFileName(path)) return readModelReflectances(path);
    return oiio::readAcquisitionInput(path, lighting);
}

}  // namespace appear::openmesh
