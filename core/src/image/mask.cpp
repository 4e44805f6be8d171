#include <appear/image/mask.h>

#include <string>

#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

namespace {

void requireChannel(ConstImageView image, int channel, const char* what) {
    if (channel < 0 || channel >= image.channels)
        throw InputError(std::string(what) + ": channel " + std::to_string(channel) +
                         " asked of an image of " + std::to_string(image.channels) + " channel(s)");
}

}  // namespace

std::vector<float> channelValues(ConstImageView image, int channel) {
    requireChannel(image, channel, "channel values");
    std::vector<float> out(size_t(image.pixelCount()));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            out[size_t(y) * size_t(image.width) + size_t(x)] = image.at(x, y, channel);
    return out;
}

ConstImageView channelView(ConstImageView image, int channel) {
    requireChannel(image, channel, "channel view");
    ConstImageView v = image;
    v.data = image.data + channel, v.channels = 1;  // the strides still step whole pixels
    return v;
}

std::vector<uint8_t> channelBytes(ConstImageView image, int channel) {
    requireChannel(image, channel, "channel bytes");
    std::vector<uint8_t> out(size_t(image.pixelCount()));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float v = image.at(x, y, channel);
            out[size_t(y) * size_t(image.width) + size_t(x)] =
                uint8_t(v >= 1.0f  ? 255
                        : v > 0.0f ? int(v * 255.0f + 0.5f)
                                   : 0);
        }
    return out;
}

Image withAlphaBytes(ConstImageView rgb, const std::vector<uint8_t>& alpha) {
    requireChannel(rgb, 2, "alpha");
    APPEAR_CHECK_EQ(alpha.size(), size_t(rgb.pixelCount()));  // one alpha value per pixel
    Image out(rgb.width, rgb.height, 4);
    for (int y = 0; y < rgb.height; ++y)
        for (int x = 0; x < rgb.width; ++x) {
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgb.at(x, y, c);
            out.at(x, y, 3) = float(alpha[size_t(y) * size_t(rgb.width) + size_t(x)]) / 255.0f;
        }
    return out;
}

Mask maskFromChannel(ConstImageView image, int channel, float threshold) {
    requireChannel(image, channel, "mask");
    Mask out(size_t(image.pixelCount()));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            out[size_t(y) * size_t(image.width) + size_t(x)] =
                image.at(x, y, channel) >= threshold ? 1 : 0;
    return out;
}

Mask intersectMasks(const Mask& a, const Mask& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    if (a.size() != b.size())
        throw InputError("masks of " + std::to_string(a.size()) + " and " +
                         std::to_string(b.size()) + " pixels cannot be combined");
    Mask out(a.size());
    for (size_t i = 0; i < a.size(); ++i) out[i] = uint8_t(a[i] && b[i]);
    return out;
}

Image maskImage(const Mask& mask, int width, int height) {
    Image out(width, height, 1, 1.0f);
    if (mask.empty()) return out;
    APPEAR_CHECK_EQ(mask.size(), size_t(out.pixelCount()));  // one mask byte per pixel
    for (size_t i = 0; i < mask.size(); ++i) out.values()[i] = mask[i] ? 1.0f : 0.0f;
    return out;
}

}  // namespace appear
