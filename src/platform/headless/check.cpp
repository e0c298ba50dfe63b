// check: the NaN / Inf / absurd-value marker pass over a span of the timeline (issue 13 and
// issue 15 item 8): every instant rendered with the marker on (src/render/value_check_pass.h),
// bad texels counted; with --out, the frames that had any are written with the markers painted.
#include "platform/headless/image.h"
#include "platform/headless/runner.h"
#include "render/value_check_pass.h"
#include <stdio.h>

int command_check(int argc, char** argv)
{
    Options options;
    if (!parse_options(argc, argv, 2, "--backend --scene --size --fps --from --to --out", options))
        return EXIT_USAGE;
    if (!options.positional.empty())
        return usage_error("unexpected argument " + options.positional[0]);
    if (!options.has_size) return usage_error("check needs --size WxH");
    std::string error;
    if (!options.out.empty() && !ensure_output_dir(options.out, error)) return usage_error(error);
    float fps = options.fps > 0 ? options.fps : 2;
    if (int code = start_session(options, nullptr, nullptr)) return code;
    if (!value_check_enable(true)) {
        fprintf(stderr, "intro-headless: the value check's program failed\n");
        return EXIT_FAILED;
    }
    float from = options.from >= 0 ? options.from : 0;
    float to = options.to >= 0 ? options.to : intro::duration();
    int instants = int((to - from) * fps + 1e-3f) + 1, bad_instants = 0;
    ValueCounts total = {};
    std::vector<unsigned char> rgb;
    for (int i = 0; i < instants; ++i) {
        float time = from + i / fps;
        render_rgb(time, options.width, options.height, rgb);
        ValueCounts c = value_check_take();
        total.nan += c.nan, total.inf += c.inf, total.negative += c.negative, total.huge += c.huge;
        if (!(c.nan | c.inf | c.negative | c.huge)) continue;
        ++bad_instants;
        printf("t=%.3f: %u NaN, %u Inf, %u negative, %u above 1e4\n", time, c.nan, c.inf,
               c.negative, c.huge);
        if (options.out.empty()) continue;
        char name[256];
        snprintf(name, sizeof name, "/%s_values_%dx%d_%.3f.png", options.scene->name, options.width,
                 options.height, time);
        if (!write_png(options.out + name, options.width, options.height, rgb.data(), error)) {
            fprintf(stderr, "intro-headless: %s\n", error.c_str());
            return EXIT_FAILED;
        }
    }
    printf("check: scene %s, %d instants from %.3f to %.3f s at %dx%d: %u NaN, %u Inf, %u "
           "negative, %u above 1e4 texels (HDR target and glow), %d instants with any\n",
           options.scene->name, instants, from, to, options.width, options.height, total.nan,
           total.inf, total.negative, total.huge, bad_instants);
    end_session(options);
    return bad_instants ? EXIT_FAILED : EXIT_OK;
}
