#pragma once

#include <cstdint>
#include <vector>

#include <appear/color/spectral.h>
#include <appear/color/types.h>
#include <appear/image/image.h>

namespace appear {

// Ground truth for white balance from measurement: camera RGB = sum reflectance x illuminant x
// camera sensitivity (renderReflectance), so the illuminant of every test image is known.

// A camera's view of measured spectra: the RGB of every reflectance under every illuminant,
// normalised per illuminant so that the perfect white reflector has G = 1, and the illuminants'
// own RGB (the white's), which is the ground truth a white-balance method must find.
struct CameraRenderer {
    CameraRenderer(const SpectralSet& reflectances, const SpectralSet& illuminants,
                   const SpectralSet& camera);
    Rgb reflectance(size_t r, size_t illuminant) const { return m_rgb[illuminant * m_count + r]; }
    Rgb illuminant(size_t i) const { return m_white[i]; }
    // White-balanced RGB under illuminant i: the camera RGB divided by the white's (what the
    // class manifold is trained on, under a canonical illuminant).
    Rgb balanced(size_t r, size_t illuminant) const;
    size_t reflectances() const { return m_count; }
    size_t illuminants() const { return m_white.size(); }

  private:
    size_t m_count = 0;
    std::vector<Rgb> m_rgb;  // illuminant-major
    std::vector<Rgb> m_white;
};

struct SceneParams {
    int width = 128, height = 96;
    double objectFraction = 0.35;  // of the image's area covered by the class object
    int objectCells = 12;          // Voronoi cells of class reflectances inside the object
    int backgroundCells = 24;      // ... of background reflectances around it
    double shadingMin = 0.35;      // diffuse shading falls from 1 to this across the object
    double noise = 0.005;          // Gaussian noise, in units of the white's G (after shading)
    uint64_t seed = 1;
};

struct GroundTruthScene {
    Image image;                // linear camera RGB, 3 channels
    std::vector<uint8_t> mask;  // the class object
    Rgb illuminant;             // the true illuminant (camera RGB of white)
};

// A test image: an elliptical object textured with the class reflectances `classIdx` (cells,
// smooth shading, a highlight-free diffuse falloff) on a background of `backgroundIdx` cells,
// all under illuminant `illuminant`, with noise. Class and background index the renderers'
// reflectance lists (they may be different renderers over different sets, same illuminants).
GroundTruthScene composeScene(const CameraRenderer& classes, const std::vector<size_t>& classIdx,
                              const CameraRenderer& background,
                              const std::vector<size_t>& backgroundIdx, size_t illuminant,
                              const SceneParams& params);

}  // namespace appear
