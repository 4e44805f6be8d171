#include <appear/ocio/GpuApply.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <memory>
#include <string>
#include <vector>

namespace appear::ocio {
namespace {

constexpr const char* kFunction = "appearOcio";

OCIO::GpuShaderDescRcPtr shaderFor(const OCIO::ConstProcessorRcPtr& processor) {
    auto desc = OCIO::GpuShaderDesc::CreateShaderDesc();
    desc->setLanguage(OCIO::GPU_LANGUAGE_GLSL_4_0);
    desc->setFunctionName(kFunction);
    desc->setResourcePrefix("appear_");
    processor->getDefaultGPUProcessor()->extractGpuShaderInfo(desc);
    return desc;
}

[[noreturn]] void fail(const std::string& what) {
    throw OCIO::Exception(("GPU path: " + what).c_str());
}

// An OSMesa core-profile context made current for the lifetime of the object.
class HeadlessContext {
  public:
    explicit HeadlessContext(int w, int h) : m_pixels(size_t(w) * size_t(h) * 4) {
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               4,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               5,
                               0};
        m_ctx = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!m_ctx) fail("OSMesa could not create an OpenGL 4.5 core context");
        if (!OSMesaMakeCurrent(m_ctx, m_pixels.data(), GL_UNSIGNED_BYTE, w, h)) {
            OSMesaDestroyContext(m_ctx);
            fail("OSMesa could not make the context current");
        }
    }
    ~HeadlessContext() { OSMesaDestroyContext(m_ctx); }
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

  private:
    OSMesaContext m_ctx = nullptr;
    std::vector<unsigned char> m_pixels;
};

GLuint compile(GLenum type, const std::string& source) {
    const GLuint s = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {0};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        fail(std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
             " shader does not compile: " + log);
    }
    return s;
}

GLint filterFor(OCIO::Interpolation interpolation) {
    return interpolation == OCIO::INTERP_NEAREST ? GL_NEAREST : GL_LINEAR;
}

void setSampling(GLenum target, OCIO::Interpolation interpolation) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filterFor(interpolation));
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filterFor(interpolation));
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

}  // namespace

std::string ExtractGlsl(const OCIO::ConstProcessorRcPtr& processor) {
    return shaderFor(processor)->getShaderText();
}

void ApplyOnGpu(const OCIO::ConstProcessorRcPtr& processor, float* rgba, int width, int height) {
    if (width < 1 || height < 1) fail("empty image");
    const auto desc = shaderFor(processor);
    HeadlessContext context(width, height);

    const std::string vertex =
        "#version 400 core\n"
        "void main() {\n"
        "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
        "  gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);\n"
        "}\n";
    const std::string fragment = std::string("#version 400 core\n") + desc->getShaderText() +
                                 "\nuniform sampler2D appearInput;\nout vec4 appearOut;\n"
                                 "void main() {\n"
                                 "  appearOut = " +
                                 kFunction +
                                 "(texelFetch(appearInput, ivec2(gl_FragCoord.xy), 0));\n"
                                 "}\n";
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, vertex));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment));
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) {
        char log[4096] = {0};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        fail(std::string("the shader program does not link: ") + log);
    }
    glUseProgram(program);

    // LUT textures, one texture unit each after unit 0 (the image).
    GLint unit = 1;
    std::vector<GLuint> textures;
    auto bindSampler = [&](const char* sampler) {
        const GLint loc = glGetUniformLocation(program, sampler);
        if (loc >= 0) glUniform1i(loc, unit);
        ++unit;
    };
    for (unsigned i = 0; i < desc->getNum3DTextures(); ++i) {
        const char *name = nullptr, *sampler = nullptr;
        unsigned edge = 0;
        OCIO::Interpolation interp = OCIO::INTERP_LINEAR;
        desc->get3DTexture(i, name, sampler, edge, interp);
        const float* values = nullptr;
        desc->get3DTextureValues(i, values);
        GLuint tex = 0;
        glGenTextures(1, &tex);
        textures.push_back(tex);
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        glBindTexture(GL_TEXTURE_3D, tex);
        setSampling(GL_TEXTURE_3D, interp);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB32F, GLsizei(edge), GLsizei(edge), GLsizei(edge), 0,
                     GL_RGB, GL_FLOAT, values);
        bindSampler(sampler);
    }
    for (unsigned i = 0; i < desc->getNumTextures(); ++i) {
        const char *name = nullptr, *sampler = nullptr;
        unsigned w = 0, h = 0;
        OCIO::GpuShaderDesc::TextureType channel = OCIO::GpuShaderDesc::TEXTURE_RGB_CHANNEL;
        OCIO::Interpolation interp = OCIO::INTERP_LINEAR;
        desc->getTexture(i, name, sampler, w, h, channel, interp);
        const float* values = nullptr;
        desc->getTextureValues(i, values);
        const bool red = channel == OCIO::GpuShaderDesc::TEXTURE_RED_CHANNEL;
        GLuint tex = 0;
        glGenTextures(1, &tex);
        textures.push_back(tex);
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        const GLenum target = h > 1 ? GL_TEXTURE_2D : GL_TEXTURE_1D;
        glBindTexture(target, tex);
        setSampling(target, interp);
        if (h > 1)
            glTexImage2D(GL_TEXTURE_2D, 0, red ? GL_R32F : GL_RGB32F, GLsizei(w), GLsizei(h), 0,
                         red ? GL_RED : GL_RGB, GL_FLOAT, values);
        else
            glTexImage1D(GL_TEXTURE_1D, 0, red ? GL_R32F : GL_RGB32F, GLsizei(w), 0,
                         red ? GL_RED : GL_RGB, GL_FLOAT, values);
        bindSampler(sampler);
    }
    if (desc->getNumUniforms() > 0) {
        // Dynamic properties (exposure, grading): baked manifold looks have none.
        for (unsigned i = 0; i < desc->getNumUniforms(); ++i) {
            OCIO::GpuShaderDesc::UniformData data;
            const char* uname = desc->getUniform(i, data);
            const GLint loc = glGetUniformLocation(program, uname);
            if (loc < 0) continue;
            if (data.m_type == OCIO::UNIFORM_DOUBLE)
                glUniform1f(loc, float(data.m_getDouble()));
            else if (data.m_type == OCIO::UNIFORM_BOOL)
                glUniform1i(loc, data.m_getBool() ? 1 : 0);
            else if (data.m_type == OCIO::UNIFORM_FLOAT3)
                glUniform3fv(loc, 1, data.m_getFloat3().data());
            else
                fail(std::string("unsupported uniform ") + uname);
        }
    }

    // The image on unit 0, the float target, one pass.
    GLuint input = 0, target = 0, fbo = 0, vao = 0;
    glGenTextures(1, &input);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, input);
    setSampling(GL_TEXTURE_2D, OCIO::INTERP_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, rgba);
    glUniform1i(glGetUniformLocation(program, "appearInput"), 0);
    glGenTextures(1, &target);
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, target);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        fail("the float framebuffer is incomplete");
    glViewport(0, 0, width, height);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba);
    glFinish();
    const GLenum err = glGetError();
    glDeleteVertexArrays(1, &vao);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &target);
    glDeleteTextures(1, &input);
    glDeleteTextures(GLsizei(textures.size()), textures.data());
    glDeleteProgram(program);
    if (err != GL_NO_ERROR) fail("OpenGL error " + std::to_string(err));
}

}  // namespace appear::ocio
