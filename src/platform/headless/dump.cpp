// intro-headless dump WHAT --out PATH: the image based lighting textures the intro built, as
// PFM (32-bit float RGB). Layouts (README):
//   brdf-lut FILE.pfm   BRDF_LUT_SIZE^2; column i = n.v (i + 0.5) / size, row j = roughness
//                       (j + 0.5) / size (texel centres); R = scale, G = bias of F0, B = 0.
//                       Row 0 (roughness ~ 0) is the first row in the file, i.e. PFM's bottom row.
//   probe DIR           six faces, DIR/probe_<face>.pfm
//   irradiance DIR      six faces, DIR/irradiance_<face>.pfm
//   prefilter DIR       every face and mip, DIR/prefilter_<face>_mip<m>.pfm (roughness
//                       m / (PREFILTER_LEVELS - 1))
// Faces px nx py ny pz nz (GL order); a face's texel row 0 (GL's t = 0) is the image's top row,
// so the side faces appear upright as seen from the probe point.
#include "config.h"
#include "platform/headless/image.h"
#include "platform/headless/output_file.h"
#include "platform/headless/runner.h"
#include "gl/gl_util.h"
#include <stdio.h>
#include <vector>

namespace {

const char* face_names[6] = {"px", "nx", "py", "ny", "pz", "nz"};

bool write_rgba_as_pfm(const std::string& path, int width, int height, const float* rgba,
                       bool rows_bottom_up)
{
    std::vector<float> rgb(size_t(width) * height * 3);
    for (size_t i = 0; i < size_t(width) * height; ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = rgba[i * 4 + c];
    std::string error;
    if (!write_pfm(path, width, height, rgb.data(), rows_bottom_up, error)) {
        fprintf(stderr, "intro-headless: %s\n", error.c_str());
        return false;
    }
    printf("%s\n", path.c_str());
    return true;
}

bool dump_cube(unsigned cube, int size, int levels, const std::string& dir, const char* name)
{
    for (int level = 0; level < levels; ++level) {
        int s = size >> level;
        std::vector<float> texels(size_t(s) * s * 4 * 6);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
        gl.GetTextureImage(cube, level, GL_RGBA, GL_FLOAT, int(texels.size() * sizeof(float)),
                           texels.data());
        for (int face = 0; face < 6; ++face) {
            char file[128];
            if (levels > 1)
                snprintf(file, sizeof file, "/%s_%s_mip%d.pfm", name, face_names[face], level);
            else
                snprintf(file, sizeof file, "/%s_%s.pfm", name, face_names[face]);
            if (!write_rgba_as_pfm(dir + file, s, s, texels.data() + size_t(face) * s * s * 4,
                                   false))
                return false;
        }
    }
    return true;
}

} // namespace

int command_dump(int argc, char** argv)
{
    Options options;
    if (!parse_options(argc, argv, 2, "--backend --out", options)) return EXIT_USAGE;
    if (options.positional.size() != 1)
        return usage_error("dump needs exactly one of: brdf-lut, probe, irradiance, prefilter");
    const std::string what = options.positional[0];
    if (what != "brdf-lut" && what != "probe" && what != "irradiance" && what != "prefilter")
        return usage_error("unknown dump '" + what + "' (brdf-lut, probe, irradiance, prefilter)");
    if (options.out.empty()) return usage_error("dump needs --out");
    std::string error;
    if (what != "brdf-lut" && !ensure_output_dir(options.out, error)) return usage_error(error);
    // A file that cannot be written is a bad command line, found before the precalc.
    if (what == "brdf-lut") {
        error = output_problem(options.out, false, nullptr);
        if (!error.empty()) return usage_error(error);
    }
    if (int code = start_session(options, nullptr, nullptr)) return code;
    const IblMaps& l = intro::lighting();
    bool ok;
    if (what == "brdf-lut") {
        std::vector<float> texels(BRDF_LUT_SIZE * BRDF_LUT_SIZE * 4);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
        gl.GetTextureImage(l.brdf_lut, 0, GL_RGBA, GL_FLOAT, int(texels.size() * sizeof(float)),
                           texels.data());
        for (size_t i = 0; i < texels.size(); i += 4) texels[i + 2] = 0;
        ok = write_rgba_as_pfm(options.out, BRDF_LUT_SIZE, BRDF_LUT_SIZE, texels.data(), true);
    } else if (what == "probe") {
        ok = dump_cube(l.probe[LIGHT_GROUP_ROOM], PROBE_SIZE, 1, options.out, "probe");
    } else if (what == "irradiance") {
        ok = dump_cube(l.irradiance[LIGHT_GROUP_ROOM], IRRADIANCE_SIZE, 1, options.out,
                       "irradiance");
    } else {
        ok = dump_cube(l.prefiltered[LIGHT_GROUP_ROOM], PREFILTER_SIZE, PREFILTER_LEVELS,
                       options.out, "prefilter");
    }
    end_session(options);
    return ok ? EXIT_OK : EXIT_FAILED;
}
