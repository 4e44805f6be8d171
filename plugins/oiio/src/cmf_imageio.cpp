// cmf.imageio.so: an OpenImageIO format plugin, so stock iinfo, oiiotool and iv open a colour
// manifold (.cmf) as an image. A curve is a width x 1 strip, a patch a width x height image, of
// the manifold's nodes as float RGB (sRGB-encoded, so that the picture looks right wherever it
// goes); the class, method, source space, grid, densities, parameters and provenance are
// attributes ("appear:*"). Found by OIIO through $OIIO_LIBRARY_PATH or the plugin_searchpath
// attribute. No mathematics: the file format is appear::files, colour encoding is core's.

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <OpenImageIO/imageio.h>

#include <appear/color/srgb.h>
#include <appear/files/cmf_format.h>

OIIO_PLUGIN_NAMESPACE_BEGIN

namespace {

constexpr char kMagic[8] = {'\x89', 'C', 'M', 'F', '\r', '\n', '\x1a', '\n'};

class CmfInput final : public ImageInput {
  public:
    const char* format_name() const override { return "cmf"; }
    int supports(string_view feature) const override { return feature == "arbitrary_metadata"; }
    bool valid_file(const std::string& filename) const override {
        std::ifstream in(filename, std::ios::binary);
        char head[8] = {};
        return in.read(head, 8) && std::memcmp(head, kMagic, 8) == 0;
    }

    bool open(const std::string& name, ImageSpec& spec) override {
        std::ifstream in(name, std::ios::binary);
        if (!in) {
            errorfmt("{}: cannot open", name);
            return false;
        }
        const std::string bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        try {
            m_manifold = appear::files::decodeCmf(bytes, name);
        } catch (const std::exception& e) {
            errorfmt("{}", e.what());
            return false;
        }
        const appear::Manifold& m = m_manifold;
        m_spec = ImageSpec(m.width(), m.height(), 3, TypeDesc::FLOAT);
        m_spec.attribute("oiio:ColorSpace", "sRGB");
        m_spec.attribute("appear:class", m.info().className);
        m_spec.attribute("appear:method", appear::toString(m.info().method));
        m_spec.attribute("appear:space", appear::toString(m.space()));
        m_spec.attribute("appear:dimension", m.dim());
        m_spec.attribute("appear:grid",
                         std::to_string(m.width()) + "x" + std::to_string(m.height()));
        std::vector<float> density(m.density().begin(), m.density().end());
        m_spec.attribute("appear:density", TypeDesc(TypeDesc::FLOAT, int(density.size())),
                         density.data());
        for (const auto& [key, value] : m.info().parameters)
            m_spec.attribute("appear:param:" + key, value);
        std::ostringstream prov;
        for (size_t i = 0; i < m.info().provenance.size(); ++i)
            prov << (i ? "\n" : "") << m.info().provenance[i];
        m_spec.attribute("appear:provenance", prov.str());
        spec = m_spec;
        return true;
    }

    bool close() override {
        m_manifold = appear::Manifold();
        return true;
    }

    bool read_native_scanline(int subimage, int miplevel, int y, int /*z*/, void* data) override {
        if (subimage != 0 || miplevel != 0 || y < 0 || y >= m_manifold.height()) return false;
        auto* out = static_cast<float*>(data);
        for (int x = 0; x < m_manifold.width(); ++x) {
            const double t1 = double(x) / double(m_manifold.width() - 1);
            const double t2 =
                m_manifold.height() > 1 ? double(y) / double(m_manifold.height() - 1) : 0.0;
            const appear::Rgb c = appear::srgbEncode(m_manifold.evaluateLinear(t1, t2));
            out[3 * x] = float(c.r), out[3 * x + 1] = float(c.g), out[3 * x + 2] = float(c.b);
        }
        return true;
    }

  private:
    appear::Manifold m_manifold;
};

}  // namespace

OIIO_PLUGIN_EXPORTS_BEGIN
OIIO_EXPORT int cmf_imageio_version = OIIO_PLUGIN_VERSION;
OIIO_EXPORT const char* cmf_imageio_library_version() {
    return "appear cmf reader 1";
}
OIIO_EXPORT ImageInput* cmf_input_imageio_create() {
    return new CmfInput;
}
OIIO_EXPORT const char* cmf_input_extensions[] = {"cmf", nullptr};
OIIO_PLUGIN_EXPORTS_END

OIIO_PLUGIN_NAMESPACE_END
