#include <appear/files/spectra_mat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <matio.h>

#include <appear/util/error.h>

namespace appear::files {

namespace {

struct MatCloser {
    void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

std::string charString(const matvar_t* v) {
    if (!v || v->class_type != MAT_C_CHAR || v->rank != 2 || !v->data) return {};
    const size_t n = v->dims[0] * v->dims[1];
    // Psychtoolbox labels are 8-bit; wider encodings keep their low bytes.
    std::string s;
    if (v->data_type == MAT_T_UINT8 || v->data_type == MAT_T_UTF8 || v->data_type == MAT_T_INT8) {
        s.assign(static_cast<const char*>(v->data), n);
    } else if (v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16) {
        const auto* p = static_cast<const uint16_t*>(v->data);
        for (size_t i = 0; i < n; ++i) s.push_back(char(p[i] < 128 ? p[i] : '?'));
    }
    return s;
}

}  // namespace

SpectralSet readSpectralMat(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
    MatFile mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
    if (!mat) throw InputError(path + ": not a MATLAB .mat file libmatio can read");
    MatVar data, s, labels;
    bool curvesInRows = false;
    for (MatVar info(Mat_VarReadNextInfo(mat.get())); info;
         info.reset(Mat_VarReadNextInfo(mat.get()))) {
        const std::string name = info->name ? info->name : "";
        if (name.rfind("S_", 0) == 0 && !s)
            s.reset(Mat_VarRead(mat.get(), name.c_str()));
        else if (name.rfind("labels_", 0) == 0 && !labels)
            labels.reset(Mat_VarRead(mat.get(), name.c_str()));
        else if (!data && info->class_type == MAT_C_DOUBLE && info->rank == 2 &&
                 (name.rfind("sur_", 0) == 0 || name.rfind("spd_", 0) == 0 ||
                  name.rfind("T_", 0) == 0)) {
            data.reset(Mat_VarRead(mat.get(), name.c_str()));
            curvesInRows = name.rfind("T_", 0) == 0;
        }
    }
    if (!data || !data->data)
        throw InputError(path + ": no sur_, spd_ or T_ spectral matrix found");
    if (!s || s->class_type != MAT_C_DOUBLE || s->dims[0] * s->dims[1] != 3 || !s->data)
        throw InputError(path + ": no S_ wavelength sampling [start step count] found");
    const auto* sv = static_cast<const double*>(s->data);
    SpectralSet set;
    set.start = sv[0], set.step = sv[1], set.count = int(sv[2]);
    if (!(set.step > 0) || set.count < 1 || set.count > 100000)
        throw InputError(path + ": bad S_ sampling");
    const size_t rows = data->dims[0], cols = data->dims[1];
    const size_t wl = curvesInRows ? cols : rows, n = curvesInRows ? rows : cols;
    if (wl != size_t(set.count))
        throw InputError(path + ": the matrix has " + std::to_string(wl) +
                         " wavelengths, S_ says " + std::to_string(set.count));
    const auto* d = static_cast<const double*>(data->data);  // column-major
    set.spectra.assign(n, std::vector<double>(wl));
    for (size_t j = 0; j < n; ++j)
        for (size_t k = 0; k < wl; ++k) {
            const double v = curvesInRows ? d[k * rows + j] : d[j * rows + k];
            if (!std::isfinite(v)) throw InputError(path + ": non-finite spectral value");
            set.spectra[j][k] = v;
        }
    // Reflectances are fractions; a set in percent or counts would land outside every lattice.
    if (std::string(data->name).rfind("sur_", 0) == 0) {
        double peak = 0;
        for (const auto& sp : set.spectra)
            for (double v : sp) peak = std::max(peak, v);
        if (peak > 1.5)
            throw InputError(path + ": reflectances reach " + std::to_string(peak) +
                             "; expected fractions of 1 (this set is in other units)");
    }
    if (labels && labels->class_type == MAT_C_STRUCT) {
        const size_t count = labels->dims[0] * labels->dims[1];
        for (size_t k = 0; k < count && k < n; ++k) {
            matvar_t* e = Mat_VarGetStructFieldByName(labels.get(), "label", k);
            if (e && e->class_type == MAT_C_CELL) e = Mat_VarGetCell(e, 0);
            set.labels.push_back(charString(e));
        }
    }
    return set;
}

}  // namespace appear::files
