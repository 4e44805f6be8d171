#pragma once

// The GPU path of a (baked) OCIO processor: OCIO's GPU shader API gives GLSL and LUT textures;
// this runs them headless through OSMesa (Mesa's software OpenGL 4.5 core), so a pipeline can
// check on any machine that what a GPU viewer shows matches the CPU processor.

#include <string>

#include <OpenColorIO/OpenColorIO.h>

namespace appear::ocio {

namespace OCIO = OCIO_NAMESPACE;

// The GLSL 4.0 source OCIO generates for the processor (function `appearOcio(vec4)`).
std::string ExtractGlsl(const OCIO::ConstProcessorRcPtr& processor);

// Applies the processor's GPU shader to `width` x `height` packed RGBA floats, in place: the
// image and every LUT texture are uploaded as 32-bit float textures, one full-screen pass renders
// into a float framebuffer, which is read back. Throws OCIO::Exception naming what failed
// (no OSMesa context, a shader that does not compile, an unsupported texture).
void ApplyOnGpu(const OCIO::ConstProcessorRcPtr& processor, float* rgba, int width, int height);

}  // namespace appear::ocio
